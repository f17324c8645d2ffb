// process_heap.cpp: see process_heap.h.
#include "process_heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace gk {

// Page faults are expensive on this kind of machine (a VM): a frame job takes one per 4 KB page
// it touches, and they were about a fifth of a small job's time. So the heap is set up
// for transparent huge pages (2 MB a fault) and to keep what is freed for reuse: one arena (the
// worker threads' allocations come from it too), a large virtual reserve that brk takes in one
// step, marked MADV_HUGEPAGE, and no trimming or mmap of blocks under 32 MB: about a fifteenth of
// the faults, for a peak RSS about a fifth higher (what is freed is kept). Nothing is touched
// here, so an unused reserve costs address space only. (glibc's own glibc.malloc.hugetlb=1
// tunable does the same and also marks blocks over 32 MB, but only from the environment.)
// GMLRUN_PLAIN_HEAP=1 leaves glibc's defaults, to compare.
void setUpProcessHeap() {
  if (const char* e = getenv("GMLRUN_PLAIN_HEAP"); e && *e && *e != '0') return;
  constexpr size_t kReserve = size_t(1) << 30, kHuge = size_t(2) << 20;
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, int(kReserve / 2));
  mallopt(M_TOP_PAD, int(kReserve / 2));
  char* lo = static_cast<char*>(sbrk(0));
  void* volatile probe = malloc(kHuge);  // grows the heap by the pad: one brk (volatile: kept)
  free(probe);
  char* hi = static_cast<char*>(sbrk(0));
  mallopt(M_TOP_PAD, int(kHuge));  // later growth (past the reserve) in 2 MB steps
  auto start = reinterpret_cast<uintptr_t>(lo + kHuge - 1) & ~(kHuge - 1);
  if (hi > reinterpret_cast<char*>(start))
    madvise(reinterpret_cast<void*>(start), size_t(hi - reinterpret_cast<char*>(start)), MADV_HUGEPAGE);
}

}  // namespace gk
