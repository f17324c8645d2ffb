// timing.h: what the C++ benchmarks share: wall time of a call, and the median of several.
#pragma once
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace benchutil {

inline double seconds(const std::function<void()>& f) {
  auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Median time of `runs` calls of f.
inline double median(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) t.push_back(seconds(f));
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace benchutil
