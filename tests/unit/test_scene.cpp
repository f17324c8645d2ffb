// test_scene.cpp: unit tests of gk::Scene (ops/kernel/scene.h): all-hits ray casts, merged
// edge/vertex hits, distances against analytic shapes, precision far from the origin, threads.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "scene.h"
#include "test_meshes.h"

using namespace gk;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

V3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    V3 v{g(rng), g(rng), g(rng)};
    if (norm(v) > 1e-3) return normalized(v);
  }
}

// Exact distance from p to the surface of the box [lo, hi].
double boxSurfaceDistance(V3 p, V3 lo, V3 hi) {
  V3 c = (lo + hi) * 0.5, h = (hi - lo) * 0.5;
  V3 q{std::fabs(p.x - c.x) - h.x, std::fabs(p.y - c.y) - h.y, std::fabs(p.z - c.z) - h.z};
  double outside = norm(vmax(q, V3{0, 0, 0}));
  double inside = std::min(0.0, std::max({q.x, q.y, q.z}));
  return outside > 0 ? outside : -inside;
}

}  // namespace

TEST_CASE("scene: a ray through a sphere's centre hits twice, at the radius") {
  const V3 c{3, -2, 5};
  const double r = 10;
  Scene s(testmesh::icosphere(r, 4, c));
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) {
    V3 d = randomUnit(rng);
    auto h = s.hits(c - d * 50, d * 3.7, 0, kInf);  // dir needs no normalising
    REQUIRE(h.size() == 2);
    // The polyhedron lies between its inradius (> 0.998 r at this subdivision) and r.
    CHECK(h[0] >= 50 - r - 1e-9);
    CHECK(h[0] <= 50 - 0.998 * r);
    CHECK(h[1] >= 50 + 0.998 * r);
    CHECK(h[1] <= 50 + r + 1e-9);
    // A whole line, and a window that excludes the far hit.
    CHECK(s.hits(c, d, -kInf, kInf).size() == 2);
    CHECK(s.hits(c - d * 50, d, 0, 50).size() == 1);
    CHECK(s.hits(c - d * 50, d, 0, 30).empty());
  }
}

TEST_CASE("scene: rays exactly through shared vertices and edges report merged hits") {
  const V3 c{0.25, 0.5, -0.75};
  for (bool unwelded : {false, true}) {
    Mesh m = testmesh::icosphere(5, 2, c);
    const Mesh ico = m;
    if (unwelded) m = testmesh::soup(m);
    Scene s(m);
    CAPTURE(unwelded);
    // Through every vertex (its antipode is a vertex too).
    for (const V3& v : ico.V) {
      V3 d = v - c;
      auto h = s.hits(c - d * 4, d, 0, kInf);
      REQUIRE(h.size() == 2);
      CHECK(h[0] == doctest::Approx(3 * norm(d)).epsilon(1e-9));
    }
    // Through the midpoint of every edge.
    for (auto f : ico.F)
      for (int k = 0; k < 3; ++k) {
        V3 mid = (ico.V[f[k]] + ico.V[f[(k + 1) % 3]]) * 0.5;
        V3 d = mid - c;
        auto h = s.hits(c + d * 3, -d, 0, kInf);
        REQUIRE(h.size() == 2);
        CHECK(h[0] == doctest::Approx(2 * norm(d)).epsilon(1e-9));
      }
  }
  // A UV sphere's poles are fans of many triangles; a cube's face diagonals are shared edges.
  Scene uv(testmesh::uvSphere(2, 16, 24));
  CHECK(uv.hits({0, 0, -9}, {0, 0, 1}, 0, kInf).size() == 2);
  Scene cube(testmesh::cube({0, 0, 0}, {1, 1, 1}));
  for (double t : {0.1, 0.3, 0.5, 0.9}) {
    auto h = cube.hits({t, t, -1}, {0, 0, 1}, 0, kInf);
    REQUIRE(h.size() == 2);
    CHECK(h[0] == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(h[1] == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(cube.hits({0, 0, -1}, {0, 0, 1}, 0, kInf).size() == 2);  // along the cube's vertical edge
  }
}

TEST_CASE("scene: distance matches the analytic distance to a cube and a sphere") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 4);
  const V3 lo{0, 0, 0}, hi{1, 2, 0.5};
  Scene cube(testmesh::cube(lo, hi));
  for (int i = 0; i < 500; ++i) {
    V3 p{u(rng), u(rng), u(rng)};
    CHECK(cube.distance(p) == doctest::Approx(boxSurfaceDistance(p, lo, hi)).epsilon(1e-12));
    auto n = cube.closestPoint(p);
    REQUIRE(n.found);
    CHECK(norm(n.point - p) == doctest::Approx(n.distance).epsilon(1e-12));
    CHECK(cube.distance(n.point) < 1e-12);
  }
  const V3 c{1, 2, 3};
  const double r = 4;
  Scene sph(testmesh::icosphere(r, 5, c));
  for (int i = 0; i < 500; ++i) {
    V3 p = c + V3{u(rng), u(rng), u(rng)} * 2;
    double exact = std::fabs(norm(p - c) - r);
    CHECK(std::fabs(sph.distance(p) - exact) <= 2e-3 * r);  // the polyhedron is within 0.05% of r
  }
  // maxDist caps the search.
  CHECK(sph.distance(c + V3{100, 0, 0}, 5) == 5);
  CHECK_FALSE(sph.closestPoint(c + V3{100, 0, 0}, 5).found);
  CHECK(sph.distance(c + V3{100, 0, 0}, 200) == doctest::Approx(100 - r).epsilon(1e-6));
}

TEST_CASE("scene: distance bounds hold the exact distance and are as tight as asked") {
  // A finely tessellated sphere, where far points are the expensive case the bounds are for.
  std::mt19937 rng(11);
  const V3 c{1, 2, 3};
  Scene sph(testmesh::icosphere(4, 5, c));
  int loose = 0, capped = 0;
  for (int i = 0; i < 2000; ++i) {
    const V3 p = c + randomUnit(rng) * (0.2 + 16.0 * i / 2000);
    const double exact = sph.distance(p);
    for (double tol : {0.0, 0.05, 0.1, 0.5}) {
      for (double cap : {kInf, 6.0, 1.0}) {
        const Scene::Bounds b = sph.distanceBounds(p, cap, tol);
        if (exact >= cap) {  // nothing within the cap: lo is the cap itself
          CHECK(b.hi == kInf);
          CHECK(b.lo == cap);
          capped++;
          continue;
        }
        CHECK(b.lo <= exact);
        CHECK(exact <= b.hi);
        CHECK(b.lo >= (1 - tol) * b.hi * (1 - 1e-12));
        if (tol == 0) CHECK(b.hi == exact);
        if (b.hi > exact * (1 + 1e-9)) loose++;
      }
    }
  }
  CHECK(capped > 0);
  CHECK(loose > 0);  // the tolerance is used: some answers are not the nearest triangle
}

TEST_CASE("scene: double precision far from the origin") {
  // Float alone would give ~1e-2 mm at 1e5 mm from the origin; results are refined in double.
  const V3 off{1e5, -2e5, 3e5};
  const V3 lo = off, hi = off + V3{1, 1, 1};
  Scene s(testmesh::cube(lo, hi));
  auto h = s.hits(off + V3{-1, 0.37, 0.61}, {1, 0, 0}, 0, kInf);
  REQUIRE(h.size() == 2);
  CHECK(std::fabs(h[0] - 1) < 1e-9);
  CHECK(std::fabs(h[1] - 2) < 1e-9);
  V3 p = off + V3{0.5, 0.5, 1.25};
  CHECK(std::fabs(s.distance(p) - 0.25) < 1e-9);
  // Embree culls with float bounds there (rounding ~4e-3): the radius slack must cover it.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int i = 0; i < 300; ++i) {
    V3 q = off + V3{u(rng), u(rng), u(rng)};
    CHECK(std::fabs(s.distance(q) - boxSurfaceDistance(q, lo, hi)) < 1e-9);
  }
}

TEST_CASE("scene: empty mesh, bad index, degenerate input") {
  Scene e{Mesh{}};
  CHECK(e.hits({0, 0, 0}, {1, 0, 0}, -kInf, kInf).empty());
  CHECK(std::isinf(e.distance({0, 0, 0})));
  CHECK_FALSE(e.inside({0, 0, 0}));
  Mesh bad = testmesh::cube({0, 0, 0}, {1, 1, 1});
  bad.F[3][1] = 99;
  CHECK_THROWS_AS(Scene{bad}, GeomError);
  Scene s(testmesh::cube({0, 0, 0}, {1, 1, 1}));
  CHECK(s.hits({0.5, 0.5, 0.5}, {0, 0, 0}, -kInf, kInf).empty());
  CHECK(s.hits({NAN, 0.5, 0.5}, {1, 0, 0}, -kInf, kInf).empty());
  // A triangle with a NaN vertex and a zero-area one are never hit, and don't break the rest.
  Mesh m = testmesh::cube({0, 0, 0}, {1, 1, 1});
  m.V.push_back({NAN, 0, 0});
  m.V.push_back({0.5, 0.5, 0.5});
  m.F.push_back({8, 0, 1});
  m.F.push_back({9, 9, 9});
  Scene s2(m);
  CHECK(s2.hits({0.3, 0.4, -1}, {0, 0, 1}, 0, kInf).size() == 2);
  CHECK(s2.distance({0.3, 0.4, 2}) == doctest::Approx(1.0));
}

TEST_CASE("scene: inside test on closed and multi-part meshes") {
  Mesh two = testmesh::concat(testmesh::icosphere(1, 3, {0, 0, 0}), testmesh::icosphere(1, 3, {3, 0, 0}));
  Scene s(two);
  CHECK(s.inside({0, 0, 0}));
  CHECK(s.inside({3.2, 0.1, 0}));
  CHECK_FALSE(s.inside({1.5, 0, 0}));
  CHECK_FALSE(s.inside({0, 5, 0}));
}

TEST_CASE("scene: concurrent queries give the same answers as serial ones") {
  Scene s(testmesh::icosphere(3, 4));
  std::mt19937 rng(3);
  std::vector<V3> pts(2000), dirs(2000);
  for (auto& p : pts) p = randomUnit(rng) * 4.0 * std::uniform_real_distribution<double>(0, 1)(rng);
  for (auto& d : dirs) d = randomUnit(rng);
  std::vector<double> serialD(pts.size());
  std::vector<size_t> serialH(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    serialD[i] = s.distance(pts[i]);
    serialH[i] = s.hits(pts[i], dirs[i], -kInf, kInf).size();
  }
  std::vector<int> bad(4, 0);
  std::vector<std::thread> ts;
  for (int t = 0; t < 4; ++t)
    ts.emplace_back([&, t] {
      for (size_t i = t; i < pts.size(); i += 4)
        if (s.distance(pts[i]) != serialD[i] || s.hits(pts[i], dirs[i], -kInf, kInf).size() != serialH[i]) ++bad[t];
    });
  for (auto& t : ts) t.join();
  CHECK(bad[0] + bad[1] + bad[2] + bad[3] == 0);
}
