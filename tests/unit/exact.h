// exact.h: exact geometric predicates for the tests (the solidify property checks): the sign of
// orient3d and orient2d for double inputs, evaluated in floating point with an error bound and,
// when the bound cannot decide, exactly in floating-point expansion arithmetic (each value a sum
// of non-overlapping doubles, so no rounding is ever lost). Round-to-nearest doubles, no
// underflow (inputs are millimetres, far from 1e-150).
#pragma once
#include "geom.h"

namespace exact {

// Sign (-1, 0, 1) of det[a-d; b-d; c-d]: positive when d lies below the plane through a, b, c
// seen with a, b, c counter-clockwise from above.
int orient3d(const gk::V3& a, const gk::V3& b, const gk::V3& c, const gk::V3& d);

// Sign of (a-c) x (b-c) in the plane of coordinates i, j (0..2) of the points: positive when
// a, b, c turn counter-clockwise.
int orient2d(const gk::V3& a, const gk::V3& b, const gk::V3& c, int i, int j);

// How often the floating-point filter could not decide and the exact path ran (for the tests'
// proof that the exact path is exercised).
long exactEvaluations();

}  // namespace exact
