// timing.h: what the C++ benchmarks share: wall time of a call, and the median of several.
#pragma once
#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

namespace benchutil {

inline double seconds(const std::function<void()>& f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The calling thread's CPU seconds so far (not counting time it waited for a core).
inline double threadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Median time of `runs` calls of f; *cpu, when given, gets the median of their thread CPU time
// (on a shared host a call waits for a core now and then: its wall time, not its CPU time).
inline double median(int runs, const std::function<void()>& f, double* cpu = nullptr) {
  std::vector<double> t, c;
  for (int i = 0; i < runs; ++i) {
    const double c0 = threadSeconds();
    t.push_back(seconds(f));
    c.push_back(threadSeconds() - c0);
  }
  std::sort(t.begin(), t.end());
  std::sort(c.begin(), c.end());
  if (cpu) *cpu = c[c.size() / 2];
  return t[t.size() / 2];
}

}  // namespace benchutil
