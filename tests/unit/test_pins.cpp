// test_pins.cpp: the registration pins (pins.cpp): clearOfPads, the lattice cleared round a
// pin's pad; pinsSymmetric, whether a turn of the summit maps the sites onto themselves; onLines;
// and addPin, a pin or a socket built into a half's flat face, the half closed and its volume
// changed by the pin's.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "mesh_check.h"
#include "pins.h"
#include "test_meshes.h"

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

TEST_CASE("pinsSymmetric: a square's corners turn onto themselves, three of them do not") {
  for (int axis = 0; axis < 3; ++axis) {
    CAPTURE(axis);
    const int b = (axis + 1) % 3, d = (axis + 2) % 3;
    auto at = [&](double u, double v) {
      V3 p{7, 7, 7};  // the plane's height along the axis
      p[b] = u;
      p[d] = v;
      return p;
    };
    const V3 c = at(0, 0);
    const std::vector<V3> square{at(-5, -5), at(5, -5), at(5, 5), at(-5, 5)};
    CHECK(pinsSymmetric(square, c, axis, 1e-9));                                        // 90 degrees
    CHECK(pinsSymmetric({at(-8, -3), at(8, 3)}, c, axis, 1e-9));                        // 180 degrees
    CHECK(pinsSymmetric({at(-8, -3), at(8, -3), at(8, 3), at(-8, 3)}, c, axis, 1e-9));  // a rectangle
    CHECK_FALSE(pinsSymmetric({square[0], square[1], square[2]}, c, axis, 1e-9));
    CHECK_FALSE(pinsSymmetric({at(-8, -3), at(8, -3), at(0, 3)}, c, axis, 1e-9));
    // within the tolerance, a corner moved a little still counts; beyond it, not
    CHECK(pinsSymmetric({at(-8, -3), at(8.001, 3)}, c, axis, 0.01));
    CHECK_FALSE(pinsSymmetric({at(-8, -3), at(8.1, 3)}, c, axis, 0.01));
  }
}

TEST_CASE("onLines: a point within tol of a segment, its ends included") {
  const Lines l{{{0, 0, 0}, {10, 0, 0}, 1, 1}};
  CHECK(onLines({5, 0.5, 0}, l, 0.5));
  CHECK_FALSE(onLines({5, 0.5, 0}, l, 0.49));
  CHECK(onLines({10.3, 0, 0.39}, l, 0.5));  // beyond the end, 0.49 from it
  CHECK_FALSE(onLines({10.3, 0, 0.41}, l, 0.5));
  CHECK_FALSE(onLines({0, 0, 0}, Lines{}, 1));
}

TEST_CASE("addPin: a pin adds and a socket takes its volume, the half stays closed and manifold") {
  // a 20 mm box standing for a base whose cut face is its top, z = 20, facing +z
  const Mesh half = testmesh::cube({0, 0, 0}, {20, 20, 20});
  const double apothem = 2, height = 3, chamfer = 0.5;
  const int sides = 8;
  const double area = sides * apothem * apothem * std::tan(M_PI / sides);  // the octagon's
  for (bool socket : {false, true}) {
    CAPTURE(socket);
    PinStats st;
    const Mesh m =
        addPin(half, {0, 0, 20}, {0, 0, 1}, {0, 0, 1}, {10, 10, 20}, apothem, height, chamfer, sides, socket, 1, &st);
    const MeshStats a = analyze(m);
    CHECK(a.closed());
    CHECK(a.manifold());
    CHECK(a.oriented);
    CHECK(a.components == 1);
    CHECK(a.volume == doctest::Approx(8000 + (socket ? -st.volume : st.volume)).epsilon(1e-9));
    // the pin's volume: the prism's, less its chamfer (never more than the whole prism); a
    // socket has a flat ceiling, the whole prism
    CHECK(st.volume <= area * height + 1e-9);
    CHECK(st.volume >= area * (height - chamfer) - 1e-9);
    if (socket) CHECK(st.volume == doctest::Approx(area * height));
    CHECK(st.room == doctest::Approx(10));  // from the centre to the face's edge
    CHECK(st.capTriangles > 0);
    CHECK(st.fillTriangles > 0);
    // nothing of it below the box or outside its sides
    const Box b = m.bbox();
    CHECK(b.min.z == 0);
    CHECK(b.max.z == doctest::Approx(socket ? 20 : 20 + height));
  }
  // too near the edge for the margin, or off the face: refused
  CHECK_THROWS_AS(
      addPin(half, {0, 0, 20}, {0, 0, 1}, {0, 0, 1}, {1.5, 10, 20}, apothem, height, chamfer, sides, false, 1),
      GeomError);
  CHECK_THROWS_AS(
      addPin(half, {0, 0, 20}, {0, 0, 1}, {0, 0, 1}, {30, 10, 20}, apothem, height, chamfer, sides, false, 1),
      GeomError);
}
