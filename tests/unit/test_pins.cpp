// test_pins.cpp: clearOfPads, the lattice cleared round a registration pin's pad.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "pins.h"

using namespace gk;

namespace {
double minDist(const Seg& s, V3 a, V3 b) {
  // the least distance between two segments, sampled finely (the test's own oracle)
  double best = INFINITY;
  for (int i = 0; i <= 400; i++) {
    V3 p = s.a + (s.b - s.a) * (i / 400.0);
    V3 d = b - a;
    double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    best = std::min(best, norm(p - (a + d * t)));
  }
  return best;
}
}  // namespace

TEST_CASE("clearOfPads cuts what passes a pad, keeps what joins it at its node") {
  // a pad from (0,0,0) on the plane down to its node (0,0,-10), thick (2) then thin (0.75)
  Lines pad{{{0, 0, 0}, {0, 0, -4}, 2, 2}, {{0, 0, -4}, {0, 0, -10}, 0.75, 0.75}};
  Lines segs{
      {{-10, 1, -2}, {10, 1, -2}, 0.75, 0.75},   // passes the thick part 1 mm off its axis
      {{0, 0, -10}, {5, 0, -5}, 0.75, 0.75},     // the node's own strut, 45 degrees up
      {{20, 20, 0}, {30, 20, 0}, 0.75, 0.75},    // far away
      {{0.5, 0, -1}, {1.5, 0, -2}, 0.75, 0.75},  // a stub beside the pad, wholly inside its reach
  };
  const double gap = 0.5;
  Lines out = clearOfPads(segs, {pad}, gap, 1e-6);
  // the passing strut is cut in two, each piece ending 2 + 0.75 + 0.5 from the pad's axis
  size_t passing = 0, own = 0, far = 0;
  for (const Seg& s : out) {
    if (s.a.y == 1 && s.b.y == 1) {
      passing++;
      CHECK(minDist(s, {0, 0, 0}, {0, 0, -4}) >= 2 + 0.75 + gap - 1e-6);
      CHECK(minDist(s, {0, 0, 0}, {0, 0, -4}) <= 2 + 0.75 + gap + 1e-3);
    }
    if (s.a.x == 0 && s.a.z == -10) {
      own++;
      CHECK(s.b.x == 5);
    }
    if (s.a.x == 20) far++;
  }
  CHECK(passing == 2);
  CHECK(own == 1);
  CHECK(far == 1);
  CHECK(out.size() == 4);  // the stub is gone
  // control: with no pads nothing changes
  CHECK(clearOfPads(segs, {}, gap, 1e-6).size() == segs.size());
}
