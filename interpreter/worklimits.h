// worklimits.h: limits on the work an operator may take on, checked before it starts (the
// interpreter's own step, memory and stack limits live in Interp::limits).
#pragma once
#include <cstdint>

namespace gml {

struct WorkLimits {
  // clip refuses to make more segments than this (--max-struts). 20 M struts are ~1 GB as lines
  // and far more as meshes; a real frame has thousands to a few hundred thousand.
  uint64_t maxStruts = 20'000'000;
};

inline WorkLimits& workLimits() {
  static WorkLimits w;
  return w;
}

}  // namespace gml
