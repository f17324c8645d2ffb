// test_fptraps.cpp: the unit tests run with FE_INVALID and FE_DIVBYZERO trapping (main.cpp), on
// every thread a kernel loop uses, and FpTrapsOff (the guard around Embree) lifts and restores them.
#include <doctest/doctest.h>

#include "fptraps.h"
#include "parallel.h"

#include <atomic>
#include <cfenv>

namespace {
constexpr int kTraps = FE_INVALID | FE_DIVBYZERO;
}

TEST_CASE("fp traps: on in the unit tests, on every worker of the parallel loop") {
  CHECK((fegetexcept() & kTraps) == kTraps);
  std::atomic<int> off{0}, seen{0};
  gk::parallelFor(64, 1, [&](size_t b, size_t e, unsigned) {
    for (size_t i = b; i < e; ++i) {
      ++seen;
      if ((fegetexcept() & kTraps) != kTraps) ++off;
    }
  });
  CHECK(seen == 64);
  CHECK(off == 0);
}

TEST_CASE("fp traps: FpTrapsOff lifts them for its scope, clears what was raised, restores them") {
  {
    gk::FpTrapsOff guard;
    CHECK(fegetexcept() == 0);
    volatile double zero = 0.0;
    volatile double nan = zero / zero;  // would be SIGFPE with the traps on
    CHECK(nan != nan);
    CHECK(fetestexcept(FE_INVALID) != 0);
  }
  CHECK((fegetexcept() & kTraps) == kTraps);
  CHECK(fetestexcept(FE_INVALID) == 0);
}
