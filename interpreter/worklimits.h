// worklimits.h: limits on the work an operator may take on, checked before it starts (the
// interpreter's own step, memory and stack limits live in Interp::limits).
#pragma once
#include <cstdint>

namespace gml {

struct WorkLimits {
  // clip refuses to make more segments than this (--max-struts). A real frame has thousands of
  // strut lines (a 30 cm artefact at 2 mm cells ~300 000); 2 M are 128 MB as lines and several
  // GB once meshed, so more is a mistake in the parameters, refused before any work.
  uint64_t maxStruts = 2'000'000;
};

inline WorkLimits& workLimits() {
  static WorkLimits w;
  return w;
}

}  // namespace gml
