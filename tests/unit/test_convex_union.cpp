// test_convex_union.cpp: the exact union of convex polytopes (convex_union.h) and solidify's
// exact union mode on hand cases: boxes sharing coplanar faces (both ways), collinear frustums end
// to end, 26 struts at a node, struts at 10 degrees, a stub of length 0, pieces touching only
// along an edge. Each is checked by topology, the exact self-intersection check and its volume
// against a closed form, the ray union and (when node and manifold-3d are there) Manifold.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "convex_union.h"
#include "convex_union_detail.h"
#include "solid_check.h"
#include "solidify.h"

using gk::V3;
using namespace solidcheck;

namespace {

gk::UnionPolytope box(V3 lo, V3 hi) {
  gk::UnionPolytope u;
  for (int k = 0; k < 3; k++) {
    V3 n{0, 0, 0};
    n[k] = 1;
    u.planes.push_back({n, hi, 0, {}});
    u.planes.push_back({-n, lo, 0, {}});
  }
  u.box.add(lo);
  u.box.add(hi);
  return u;
}

// A closed, oriented, one-shell 2-manifold without degenerate or intersecting triangles.
void checkSolid(const gk::Mesh& m) {
  const Topology t = topology(m);
  CHECK(t.closed());
  CHECK(t.manifold());
  CHECK(t.oriented());
  CHECK(t.shells == 1);
  const Intersections x = selfIntersections(m);
  CHECK(x.degenerate == 0);
  CHECK(x.pairs == 0);
}

// The volume of a regular n-gon frustum of radii ra, rb and length L.
double frustumVolume(double ra, double rb, double L, int n) {
  const double k = 0.5 * n * std::sin(2 * std::numbers::pi / n), A = k * ra * ra, B = k * rb * rb;
  return L / 3 * (A + B + std::sqrt(A * B));
}

gk::Mesh exact(const gk::Lines& g, gk::SolidifyStats* st = nullptr) {
  gk::SolidifyOptions o;
  o.exactUnion = true;
  return gk::solidify(g, o, st);
}

// Every surface point within the radius of an axis (up to the planes' quantization), every axis
// point inside, the volume within rel of the ray union at a fine pitch.
void checkStruts(const gk::Lines& g, double rel) {
  const gk::Mesh m = exact(g);
  checkSolid(m);
  const Reach r = surfaceReach(m, g, nullptr, 1e-4);
  CHECK(r.sampleWorst <= 1 + 1e-4);
  CHECK(axisPointsOutside(m, g) == 0);
  double rmin = INFINITY;
  for (const gk::Seg& s : g) rmin = std::min({rmin, s.ra, s.rb});
  const double ray = rayUnionVolume(g, 8, rmin / 20);
  CHECK(std::fabs(topology(m).volume - ray) <= rel * ray);
}

gk::Lines star26(double L, double r) {
  gk::Lines g;
  for (int x = -1; x <= 1; x++)
    for (int y = -1; y <= 1; y++)
      for (int z = -1; z <= 1; z++)
        if (x || y || z) g.push_back({{0, 0, 0}, normalized(V3{double(x), double(y), double(z)}) * L, r, r});
  return g;
}

}  // namespace

TEST_CASE("convex union: crossing boxes sharing coplanar faces, boxes face to face, boxes on an edge") {
  REQUIRE(selfTest() == "");
  gk::ConvexUnionStats st;
  {  // a cross: both boxes share their z faces (same way: kept once)
    gk::Mesh m;
    CHECK(gk::convexUnion({box({0, 0, 0}, {2, 1, 1}), box({0.5, -0.5, 0}, {1.5, 1.5, 1})}, m, &st));
    checkSolid(m);
    CHECK(topology(m).volume == doctest::Approx(3).epsilon(1e-7));
    CHECK(st.pieces == 2);
  }
  {  // face to face (opposite: both removed): one 2 x 1 x 1 box, every vertex on its boundary
    gk::Mesh m;
    CHECK(gk::convexUnion({box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1})}, m, &st));
    checkSolid(m);
    CHECK(topology(m).volume == doctest::Approx(2).epsilon(1e-7));
    const double q = 1e-7;  // the planes' quantization, ~1e-8 of the extent
    for (const V3& p : m.V) {
      const bool onFace = std::fabs(p.x) < q || std::fabs(p.x - 2) < q || std::fabs(p.y) < q ||
                          std::fabs(p.y - 1) < q || std::fabs(p.z) < q || std::fabs(p.z - 1) < q;
      CHECK(onFace);
    }
    for (const auto& f : m.F) {  // the shared face is gone: no triangle on it
      const bool inside =
          std::fabs(m.V[f[0]].x - 1) < q && std::fabs(m.V[f[1]].x - 1) < q && std::fabs(m.V[f[2]].x - 1) < q;
      CHECK_FALSE(inside);
    }
  }
  {  // one box inside another, touching three of its faces: the outer box alone
    gk::Mesh m;
    CHECK(gk::convexUnion({box({0, 0, 0}, {3, 3, 3}), box({0, 0, 0}, {1, 1, 1})}, m, &st));
    checkSolid(m);
    CHECK(topology(m).volume == doctest::Approx(27).epsilon(1e-7));
  }
  {  // on an edge only: reported as a non-manifold contact, not repaired, no crash
    gk::Mesh m;
    CHECK_FALSE(gk::convexUnion({box({0, 0, 0}, {1, 1, 1}), box({1, 1, 0}, {2, 2, 1})}, m, &st));
    CHECK(st.nonManifoldEdges + st.nonManifoldVertices > 0);
    CHECK(topology(m).volume == doctest::Approx(2).epsilon(1e-7));
  }
}

TEST_CASE("convex union: collinear frustums end to end, equal and unequal radii") {
  const V3 d = normalized(V3{0.3, -0.7, 0.5});
  const V3 o{12.25, -3.5, 7.75};
  for (int unequal = 0; unequal < 2; unequal++) {
    CAPTURE(unequal);
    gk::Lines g;
    double want = 0;
    const double r[4] = {0.6, 0.5, unequal ? 0.8 : 0.5, 0.7}, L[3] = {2, 0.7, 3};
    double at = 0;
    for (int k = 0; k < 3; k++) {
      const double ra = k == 1 ? r[2] : r[k], rb = k == 0 ? r[1] : r[k + 1];
      g.push_back({o + d * at, o + d * (at + L[k]), ra, rb});
      want += frustumVolume(ra, rb, L[k], 8);
      at += L[k];
    }
    const gk::Mesh m = exact(g);
    checkSolid(m);
    // End to end they only share caps: the union's volume is the frustums' sum.
    CHECK(topology(m).volume == doctest::Approx(want).epsilon(1e-6));
    CHECK(axisPointsOutside(m, g) == 0);
  }
}

TEST_CASE("convex union: 26 struts at a node, 10 degrees apart, and a stub of length 0") {
  checkStruts(star26(3, 0.4), 0.003);
  const V3 d0{1, 0, 0}, d1{std::cos(10 * std::numbers::pi / 180), std::sin(10 * std::numbers::pi / 180), 0};
  const V3 c{-20.5, 3.25, 41};
  checkStruts({{c, c + d0 * 5, 0.5, 0.5}, {c, c + d1 * 4, 0.5, 0.3}}, 0.003);
  // A stub of length 0 has no shape: one frustum alone.
  const gk::Lines stub = {{c, c, 0.5, 0.5}, {c, c + d1 * 4, 0.5, 0.3}};
  gk::SolidifyStats st;
  const gk::Mesh m = exact(stub, &st);
  checkSolid(m);
  CHECK(st.struts == 1);
  CHECK(topology(m).volume == doctest::Approx(frustumVolume(0.5, 0.3, 4, 8)).epsilon(1e-6));
}

TEST_CASE("convex union: volumes against Manifold's union") {
  const V3 c{5, 5, 5};
  std::vector<gk::Lines> graphs = {
      star26(2.5, 0.5),
      {{c, c + V3{4, 0, 0}, 0.6, 0.6}, {c + V3{2, -2, 0.3}, c + V3{2, 2, 0.3}, 0.5, 0.5}},  // crossing off nodes
      {{c, c + V3{3, 0, 0}, 0.5, 0.9}, {c, c + V3{-3, 0.01, 0}, 0.5, 0.2}},                 // nearly collinear
  };
  UnionAnswer ans;
  std::string why;
  if (!unionVolumes(graphs, 8, ans, why)) {
    MESSAGE("Manifold's union not available, skipped: " << why);
    return;
  }
  for (size_t i = 0; i < graphs.size(); i++) {
    CAPTURE(i);
    const gk::Mesh m = exact(graphs[i]);
    checkSolid(m);
    CHECK(topology(m).volume == doctest::Approx(ans.volumes[i]).epsilon(1e-6));
  }
}

TEST_CASE("convex union: the rounding check finds a triangle through another by one grid step") {
  // A big triangle and a tiny one (suspicious: under 1e-6 of the extent) far from the origin,
  // the tiny one through the big one's plane by a grid step or just above it.
  const V3 o{1000.25, -1000.5, 500.125};
  gk::Box b;
  b.add(o);
  b.add(o + V3{1, 1, 1});
  const double g = gk::cu::outputGrid(b);
  CHECK(g == std::ldexp(1.0, 10 - 52));
  for (int through = 0; through < 2; through++) {
    CAPTURE(through);
    gk::Mesh m;
    const double z0 = through ? -g : g, t = 1e-9;
    auto at = [&](double x, double y, double z) {
      const V3 p = o + V3{x, y, z};
      return V3{std::nearbyint(p.x / g) * g, std::nearbyint(p.y / g) * g, std::nearbyint(p.z / g) * g};
    };
    m.V = {at(0, 0, 0),
           at(1, 0, 0),
           at(0, 1, 0),
           at(0.25, 0.25, z0),
           at(0.25 + t, 0.25, 3 * g),
           at(0.25, 0.25 + t, 3 * g)};
    m.F = {{0, 1, 2}, {3, 4, 5}};
    const size_t c = gk::cu::roundingClashes(m, 0, g);
    CHECK(c == size_t(through));
    CHECK(selfIntersections(m).pairs == size_t(through));  // the tests' own exact check agrees
  }
}

namespace {

// A reference for the rounding check's orient3: the determinant in 256 bits (two's complement in
// two 128-bit halves), each product of a difference and a minor split into 64-bit limbs.
struct W256 {
  unsigned __int128 hi = 0, lo = 0;
};

W256 add256(W256 a, const W256& b) {
  const unsigned __int128 lo = a.lo + b.lo;
  a.hi += b.hi + (lo < a.lo);
  a.lo = lo;
  return a;
}

W256 mul256(int64_t a, __int128 b) {  // |a| < 2^63, |b| < 2^126
  const bool neg = (a < 0) != (b < 0);
  const unsigned __int128 ua = a < 0 ? -(unsigned __int128)a : (unsigned __int128)a;
  const unsigned __int128 ub = b < 0 ? -(unsigned __int128)b : (unsigned __int128)b;
  const unsigned __int128 p0 = ua * uint64_t(ub), p1 = ua * uint64_t(ub >> 64);
  W256 r;
  r.lo = p0 + (p1 << 64);
  r.hi = (p1 >> 64) + (r.lo < p0);
  if (neg) r = add256(W256{~r.hi, ~r.lo}, W256{0, 1});
  return r;
}

int orient3Reference(const gk::cu::GridPoint& a, const gk::cu::GridPoint& b, const gk::cu::GridPoint& c,
                     const gk::cu::GridPoint& d) {
  const int64_t b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
  const __int128 c0 = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
  const __int128 d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
  const W256 t =
      add256(add256(mul256(b0, c1 * d2 - c2 * d1), mul256(-b1, c0 * d2 - c2 * d0)), mul256(b2, c0 * d1 - c1 * d0));
  if (t.hi >> 127) return -1;
  return (t.hi | t.lo) ? 1 : 0;
}

}  // namespace

TEST_CASE("convex union: the rounding check's orient3 is exact on near-coplanar points to 2^52") {
  // Random points with coordinates to 2^52 (the output grid's range), a third of them exactly
  // coplanar (integer combinations) and a third a step off a plane: the signs must be the
  // reference's, every one, and all three signs met often (so the exact part is what decides).
  using gk::cu::GridPoint;
  CHECK(gk::cu::gridOrient3({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}) == 1);  // controls
  CHECK(gk::cu::gridOrient3({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}) == -1);
  CHECK(gk::cu::gridOrient3({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 7, 0}) == 0);
  uint64_t x = 0x2545F4914F6CDD1Dull;
  auto next = [&] {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return x;
  };
  size_t agree = 0, n = 0, sign[3] = {0, 0, 0};
  for (int it = 0; it < 30000; it++) {
    const int bits = 40 + it % 13;  // coordinates within 2^(bits - 1), to 2^51
    auto coord = [&] { return int64_t(next() % (uint64_t(1) << bits)) - (int64_t(1) << (bits - 1)); };
    const GridPoint a{coord(), coord(), coord()}, b{coord(), coord(), coord()}, c{coord(), coord(), coord()};
    GridPoint d;
    const int64_t s = int64_t(next() % 5) - 2, t = int64_t(next() % 5) - 2;
    for (int k = 0; k < 3; k++)
      d[size_t(k)] = a[size_t(k)] + s * (b[size_t(k)] - a[size_t(k)]) + t * (c[size_t(k)] - a[size_t(k)]);
    if (it % 3 == 1) d[next() % 3] += 1;  // a step off the plane
    if (it % 3 == 2) d = {coord(), coord(), coord()};
    bool inRange = true;
    for (int64_t v : d) inRange = inRange && std::llabs(v) <= (int64_t(1) << 52);
    if (!inRange) continue;
    n++;
    const int r = orient3Reference(a, b, c, d);
    agree += gk::cu::gridOrient3(a, b, c, d) == r;
    sign[r + 1]++;
  }
  CHECK(agree == n);
  CHECK(sign[0] > n / 10);
  CHECK(sign[1] > n / 10);
  CHECK(sign[2] > n / 10);
}

TEST_CASE("convex union: a node's stubs with their ring faces left open as loops") {
  // Three stubs from a node, along x, y and a diagonal, their far caps open: one loop each, on
  // its ring's plane, the strut's octagon there; capping each loop again gives the closed union.
  const V3 c{3.5, -2.25, 1.125};
  const V3 dirs[3] = {{1, 0, 0}, {0, 1, 0}, normalized(V3{-1, -1, 1})};
  std::vector<gk::UnionPolytope> open, closed;
  for (const V3& d : dirs) {
    gk::UnionPolytope u = gk::frustumPolytope(c, c + d * 1.5, 0.5, 0.4, 8);
    closed.push_back(u);
    u.planes[1].open = true;  // the cap at b
    open.push_back(u);
  }
  gk::Mesh m, whole;
  std::vector<std::vector<uint32_t>> loops;
  gk::ConvexUnionStats st;
  const bool ok = gk::convexUnion(open, m, &st, &loops);
  INFO("boundary " << st.boundaryEdges << " nm edges " << st.nonManifoldEdges << " nm vertices "
                   << st.nonManifoldVertices << " clashes " << st.clashes);
  CHECK(ok);
  REQUIRE(loops.size() == 3);
  CHECK(gk::convexUnion(closed, whole));
  for (size_t k = 0; k < 3; k++) {
    CAPTURE(k);
    CHECK(loops[k].size() >= 8);  // the octagon, and points where sleeve faces were split
    for (uint32_t v : loops[k]) CHECK(std::fabs(dot(m.V[v] - (c + dirs[k] * 1.5), dirs[k])) < 1e-7);
  }
  const Topology t = topology(m);
  CHECK(t.boundaryEdges == loops[0].size() + loops[1].size() + loops[2].size());
  CHECK(t.overusedEdges == 0);
  CHECK(selfIntersections(m).pairs == 0);
  // Each loop runs counter-clockwise about its outward normal: a fan over it closes the mesh.
  for (const auto& l : loops) {
    V3 mid{0, 0, 0};
    for (uint32_t v : l) mid = mid + m.V[v] / double(l.size());
    const uint32_t a = uint32_t(m.V.size());
    m.V.push_back(mid);
    for (size_t q = 0; q < l.size(); q++) m.F.push_back({a, l[q], l[(q + 1) % l.size()]});
  }
  const Topology tc = topology(m);
  CHECK(tc.closed());
  CHECK(tc.manifold());
  CHECK(tc.oriented());
  CHECK(tc.volume == doctest::Approx(topology(whole).volume).epsilon(1e-9));
}
