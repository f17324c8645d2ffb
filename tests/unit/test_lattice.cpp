// test_lattice.cpp: unit tests of the lattice kernels in ops/kernel/lattice.cpp: clip, split,
// bounds, length, translate and scale, checked through invariants rather than coordinates. The
// other lattice kernels have theirs in test_lattice_*.cpp, one a kernel file.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lattice.h"
#include "mesh_check.h"
#include "test_lines.h"
#include "test_meshes.h"

using namespace gk;
using namespace testlines;

// ---------------------------------------------------------------------------- clip

TEST_CASE("lattice: clip rays keeps exactly the chord inside the box") {
  std::mt19937 rng(11);
  const V3 lo{-1, 2, 0}, hi{3, 5, 1};
  const V3 c = (lo + hi) * 0.5, hs = (hi - lo) * 0.5;
  std::vector<Ray> rays;
  double expected = 0;
  for (int i = 0; i < 300; ++i) {
    V3 d = randomUnit(rng);
    rays.push_back({c - d * 20, d * 2.5});  // through the centre, from outside
    expected += 2 * std::min({hs.x / std::fabs(d.x), hs.y / std::fabs(d.y), hs.z / std::fabs(d.z)});
  }
  rays.push_back({{10, 10, 10}, {1, 0, 0}});  // misses
  rays.push_back({c, {0, 0, 0}});             // no direction
  rays.push_back({c, {1, 0, 0}});             // starts inside: to the exit
  expected += hs.x;
  rays.push_back({{-5, 2, 0.5}, {1, 0, 0}});  // in a face plane: kept (closed box)
  expected += 4;
  Lines ls = clip(rays, hi, lo);  // corners in either order
  CHECK(ls.size() == 302);
  CHECK(totalLength(ls) == doctest::Approx(expected).epsilon(1e-12));
  Box b = bounds(ls);
  CHECK(b.min.x >= lo.x);
  CHECK(b.min.y >= lo.y);
  CHECK(b.min.z >= lo.z);
  CHECK(b.max.x <= hi.x);
  CHECK(b.max.y <= hi.y);
  CHECK(b.max.z <= hi.z);
}

TEST_CASE("lattice: clip segments keeps the inside part and interpolates radii") {
  Lines in = {{{-1, 0.5, 0.5}, {3, 0.5, 0.5}, 1, 5},      // crosses x in [0, 1]: radii 2 .. 3
              {{0.2, 0.2, 0.2}, {0.4, 0.4, 0.4}, 0, 0},   // inside
              {{2, 2, 2}, {3, 3, 3}, 0, 0},               // outside
              {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0, 0}};  // degenerate
  Lines out = clip(in, {0, 0, 0}, {1, 1, 1});
  REQUIRE(out.size() == 2);
  CHECK(norm(out[0].b - out[0].a) == doctest::Approx(1));
  CHECK(out[0].ra == doctest::Approx(2));
  CHECK(out[0].rb == doctest::Approx(3));
  CHECK(out[1].a.x == 0.2);  // untouched end points are kept bit for bit
  CHECK(out[1].b.x == 0.4);
}

// ---------------------------------------------------------------------------- split

TEST_CASE("lattice: split puts pieces on their sides and cut ends exactly on the plane") {
  std::mt19937 rng(4);
  const Lines in = withRadii(randomLines(rng, 500, {1, 2, 3}, 5, 4), 1, 2);
  const Plane pl{{1.3, 2.1, 2.7}, {0.3, -1.2, 2.0}};  // not unit
  const V3 n = normalized(pl.normal);
  auto [below, above] = split(in, pl);
  const double sc = norm(bounds(in).size());
  auto sd = [&](V3 p) { return dot(p - pl.point, n); };
  int cuts = 0;
  for (const Seg& s : below) {
    CHECK(std::max(sd(s.a), sd(s.b)) <= 1e-9 * sc);
    cuts += std::fabs(sd(s.a)) < 1e-9 * sc || std::fabs(sd(s.b)) < 1e-9 * sc;
  }
  for (const Seg& s : above) CHECK(std::min(sd(s.a), sd(s.b)) >= -1e-9 * sc);
  CHECK(cuts > 50);
  CHECK(below.size() + above.size() == in.size() + size_t(cuts));
  CHECK(totalLength(below) + totalLength(above) == doctest::Approx(totalLength(in)).epsilon(1e-12));
  // Radii are interpolated: along each piece, r stays in [1, 2] and grows from a to b.
  for (const auto* side : {&below, &above})
    for (const Seg& s : *side) {
      CHECK(s.ra >= 1 - 1e-12);
      CHECK(s.rb <= 2 + 1e-12);
      CHECK(s.ra <= s.rb);
    }
  // In-plane segments go above; touching ones to their other end's side.
  Plane z0{{0, 0, 0}, {0, 0, 1}};
  auto [b2, a2] =
      split(Lines{{{0, 0, 0}, {1, 1, 0}, 0, 0}, {{0, 0, 0}, {0, 0, -1}, 0, 0}, {{0, 0, 0}, {0, 0, 1}, 0, 0}}, z0);
  CHECK(b2.size() == 1);
  CHECK(a2.size() == 2);
  CHECK_THROWS_AS(split(in, Plane{{0, 0, 0}, {0, 0, 0}}), GeomError);
}

// ---------------------------------------------------------------------------- helpers

TEST_CASE("lattice: bounds, length, translate and scale") {
  Lines ls = {{{0, 0, 0}, {3, 4, 0}, 1, 2}, {{-1, 2, 5}, {-1, 2, 6}, 0, 0}};
  CHECK(totalLength(ls) == doctest::Approx(6));
  Box b = bounds(ls);
  CHECK(b.min.x == -1);
  CHECK(b.max.z == 6);
  Lines t = translate(ls, {1, 1, 1});
  CHECK(bounds(t).min.x == 0);
  CHECK(totalLength(t) == doctest::Approx(6));
  Lines s = scale(ls, 2.0);
  CHECK(totalLength(s) == doctest::Approx(12));
  CHECK(s[0].rb == 4);
  Lines s2 = scale(ls, 10.0, {-1, 2, 5});
  CHECK(s2[1].a.x == -1);
  Lines s3 = scale(ls, V3{2, 2, 2});
  CHECK(totalLength(s3) == doctest::Approx(12));
  CHECK(s3[0].ra == doctest::Approx(2));
  CHECK(bounds(Lines{}).empty());
}
