// parallel.h: the kernel's one data-parallel loop, on one persistent pool of threads (oneTBB,
// parallel.cpp) shared by every caller. Work is handed out in blocks that idle threads steal, so
// items of very different cost (a strut far from the artefact against one along its surface)
// still balance over the threads. The header keeps TBB out of its includers: the body is called
// through one pointer per block.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>

namespace gk {

// The most threads a kernel loop uses: setLatticeThreads(n) if set, else the cores (at most 8).
unsigned maxThreads();

namespace detail {
using BlockFn = void (*)(void* body, size_t begin, size_t end, unsigned worker);
// Runs fn(body, b, e, worker) over [0, n) in blocks of about `block` items on `threads` threads
// of the pool (the caller among them); rethrows the first exception once every block has stopped.
void parallelBlocks(size_t n, size_t block, unsigned threads, BlockFn fn, void* body);
}  // namespace detail

// Runs body(begin, end, worker) over [0, n) in blocks, on up to maxThreads() threads when
// n >= minParallel, else on the calling thread alone (worker 0). worker < maxThreads() names
// the thread, for per-thread accumulators: no two blocks with the same worker run at once. Set
// minParallel from the cost of one item against handing out a block (a few microseconds); a
// distance query costs 1-5 us, a strut's support ~50 us. The first exception a body throws is
// rethrown once all threads have stopped taking blocks.
template <class F>
void parallelFor(size_t n, size_t minParallel, F&& body) {
  const unsigned T = n >= minParallel && n > 1 ? std::max(1u, maxThreads()) : 1;
  if (T == 1) {
    if (n) body(size_t(0), n, 0u);
    return;
  }
  using Body = std::remove_reference_t<F>;
  const size_t block = std::max<size_t>(1, n / (size_t(T) * 16));
  detail::parallelBlocks(
      n, block, T, [](void* f, size_t b, size_t e, unsigned w) { (*static_cast<Body*>(f))(b, e, w); },
      const_cast<void*>(static_cast<const void*>(&body)));
}

}  // namespace gk
