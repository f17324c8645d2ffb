// test_solid_check.cpp: the checks of test_solidify_props.cpp prove themselves on controls:
// exact predicates against integer arithmetic, closed and open and folded meshes, triangles that
// cross or miss by a hair or touch, winding numbers, surface reach and the union oracle.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "exact.h"
#include "solid_check.h"
#include "solidify.h"
#include "strut_graphs.h"
#include "test_meshes.h"

using gk::Mesh;
using gk::V3;
using namespace solidcheck;

namespace {

// Sign of det[a-d; b-d; c-d] for integer coordinates (|x| < 2^26), exactly in 128 bits.
int orientInt(const long long* a, const long long* b, const long long* c, const long long* d) {
  __int128 m[3][3];
  for (int k = 0; k < 3; k++) {
    m[0][k] = a[k] - d[k];
    m[1][k] = b[k] - d[k];
    m[2][k] = c[k] - d[k];
  }
  const __int128 det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

Mesh tri2(V3 a, V3 b, V3 c, V3 d, V3 e, V3 f) { return Mesh{{a, b, c, d, e, f}, {{0, 1, 2}, {3, 4, 5}}}; }

}  // namespace

TEST_CASE("exact predicates: orient3d and orient2d against 128-bit integers on nearly flat points") {
  strutgen::Rng r(7);
  const long before = exact::exactEvaluations();
  int agree = 0, zeros = 0, naiveWrong = 0;
  const int n = 20000;
  for (int t = 0; t < n; t++) {
    long long p[4][3];
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) p[i][k] = (long long)(r.next() % (1u << 26)) - (1 << 25);
    // d on the plane of a, b, c (integer combination), then nudged by -1, 0 or 1 per coordinate.
    const long long s = r.below(5) - 2, u = r.below(5) - 2;
    for (int k = 0; k < 3; k++)
      p[3][k] = p[0][k] + s * (p[1][k] - p[0][k]) + u * (p[2][k] - p[0][k]) + (r.below(3) - 1);
    V3 q[4];
    for (int i = 0; i < 4; i++) q[i] = V3(double(p[i][0]), double(p[i][1]), double(p[i][2]));
    const int want = orientInt(p[0], p[1], p[2], p[3]);
    agree += exact::orient3d(q[0], q[1], q[2], q[3]) == want;
    zeros += want == 0;
    const V3 ad = q[0] - q[3], bd = q[1] - q[3], cd = q[2] - q[3];
    const double naive = dot(ad, cross(bd, cd));
    naiveWrong += (naive > 0 ? 1 : naive < 0 ? -1 : 0) != want;
    // orient2d on the (x, y) projection: (a-c) x (b-c).
    const __int128 o2 =
        (__int128)(p[0][0] - p[2][0]) * (p[1][1] - p[2][1]) - (__int128)(p[0][1] - p[2][1]) * (p[1][0] - p[2][0]);
    CHECK(exact::orient2d(q[0], q[1], q[2], 0, 1) == (o2 > 0 ? 1 : o2 < 0 ? -1 : 0));
  }
  CHECK(agree == n);
  CHECK(zeros > n / 50);                      // many exactly coplanar cases
  CHECK(naiveWrong > 0);                      // where plain doubles get the sign wrong
  CHECK(exact::exactEvaluations() > before);  // and the exact path decided them
  // Points off round numbers: a point a hair (one ulp of z) above and below a tilted plane.
  const V3 a{0.1, 0.2, 0.3}, b{1.7, 0.3, 0.3}, c{0.4, 2.9, 0.3};
  const V3 up{0.6, 0.7, std::nextafter(0.3, 1.0)}, down{0.6, 0.7, std::nextafter(0.3, 0.0)}, on{0.6, 0.7, 0.3};
  CHECK(exact::orient3d(a, b, c, up) == -exact::orient3d(a, b, c, down));
  CHECK(exact::orient3d(a, b, c, up) != 0);
  CHECK(exact::orient3d(a, b, c, on) == 0);
}

TEST_CASE("solid checks: closed, open, flipped and pinched meshes") {
  const Mesh cube = testmesh::cube({0, 0, 0}, {2, 2, 2});
  const Topology t = topology(cube);
  CHECK(t.closed());
  CHECK(t.manifold());
  CHECK(t.oriented());
  CHECK(t.shells == 1);
  CHECK(t.volume == doctest::Approx(8));
  Mesh open = cube;
  open.F.pop_back();
  CHECK(!topology(open).closed());
  Mesh flipped = cube;
  std::swap(flipped.F[0][1], flipped.F[0][2]);
  CHECK(!topology(flipped).oriented());
  Mesh inside = cube;
  for (auto& f : inside.F) std::swap(f[1], f[2]);
  CHECK(topology(inside).inwardShells == 1);
  // Two cubes sharing one corner vertex by index: closed, edges fine, the vertex is pinched.
  Mesh two = testmesh::concat(cube, testmesh::cube({2, 2, 2}, {3, 3, 3}));
  const uint32_t shared = uint32_t(cube.V.size());
  uint32_t corner = 0, other = 0;
  for (uint32_t i = 0; i < cube.V.size(); i++)
    if (cube.V[i].x == 2 && cube.V[i].y == 2 && cube.V[i].z == 2) corner = i;
  for (uint32_t i = shared; i < two.V.size(); i++)
    if (two.V[i].x == 2 && two.V[i].y == 2 && two.V[i].z == 2) other = i;
  for (auto& f : two.F)
    for (auto& v : f)
      if (v == other) v = corner;
  const Topology tt = topology(two);
  CHECK(tt.closed());
  CHECK(tt.fanVertices == 1);
  CHECK(tt.shells == 2);
  CHECK(selfIntersections(cube).pairs == 0);
  CHECK(selfIntersections(two).pairs == 0);  // they meet only at the shared vertex
}

TEST_CASE("solid checks: triangles that cross by a hair, miss by a hair, touch or share") {
  const V3 a{0.1, 0.2, 0.3}, b{1.7, 0.3, 0.3}, c{0.4, 2.9, 0.3};
  const double z = 0.3, below = std::nextafter(z, 0.0), above = std::nextafter(z, 1.0);
  // A vertical triangle whose lowest corner dips one ulp below the horizontal one, inside it.
  CHECK(selfIntersections(tri2(a, b, c, {0.6, 0.7, below}, {0.6, 0.9, 2}, {0.8, 0.7, 2})).pairs == 1);
  CHECK(selfIntersections(tri2(a, b, c, {0.6, 0.7, above}, {0.6, 0.9, 2}, {0.8, 0.7, 2})).pairs == 0);
  CHECK(selfIntersections(tri2(a, b, c, {0.6, 0.7, z}, {0.6, 0.9, 2}, {0.8, 0.7, 2})).pairs == 1);  // touching
  // Touching at a corner: legal only as the same vertex index.
  CHECK(selfIntersections(tri2(a, b, c, b, {2, 1, 2}, {2, 0, 2})).pairs == 1);
  CHECK(selfIntersections(Mesh{{a, b, c, {2, 1, 2}, {2, 0, 2}}, {{0, 1, 2}, {1, 3, 4}}}).pairs == 0);
  // Sharing a vertex, and crossing elsewhere: the second triangle pierces the first.
  CHECK(selfIntersections(Mesh{{a, b, c, {0.5, 0.5, -1}, {0.5, 0.6, 1}}, {{0, 1, 2}, {0, 3, 4}}}).pairs == 1);
  // Sharing an edge: a fold flat onto the first is an intersection, the neighbour is not.
  CHECK(selfIntersections(Mesh{{a, b, c, {0.5, -2, 0.3}}, {{0, 1, 2}, {1, 0, 3}}}).pairs == 0);
  CHECK(selfIntersections(Mesh{{a, b, c, {0.5, 0.5, 0.3}}, {{0, 1, 2}, {1, 0, 3}}}).pairs == 1);
  // Coplanar, overlapping, no shared vertex; and coplanar apart.
  CHECK(selfIntersections(tri2(a, b, c, {0.5, 0.5, z}, {3, 0.5, z}, {0.5, 3, z})).pairs == 1);
  CHECK(selfIntersections(tri2(a, b, c, {5, 5, z}, {6, 5, z}, {5, 6, z})).pairs == 0);
  // Two overlapping cubes cross; two cubes sharing a face position (own vertices) touch.
  const Mesh c1 = testmesh::cube({0, 0, 0}, {2, 2, 2});
  CHECK(selfIntersections(testmesh::concat(c1, testmesh::cube({1, 1, 1}, {3, 3, 3}))).pairs > 0);
  CHECK(selfIntersections(testmesh::concat(c1, testmesh::cube({2, 0, 0}, {4, 2, 2}))).pairs > 0);
  CHECK(selfIntersections(testmesh::concat(c1, testmesh::cube({2.5, 0, 0}, {4, 2, 2}))).pairs == 0);
}

TEST_CASE("solid checks: winding number, surface reach and axis points on one strut") {
  const Mesh cube = testmesh::cube({0, 0, 0}, {2, 2, 2});
  CHECK(winding(cube, {1, 1, 1}) == doctest::Approx(1).epsilon(1e-12));
  CHECK(winding(cube, {3, 1, 1}) == doctest::Approx(0).epsilon(1e-12));
  const gk::Lines strut = {{{0, 0, 0}, {4, 1, 0}, 1.0, 0.5}};
  const Mesh m = gk::solidify(strut, gk::SolidifyOptions{});
  const Reach r = surfaceReach(m, strut);
  CHECK(r.vertexWorst == doctest::Approx(1).epsilon(1e-9));  // corners sit at the radius
  CHECK(r.sampleWorst <= 1 + 1e-9);
  CHECK(axisPointsOutside(m, strut) == 0);
  const gk::Lines thinner = {{{0, 0, 0}, {4, 1, 0}, 0.9, 0.45}};
  CHECK(surfaceReach(m, thinner).vertexWorst == doctest::Approx(1 / 0.9).epsilon(1e-9));
  const gk::Lines beside = {{{0, 3, 0}, {4, 4, 0}, 1.0, 0.5}};
  CHECK(axisPointsOutside(m, beside) == 4);
  // Two struts leaving the same end the same way: that end is on the cap (inside the closed
  // solid), which the exact on-surface test tells from a point just outside it.
  const gk::Lines twoWays = {{{0, 0, 0}, {4, 1, 0}, 1.0, 0.5}, {{0, 0, 0}, {2, 0.5, 0}, 1.0, 0.75}};
  CHECK(onSurface(m, {0, 0, 0}, 0));
  CHECK(!onSurface(m, {-1e-12, 0, 0}, 0));
  CHECK(onSurface(m, {-1e-12, 0, 0}, 1e-9));
  CHECK(!onSurface(m, {-1e-6, 0, 0}, 1e-9));
  CHECK(axisPointsOutside(m, twoWays) == 0);
  const gk::Lines twoWaysOut = {{{-1e-6, 0, 0}, {4, 1, 0}, 1.0, 0.5}, {{-1e-6, 0, 0}, {2, 0.5, 0}, 1.0, 0.75}};
  CHECK(axisPointsOutside(m, twoWaysOut) == 1);
  // Its shape for the union: 2 x 8 corners, the mesh's volume is the frustum's.
  CHECK(strutCorners(strut[0], 8).size() == 16);
  const double L = std::sqrt(17.0), A = 2 * std::sqrt(2.0);  // octagon area = 2 sqrt(2) r^2
  CHECK(topology(m).volume == doctest::Approx(L / 3 * (A + A * 0.25 + A * 0.5)).epsilon(1e-9));
}

TEST_CASE("solid checks: Manifold's union of strut shapes against closed forms") {
  const gk::Seg s{{0, 0, 0}, {4, 1, 0}, 1.0, 0.5};
  const gk::Seg back{{4, 1, 0}, {0, 0, 0}, 0.5, 1.0};  // the same shape, listed the other way
  const gk::Seg far{{10, 0, 0}, {10, 0, 3}, 1.0, 1.0};
  UnionAnswer ans;
  std::string why;
  // Like the CLI tests' oracles, a missing Manifold fails (tests/run_all.sh installs it).
  const bool ok = unionVolumes({{s}, {s, back}, {s, far}}, 8, ans, why);
  INFO(why);
  REQUIRE(ok);
  MESSAGE("Manifold's controls: " << ans.controls);
  const double L = std::sqrt(17.0), A = 2 * std::sqrt(2.0);
  const double v = L / 3 * (A + A * 0.25 + A * 0.5);
  CHECK(ans.volumes[0] == doctest::Approx(v).epsilon(1e-9));
  CHECK(ans.volumes[1] == doctest::Approx(v).epsilon(1e-9));
  CHECK(ans.volumes[2] == doctest::Approx(v + 3 * A).epsilon(1e-9));
}

TEST_CASE("solid checks: the ray-integrated union against closed forms") {
  // Square struts (4 sides) share their frame when collinear: two overlapping by half along one
  // axis are one strut of the joined length; eight-sided ones at a node, and a strut beside them.
  const V3 a{0.1, 0.2, 0.3}, d = normalized(V3{4, 1, 0.5});
  const double r = 0.7, sq = 2 * r * r;  // the square's area
  const gk::Seg s1{a, a + d * 4, r, r}, s2{a + d * 2, a + d * 6, r, r};
  const gk::Seg t1{a, a + d * 3, 1.0, 0.5}, t2{a, a + V3{0, 0, 3}, 1.0, 0.5}, far{{10, 0, 0}, {10, 0, 3}, 1.0, 1.0};
  const double frustum = 3.0 / 3 * (2 * std::sqrt(2.0)) * (1 + 0.25 + 0.5), prism = 3 * 2 * std::sqrt(2.0);
  for (double h : {0.1, 0.05}) {
    const double two = rayUnionVolume({s1, s2}, 4, h), twice = rayUnionVolume({t1, t1}, 8, h);
    const double apart = rayUnionVolume({t1, far}, 8, h), node = rayUnionVolume({t1, t2}, 8, h);
    MESSAGE("pitch " << h << ": overlapping squares off by " << (two - 6 * sq) / (6 * sq) * 100 << " %, a strut twice "
                     << (twice - frustum) / frustum * 100 << " %, two at a node " << node);
    CHECK(two == doctest::Approx(6 * sq).epsilon(0.002));
    CHECK(twice == doctest::Approx(frustum).epsilon(0.002));
    CHECK(apart == doctest::Approx(frustum + prism).epsilon(1e-9));  // no overlap: exact
    CHECK(node < 2 * frustum);
    CHECK(node > frustum);
  }
}

TEST_CASE("solid checks: solidify's own output, joined and overlapping off its nodes") {
  // Two struts at a node: one shell, no intersections. Two struts whose sleeves overlap with
  // axes 1.5 apart (radius 1) and no shared node: two shells, and their sleeves cross.
  const gk::Lines joined = {{{0, 0, 0}, {10, 0, 0}, 1, 1}, {{0, 0, 0}, {0, 10, 0}, 1, 1}};
  gk::SolidifyStats st;
  const Mesh a = gk::solidify(joined, gk::SolidifyOptions{.joints = gk::SolidifyJoints::hull}, &st);
  CHECK(topology(a).shells == 1);
  CHECK(selfIntersections(a).pairs == 0);
  // The exact joint stays within the radius.
  const Mesh e = gk::solidify(joined, gk::SolidifyOptions{.joints = gk::SolidifyJoints::exact});
  CHECK(topology(e).shells == 1);
  CHECK(selfIntersections(e).pairs == 0);
  CHECK(surfaceReach(e, joined).sampleWorst <= 1 + 1e-6);
  // Its node hull bulges past the radius (the hull spans the two rings), inside its node bound.
  const std::vector<gk::NodeBound> none;
  CHECK(surfaceReach(a, joined).sampleWorst > 1.02);
  CHECK(surfaceReach(a, joined, &none, 1e-4).unbounded > 0);
  CHECK(surfaceReach(a, joined, &st.nodeBounds, 1e-4).unbounded == 0);
  std::vector<gk::NodeBound> shrunk = st.nodeBounds;
  for (auto& b : shrunk) b.R *= 0.9;
  CHECK(surfaceReach(a, joined, &shrunk, 1e-4).unbounded > 0);
  const gk::Lines overlapping = {{{0, 0, 0}, {10, 0, 0}, 1, 1}, {{5, 1.5, -5}, {5, 1.5, 5}, 1, 1}};
  // The exact joints join them into one union (their contact is inside it).
  const Mesh be = gk::solidify(overlapping, gk::SolidifyOptions{.joints = gk::SolidifyJoints::exact});
  CHECK(topology(be).shells == 1);
  CHECK(selfIntersections(be).pairs == 0);
  // The node hulls leave them as two overlapping shells, which the check finds.
  const Mesh b = gk::solidify(overlapping, gk::SolidifyOptions{.joints = gk::SolidifyJoints::hull});
  const Topology tb = topology(b);
  CHECK(tb.closed());
  CHECK(tb.shells == 2);
  CHECK(selfIntersections(b).pairs > 0);
}
