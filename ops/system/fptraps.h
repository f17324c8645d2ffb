// fptraps.h: floating-point traps off for a scope. The unit tests run with FE_INVALID
// and FE_DIVBYZERO trapping (tests/unit/main.cpp); Embree's SIMD code computes with
// infinities and NaN lanes on purpose, so every call into Embree is wrapped in FpTrapsOff. When
// no trap is on (gmlrun itself), it costs one read of the control word.
#pragma once
#include <cfenv>

namespace gk {

class FpTrapsOff {
 public:
  FpTrapsOff() : saved_(fegetexcept()) {
    if (saved_) fedisableexcept(saved_);
  }
  ~FpTrapsOff() {
    if (saved_) {
      feclearexcept(saved_);  // what Embree raised is not the caller's
      feenableexcept(saved_);
    }
  }
  FpTrapsOff(const FpTrapsOff&) = delete;
  FpTrapsOff& operator=(const FpTrapsOff&) = delete;

 private:
  int saved_;
};

}  // namespace gk
