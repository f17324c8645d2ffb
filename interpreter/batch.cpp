// batch.cpp: gmlrun SCRIPT a.obj b.stl c.ply -o DIR (see batch.h). One process per artefact keeps
// every run as it is alone (its own heap, limits, sandbox, exit status) and uses the cores; the
// parent only starts them, collects what they print, and reads their reports for the table.
#include "batch.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <thread>

namespace gml {
namespace {

volatile sig_atomic_t gStop = 0;
void onStop(int sig) { gStop = sig; }

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Child {
  size_t index = 0;
  pid_t pid = -1;
  int out = -1, err = -1;
  std::string outText, errText;
  int status = -1;  // exit status once done
  double seconds = 0;
  std::chrono::steady_clock::time_point t0;
};

bool start(const BatchSpec& spec, const std::string& stem, Child& c) {
  int po[2], pe[2];
  if (pipe2(po, O_CLOEXEC) != 0) return false;
  if (pipe2(pe, O_CLOEXEC) != 0) {
    close(po[0]), close(po[1]);
    return false;
  }
  std::vector<std::string> args = {spec.exe, spec.script, spec.artefacts[c.index]};
  args.insert(args.end(), spec.options.begin(), spec.options.end());
  args.push_back("--stem");
  args.push_back(stem);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  c.t0 = std::chrono::steady_clock::now();
  c.pid = fork();
  if (c.pid < 0) return false;
  if (c.pid == 0) {
    dup2(po[1], 1);
    dup2(pe[1], 2);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(spec.exe.c_str(), argv.data());
    std::fprintf(stderr, "gmlrun: cannot start '%s': %s\n", spec.exe.c_str(), std::strerror(errno));
    _exit(2);
  }
  close(po[1]), close(pe[1]);
  c.out = po[0], c.err = pe[0];
  return true;
}

// Reads what is ready from the children's pipes; returns when one has closed both and exited.
void pump(std::vector<Child*>& running) {
  std::vector<pollfd> fds;
  std::vector<std::pair<Child*, bool>> who;  // child, stderr?
  for (Child* c : running) {
    if (c->out >= 0) fds.push_back({c->out, POLLIN, 0}), who.push_back({c, false});
    if (c->err >= 0) fds.push_back({c->err, POLLIN, 0}), who.push_back({c, true});
  }
  if (!fds.empty() && poll(fds.data(), fds.size(), 200) > 0) {
    char buf[65536];
    for (size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child* c = who[k].first;
      int& fd = who[k].second ? c->err : c->out;
      ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        (who[k].second ? c->errText : c->outText).append(buf, size_t(n));
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        close(fd);
        fd = -1;
      }
    }
  }
  for (Child* c : running) {
    if (c->out >= 0 || c->err >= 0 || c->status >= 0) continue;
    int st = 0;
    if (waitpid(c->pid, &st, 0) == c->pid) {
      c->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      c->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c->t0).count();
    }
  }
  running.erase(std::remove_if(running.begin(), running.end(), [](Child* c) { return c->status >= 0; }), running.end());
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  size_t a = 0;
  while (a < s.size()) {
    size_t b = s.find('\n', a);
    if (b == std::string::npos) b = s.size();
    if (b > a) v.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return v;
}

std::string fmt(double v, int d) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", d, v);
  return b;
}

std::string pad(std::string s, size_t w, bool left = false) {
  if (s.size() >= w) return s;
  return left ? s + std::string(w - s.size(), ' ') : std::string(w - s.size(), ' ') + s;
}

}  // namespace

bool isBatch(const std::vector<std::string>& artefacts) {
  if (artefacts.size() < 2) return false;
  static const char* kExt[] = {".stl", ".obj", ".ply", ".off", ".gltf", ".glb"};
  for (const auto& a : artefacts) {
    const std::string e = lower(std::filesystem::path(a).extension().string());
    if (std::none_of(std::begin(kExt), std::end(kExt), [&](const char* k) { return e == k; })) return false;
  }
  return true;
}

std::vector<std::string> batchStems(const std::vector<std::string>& artefacts) {
  std::vector<std::string> stems;
  std::set<std::string> taken;
  for (const auto& a : artefacts) {
    std::string s = std::filesystem::path(a).stem().string();
    if (s.empty()) s = "artefact";
    std::string t = s;
    for (int k = 2; taken.count(t); ++k) t = s + "-" + std::to_string(k);
    taken.insert(t);
    stems.push_back(t);
  }
  return stems;
}

int runBatch(const BatchSpec& spec) {
  const std::vector<std::string> stems = batchStems(spec.artefacts);
  unsigned jobs = spec.jobs ? spec.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, unsigned(spec.artefacts.size()));
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // The -o lock (README, Safety) is held here for the whole batch: another run into the folder
  // waits for all of it, and the batch's own runs, whose stems are distinct, write side by side.
  std::error_code ec;
  std::filesystem::create_directories(spec.outdir, ec);
  const int lockFd = ::open(spec.outdir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lockFd >= 0) {
    if (::flock(lockFd, LOCK_EX | LOCK_NB) != 0) {
      if (::isatty(2))
        std::fprintf(stderr, "gmlrun: waiting for another run writing into '%s' to finish\n", spec.outdir.c_str());
      while (::flock(lockFd, LOCK_EX) != 0 && errno == EINTR) {}
    }
    ::setenv("GMLRUN_BATCH_HOLDS_LOCK", "1", 1);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "gmlrun: framing %zu artefacts, %u at a time\n", spec.artefacts.size(), jobs);
  std::vector<Child> children(spec.artefacts.size());
  std::vector<Child*> running;
  size_t next = 0, done = 0;
  while (done < children.size()) {
    while (!gStop && running.size() < jobs && next < children.size()) {
      Child& c = children[next];
      c.index = next++;
      if (!start(spec, stems[c.index], c)) {
        c.status = 2;
        c.errText = std::string("gmlrun: cannot start a process: ") + std::strerror(errno) + "\n";
        ++done;
        continue;
      }
      running.push_back(&c);
    }
    if (gStop) {
      for (Child* c : running) kill(c->pid, SIGTERM);
      while (!running.empty()) pump(running);
      std::fprintf(stderr, "gmlrun: batch interrupted\n");
      return 128 + gStop;
    }
    const size_t before = running.size();
    pump(running);
    done += before - running.size();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Each run's warnings and errors, then one table.
  std::vector<std::string> failed;
  for (size_t k = 0; k < children.size(); ++k) {
    for (const auto& l : lines(children[k].errText)) std::fprintf(stderr, "%s: %s\n", stems[k].c_str(), l.c_str());
    if (children[k].status != 0) failed.push_back(spec.artefacts[k]);
  }
  std::printf("batch of %zu artefacts (%s)\n", spec.artefacts.size(), spec.script.c_str());
  std::printf("  %s %s %10s %10s %8s %10s %10s %7s\n", pad("artefact", 28, true).c_str(),
              pad("result", 8, true).c_str(), "base g", "summit g", "cost", "clear mm", "removable", "s");
  double cpuSum = 0;
  for (size_t k = 0; k < children.size(); ++k) {
    const Child& c = children[k];
    cpuSum += c.seconds;
    std::string name = stems[k];
    if (name.size() > 28) name = name.substr(0, 25) + "...";
    if (c.status != 0) {
      std::string why;
      for (const auto& l : lines(c.errText))
        if (l.find("warning:") == std::string::npos) {
          why = l;
          break;
        }
      std::printf("  %s %s %s\n", pad(name, 28, true).c_str(), pad("FAILED", 8, true).c_str(), why.c_str());
      continue;
    }
    const std::string report = (std::filesystem::path(spec.outdir) / (stems[k] + "_report.json")).string();
    std::ifstream in(report);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("parts")) {
      std::printf("  %s %s %10s %10s %8s %10s %10s %7s\n", pad(name, 28, true).c_str(), pad("ok", 8, true).c_str(), "-",
                  "-", "-", "-", "-", fmt(c.seconds, 1).c_str());
      continue;
    }
    double mass[2] = {0, 0}, cost = 0;
    bool removable = true;
    for (const auto& p : j["parts"]) {
      const int side = p.value("name", "") == "summit" ? 1 : 0;
      mass[side] += p.value("mass_g", 0.0);
      cost += p.value("cost", 0.0);
      removable = removable && p.value("removable", false);
    }
    std::printf("  %s %s %10s %10s %8s %10s %10s %7s\n", pad(name, 28, true).c_str(), pad("ok", 8, true).c_str(),
                fmt(mass[0], 1).c_str(), fmt(mass[1], 1).c_str(), fmt(cost, 2).c_str(),
                fmt(j.value("min_clearance_mm", 0.0), 3).c_str(), removable ? "yes" : "NO", fmt(c.seconds, 1).c_str());
  }
  std::printf("  %zu framed, %zu failed; %.1f s in all (the runs took %.1f s together)\n",
              children.size() - failed.size(), failed.size(), wall, cpuSum);
  std::fflush(stdout);
  if (failed.empty()) return 0;
  std::string names;
  for (const auto& f : failed) names += (names.empty() ? "" : ", ") + f;
  std::fprintf(stderr, "gmlrun: %zu of %zu artefacts failed: %s\n", failed.size(), children.size(), names.c_str());
  return 2;
}

}  // namespace gml
