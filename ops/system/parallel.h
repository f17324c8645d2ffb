// parallel.h: the kernel's one data-parallel loop. Work is handed out in blocks taken in turn,
// so items of very different cost (a strut far from the artefact against one along its
// surface) still balance over the threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace gk {

// The most threads a kernel loop uses: setLatticeThreads(n) if set, else the cores (at most 8).
unsigned maxThreads();

// Runs body(begin, end, worker) over [0, n) in blocks, on up to maxThreads() threads when
// n >= minParallel, else on the calling thread alone (worker 0). worker < maxThreads() names
// the thread, for per-thread accumulators. Set minParallel from the cost of one item: starting
// a thread costs ~50 us here, a distance query 1-5 us, a strut's support ~50 us. The first
// exception a body throws is rethrown once all threads have stopped.
template <class F>
void parallelFor(size_t n, size_t minParallel, F&& body) {
  const unsigned T = n >= minParallel && n > 1 ? std::max(1u, maxThreads()) : 1;
  if (T == 1) {
    if (n) body(size_t(0), n, 0u);
    return;
  }
  const size_t block = std::max<size_t>(1, n / (size_t(T) * 16));
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(T);
  auto work = [&](unsigned w) {
    try {
      for (;;) {
        size_t b = next.fetch_add(block);
        if (b >= n || failed.load(std::memory_order_relaxed)) break;
        body(b, std::min(n, b + block), w);
      }
    } catch (...) {
      errors[w] = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(T - 1);
  for (unsigned w = 1; w < T; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace gk
