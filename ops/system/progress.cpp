// progress.cpp: see progress.h. One line, rewritten with '\r' and cleared with ESC[K.
#include "progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace gk {
namespace {
bool quiet = false;
bool shown = false;  // a line is on the terminal now
bool started = false;
std::chrono::steady_clock::time_point t0;
}  // namespace

void setProgressQuiet(bool q) { quiet = q; }

bool progressShown() { return !quiet && ::isatty(2); }

void progress(std::string_view step, double done) {
  if (!progressShown()) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started) started = true, t0 = now;
  if (!(done < 1)) {
    if (shown) std::fputs("\r\033[K", stderr);
    shown = false;
    started = false;
    return;
  }
  done = std::isfinite(done) ? std::max(0.0, done) : 0.0;
  const double elapsed = std::chrono::duration<double>(now - t0).count();
  std::string line = "\r\033[Kgmlrun: " + std::string(step.substr(0, 40));
  char buf[64];
  std::snprintf(buf, sizeof buf, "  %3.0f%% done", 100 * done);
  line += buf;
  if (done >= 0.02 && elapsed > 0.05) {
    std::snprintf(buf, sizeof buf, ", about %.0f s left", std::ceil(elapsed * (1 - done) / done));
    line += buf;
  }
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  shown = true;
}

}  // namespace gk
