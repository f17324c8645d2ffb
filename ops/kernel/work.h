// work.h: the work meter. Each geometry operator's table row names the unit its work is counted
// in (Cost); while it runs, the dispatcher points the meter at that unit's price and at what
// --max-steps has left, and the kernels tick it as they go. Past the budget a tick throws
// WorkLimitError (limitcheck), so a long kernel stops while it works, not after. Outside the
// interpreter (unit tests, benchmarks) no meter is set and ticks cost nothing.
#pragma once
#include <atomic>
#include <cstdint>

#include "geom.h"

namespace gk {

// What one unit of an operator's work costs against --max-steps, in ticks of 1/64 step. A step
// is ~15 ns of the interpreter's loop; geometry is charged about a step per microsecond, so the
// limit bounds a run's time whatever it spends it on.
enum class Cost : uint8_t { Unset, Call, Test, Probe, Item, Walk, Node, Heavy, Count };

struct CostUnit {
  const char* name;
  uint32_t ticks;  // per unit
  const char* what;
};

inline constexpr CostUnit kCostUnits[] = {
    {"", 0, ""},  // Unset: a core operator, which charges its own counts (a step per element)
    {"call", 0, "nothing beyond the call's one step: a fixed, small amount of work"},
    {"test", 1,
     "1/64 step (~15 ns): a pair of segments, or a ball and a point, tested; a ray-prism interval; a byte written"},
    {"probe", 4,
     "1/16 step (~60 ns): a shadow cell or a piece looked up; a triangle summed; a share of a ray or distance query"},
    {"item", 16, "1/4 step (~250 ns): a point bounded; a vertex or triangle read, classified, copied or indexed"},
    {"walk", 64, "1 step (~1 us): a triangle's edges sorted and matched; a strut solidified; a pixel shaded"},
    {"node", 256,
     "4 steps (~4 us): a segment merged into the lattice graph; a cap triangle's ear tests; a face subdivided"},
    {"heavy", 2048, "32 steps (~30 us): a triangle decimated (its quadrics and heap)"},
};
static_assert(sizeof(kCostUnits) / sizeof(kCostUnits[0]) == size_t(Cost::Count), "one row per Cost");

inline uint64_t costTicks(Cost c, uint64_t n) {
  uint64_t t;
  return __builtin_mul_overflow(n, uint64_t(kCostUnits[size_t(c)].ticks), &t) ? UINT64_MAX : t;
}

// The running operator's meter: its unit's price and its budget, both in ticks. Ticks may come
// from several threads at once (parallelFor), so the count is atomic; tick in blocks of work
// (a segment's pairs, a row of pixels), not per inner test.
class Work {
 public:
  Work(Cost unit, uint64_t budgetTicks) : unit_(unit), budget_(budgetTicks) {}
  void add(uint64_t n) { addTicks(costTicks(unit_, n)); }
  void add(Cost c, uint64_t n) { addTicks(costTicks(c, n)); }
  uint64_t ticks() const { return used_.load(std::memory_order_relaxed); }

 private:
  void addTicks(uint64_t t) {
    const uint64_t before = used_.fetch_add(t, std::memory_order_relaxed);
    if (t > budget_ || before > budget_ - t) throw WorkLimitError("the work passed the steps --max-steps has left");
  }
  Cost unit_;
  uint64_t budget_;
  std::atomic<uint64_t> used_{0};
};

inline std::atomic<Work*> currentWork{nullptr};

// n units of the running operator's work, in its row's unit.
inline void tick(uint64_t n) {
  if (Work* w = currentWork.load(std::memory_order_relaxed)) w->add(n);
}
// n units of shared machinery priced on its own (an Embree scene built, a shadow rastered).
inline void tick(Cost c, uint64_t n) {
  if (Work* w = currentWork.load(std::memory_order_relaxed)) w->add(c, n);
}
// For counts kept as doubles (a kernel's work estimate): clamped, never negative.
inline uint64_t units(double x) { return x > 0 ? uint64_t(x < 1e18 ? x : 1e18) : 0; }

}  // namespace gk
