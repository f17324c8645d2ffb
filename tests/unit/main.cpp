// main.cpp: the doctest entry point for all unit tests in tests/unit/.
// Floating-point traps are on for every test (as libigl's tests have them): an invalid operation
// (0/0, inf-inf, sqrt of a negative, a NaN compared) or a division by zero raises SIGFPE where
// the NaN or infinity is born, and doctest names the test case, instead of the value travelling
// on into a wrong count many lines later. Threads started after this (TBB's workers, the render
// threads) inherit the trap mask. Calls into Embree, whose SIMD lanes compute with infinities on
// purpose, are wrapped in gk::FpTrapsOff (ops/system/fptraps.h).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cfenv>

int main(int argc, char** argv) {
  feenableexcept(FE_INVALID | FE_DIVBYZERO);
  doctest::Context context(argc, argv);
  return context.run();
}
