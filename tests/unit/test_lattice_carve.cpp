// test_lattice_carve.cpp: unit tests of carve (ops/kernel/lattice_carve.cpp).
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

// ---------------------------------------------------------------------------- carve

TEST_CASE("lattice: carve on a closed sphere leaves nothing inside") {
  const V3 c{1, 2, 3};
  const double r = 5;
  Scene sc(testmesh::icosphere(r, 4, c));
  std::mt19937 rng(5);
  Lines in = randomLines(rng, 400, c, 6, 12);
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(in, sc, mode);
    int inside = 0, total = 0;
    samplePoints(out, 50, [&](V3 p) {
      ++total;
      inside += insideByParity(sc, p);
    });
    CHECK(inside == 0);
    CHECK(total > 0);
    // The removed length is the sum of the (polyhedral) chords.
    double chords = 0;
    for (const Seg& s : in) {
      const double L = norm(s.b - s.a);
      auto h = sc.hits(s.a, s.b - s.a, -kInf, kInf);
      if (h.size() == 2) chords += std::max(0.0, std::min(h[1], L) - std::max(h[0], 0.0));
    }
    CHECK(totalLength(in) - totalLength(out) == doctest::Approx(chords).epsilon(1e-9));
    for (const Seg& s : out) CHECK(norm(s.b - s.a) > 1e-6 * sc.scale());
  }
}

TEST_CASE("lattice: carve does not depend on where a segment starts") {
  Scene sc(testmesh::icosphere(2, 3));
  // A segment ending inside the sphere: its supporting line still decides.
  Lines one = {{{-5, 0.3, 0.1}, {0.5, 0.3, 0.1}, 0, 0}};
  Lines out = carve(one, sc);
  REQUIRE(out.size() == 1);
  CHECK(out[0].b.x < -1.9);
  // Splitting a segment first gives the same pieces.
  Lines whole = {{{-5, 0.3, 0.1}, {5, 0.3, 0.1}, 0, 0}};
  Lines halves = {{{-5, 0.3, 0.1}, {0, 0.3, 0.1}, 0, 0}, {{0, 0.3, 0.1}, {5, 0.3, 0.1}, 0, 0}};
  CHECK(totalLength(carve(whole, sc)) == doctest::Approx(totalLength(carve(halves, sc))).epsilon(1e-12));
  CHECK(carve(halves, sc).size() == 2);
  // A segment wholly inside disappears; one wholly outside is untouched.
  CHECK(carve(Lines{{{-0.5, 0, 0}, {0.5, 0, 0}, 0, 0}}, sc).empty());
  Lines far = {{{-5, 4, 0}, {5, 4, 0}, 0.1, 0.2}};
  Lines kept = carve(far, sc);
  REQUIRE(kept.size() == 1);
  CHECK(kept[0].a.x == -5);
  CHECK(kept[0].rb == 0.2);
}

TEST_CASE("lattice: carve on an open (holed) sphere") {
  const double r = 3;
  // Top cap above z = 0.6 r removed: a round hole.
  Scene sc(testmesh::uvSphere(r, 32, 48, {0, 0, 0}, 0.6));
  // Horizontal lines cross the shell twice: the inside goes, in both modes.
  Lines h = {{{-10, 0.1, 0.2}, {10, 0.1, 0.2}, 0, 0}};
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(h, sc, mode);
    REQUIRE(out.size() == 2);
    CHECK(totalLength(out) == doctest::Approx(20 - 2 * r).epsilon(1e-2));  // a coarse UV sphere
  }
  // A vertical line through the hole meets the shell once: Outer keeps it whole (nothing
  // lies between a first and a last hit). Parity has no crossing where the line leaves
  // through the hole, so it classifies each whole interval by inside() at its middle.
  Lines v = {{{0.1, 0.2, -10}, {0.1, 0.2, 10}, 0, 0}};
  CHECK(sc.hits(v[0].a, v[0].b - v[0].a, -kInf, kInf).size() == 1);
  Lines outer = carve(v, sc, CarveMode::Outer);
  REQUIRE(outer.size() == 1);
  CHECK(totalLength(outer) == doctest::Approx(20));
  Lines par = carve(v, sc, CarveMode::Parity);
  CHECK(totalLength(par) <= 20);
  for (const Seg& s : par) CHECK(norm(s.b - s.a) > 0);
  // ...so a segment from the bottom to the hole's middle is carved out.
  Lines inner = carve(Lines{{{0.1, 0.2, -10}, {0.1, 0.2, 0.5}, 0, 0}}, sc, CarveMode::Parity);
  REQUIRE(inner.size() == 1);
  CHECK(totalLength(inner) == doctest::Approx(10 - r).epsilon(1e-2));
  // Random lines: the result is always part of the input, with no zero-length pieces.
  std::mt19937 rng(9);
  Lines in = randomLines(rng, 300, {0, 0, 0}, 3, 8);
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(in, sc, mode);
    CHECK(totalLength(out) <= totalLength(in) + 1e-9);
    for (const Seg& s : out) CHECK(norm(s.b - s.a) >= 1e-6 * sc.scale());
  }
}

TEST_CASE("lattice: carve on two disjoint spheres: Outer removes the gap, Parity keeps it") {
  const double r = 1;
  Mesh two = testmesh::concat(testmesh::icosphere(r, 4, {0, 0, 0}), testmesh::icosphere(r, 4, {4, 0, 0}));
  Scene sc(two);
  Lines line = {{{-3, 0.01, 0.02}, {7, 0.01, 0.02}, 0, 0}};
  Lines outer = carve(line, sc, CarveMode::Outer);
  REQUIRE(outer.size() == 2);
  CHECK(totalLength(outer) == doctest::Approx(10 - 6).epsilon(2e-3));
  Lines par = carve(line, sc, CarveMode::Parity);
  REQUIRE(par.size() == 3);
  CHECK(totalLength(par) == doctest::Approx(10 - 4).epsilon(2e-3));
  int inside = 0;
  samplePoints(par, 100, [&](V3 p) { inside += insideByParity(sc, p); });
  CHECK(inside == 0);
}

TEST_CASE("lattice: carve on an unwelded soup matches the welded mesh") {
  Mesh m = testmesh::icosphere(2, 3);
  Scene welded(m), soup(testmesh::soup(m));
  std::mt19937 rng(2);
  Lines in = randomLines(rng, 300, {0, 0, 0}, 2, 6);
  Lines a = carve(in, welded), b = carve(in, soup);
  CHECK(a.size() == b.size());
  CHECK(totalLength(a) == doctest::Approx(totalLength(b)).epsilon(1e-12));
}
