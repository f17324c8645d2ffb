// test_orient.cpp: the six turns of -D up=... and the footprint (orient.cpp). Each turn is a
// proper rotation taking its axis to +z; a turned mesh keeps its volume, area and closedness, and
// the turn's inverse (its transpose) brings every vertex back. The footprint is the area of the
// hull of what the artefact stands on.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mesh_check.h"
#include "orient.h"
#include "test_meshes.h"

using namespace gk;

namespace {

const char* kUps[] = {"x", "y", "z", "-x", "-y", "-z"};

V3 axisOf(const std::string& up) {
  const double s = up[0] == '-' ? -1 : 1;
  const char a = up.back();
  return a == 'x' ? V3(s, 0, 0) : a == 'y' ? V3(0, s, 0) : V3(0, 0, s);
}

double det(const Turn& t) { return dot(t[0], cross(t[1], t[2])); }

Turn transpose(const Turn& t) {
  return {V3{t[0].x, t[1].x, t[2].x}, V3{t[0].y, t[1].y, t[2].y}, V3{t[0].z, t[1].z, t[2].z}};
}

// An asymmetric closed mesh: a box with a sphere on one corner, off the origin.
Mesh lopsided() {
  return testmesh::concat(testmesh::cube({1, 2, 3}, {5, 4, 9}), testmesh::icosphere(1.5, 2, {6, 5, 10}));
}

}  // namespace

TEST_CASE("orient: each turn is a proper rotation taking its axis to +z") {
  for (const char* up : kUps) {
    CAPTURE(up);
    const Turn t = turnFor(up);
    CHECK(det(t) == doctest::Approx(1));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) CHECK(dot(t[i], t[j]) == doctest::Approx(i == j ? 1 : 0));  // orthonormal rows
    const V3 z = applyTurn(t, axisOf(up));
    CHECK(norm(z - V3(0, 0, 1)) < 1e-15);
    // and the opposite axis to -z
    const V3 down = applyTurn(t, axisOf(up) * -1.0);
    CHECK(norm(down - V3(0, 0, -1)) < 1e-15);
  }
  CHECK(norm(applyTurn(turnFor("z"), V3(1, 2, 3)) - V3(1, 2, 3)) == 0);  // z up: no turn
}

TEST_CASE("orient: a turned mesh keeps its volume and area, and the inverse turn brings it back") {
  const Mesh m = lopsided();
  const MeshStats s0 = analyze(m);
  REQUIRE(s0.closed());
  for (const char* up : kUps) {
    CAPTURE(up);
    const Turn t = turnFor(up);
    const Mesh turned = turnMesh(m, t);
    CHECK(turned.F == m.F);
    const MeshStats s = analyze(turned);
    CHECK(s.closed());
    CHECK(s.oriented);
    CHECK(s.volume == doctest::Approx(s0.volume).epsilon(1e-12));  // positive: no mirror
    CHECK(s.area == doctest::Approx(s0.area).epsilon(1e-12));
    // the box's extent along the chosen axis becomes its height
    const V3 a = axisOf(up);
    const Box b0 = m.bbox(), b = turned.bbox();
    const double along = std::fabs(dot(b0.size(), V3(std::fabs(a.x), std::fabs(a.y), std::fabs(a.z))));
    CHECK(b.size().z == doctest::Approx(along));
    const Mesh back = turnMesh(turned, transpose(t));
    double gap = 0;
    for (size_t i = 0; i < m.V.size(); ++i) gap = std::max(gap, norm(back.V[i] - m.V[i]));
    CHECK(gap < 1e-12);
  }
  CHECK_THROWS_AS(turnFor("up"), GeomError);
  CHECK_THROWS_AS(turnFor("+z"), GeomError);
  CHECK_THROWS_AS(turnFor(""), GeomError);
}

TEST_CASE("orient: the footprint is the hull of what the mesh stands on") {
  // a 4 x 3 box stands on its 12 mm2 base, whatever the band below its height
  const Mesh box = testmesh::cube({0, 0, 0}, {4, 3, 10});
  CHECK(footprintArea(box, 0) == doctest::Approx(12));
  CHECK(footprintArea(box, 5) == doctest::Approx(12));
  // on its side (x up): the 3 x 10 face
  CHECK(footprintArea(turnMesh(box, turnFor("x")), 1e-9) == doctest::Approx(30));
  // an L of two boxes: the hull of the L's foot (a 4 x 3 rectangle and a trapezoid over it, 4
  // wide at y = 3, 1 wide at y = 7), more than the foot's own area (12 + 4)
  const Mesh ell = testmesh::concat(testmesh::cube({0, 0, 0}, {4, 3, 1}), testmesh::cube({0, 3, 0}, {1, 7, 1}));
  CHECK(footprintArea(ell, 0) == doctest::Approx(12 + 0.5 * (4 + 1) * 4));
  // a sphere touches its shelf at a point; a band takes the widest ring of vertices within it, a
  // regular 64-gon of area 32 R^2 sin(2 pi / 64), about pi (r^2 - (r - band)^2)
  const Mesh ball = testmesh::uvSphere(5, 180, 64);
  CHECK(footprintArea(ball, 0) == doctest::Approx(0));
  const double band = 1.0;
  double R = 0;
  for (const V3& p : ball.V)
    if (p.z <= -5 + band) R = std::max(R, std::hypot(p.x, p.y));
  CHECK(R == doctest::Approx(3).epsilon(0.05));
  CHECK(footprintArea(ball, band) == doctest::Approx(32 * R * R * std::sin(2 * std::numbers::pi / 64)));
  CHECK(footprintArea(Mesh{}, 1) == 0);
}
