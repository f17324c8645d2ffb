// parallel.cpp: parallelFor's pool. oneTBB keeps one set of worker threads for the process; an
// arena per thread count caps a loop at maxThreads() and numbers its threads 0..T-1, which is what
// per-thread accumulators index by.
#include "parallel.h"

#include <map>
#include <memory>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace gk::detail {

namespace {
tbb::task_arena& arenaFor(unsigned threads) {
  static std::mutex m;
  // Never destroyed: a loop may still run in a detached thread while statics are torn down.
  static auto* arenas = new std::map<unsigned, std::unique_ptr<tbb::task_arena>>;
  std::lock_guard<std::mutex> lock(m);
  auto& a = (*arenas)[threads];
  if (!a) a = std::make_unique<tbb::task_arena>(int(threads));
  return *a;
}
}  // namespace

void parallelBlocks(size_t n, size_t block, unsigned threads, BlockFn fn, void* body) {
  arenaFor(threads).execute([&] {
    // simple_partitioner: blocks of at most `block` items, as many as the old hand-out gave, so a
    // slow item holds up no more than its block.
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, block),
        [&](const tbb::blocked_range<size_t>& r) {
          const unsigned w = unsigned(tbb::this_task_arena::current_thread_index());
          // Isolated: a body that waits on TBB inside (a nested loop, Embree's BVH build) takes
          // no other block of this loop meanwhile, which would share its worker's accumulators.
          tbb::this_task_arena::isolate([&] { fn(body, r.begin(), r.end(), w); });
        },
        tbb::simple_partitioner());
  });
}

}  // namespace gk::detail
