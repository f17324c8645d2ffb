// test_lattice_union_volume.cpp: unit tests of unionVolume (ops/kernel/lattice_union_volume.cpp).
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

// ---------------------------------------------------------------------------- unionVolume

TEST_CASE("lattice: unionVolume of overlapping prisms") {
  const double r = 0.5;
  const int n = 12;
  Seg a{{0, 0, 0}, {6, 0, 0}, 0, 0};
  const double va = prismVolume(a, r, n);
  SUBCASE("one prism") {
    auto u = unionVolume(Lines{a}, r, n);
    CHECK(u.volume == doctest::Approx(va).epsilon(0.01));
    CHECK(u.prisms == 1);
    CHECK(u.spacing == doctest::Approx(r / 8));
  }
  SUBCASE("two disjoint prisms add up") {
    Seg b{{0, 3, 0}, {0, 3, 4}, 0, 0};
    auto u = unionVolume(Lines{a, b}, r, n);
    CHECK(u.volume == doctest::Approx(va + prismVolume(b, r, n)).epsilon(0.01));
  }
  SUBCASE("two identical prisms are one") {
    auto u = unionVolume(Lines{a, a}, r, n);
    CHECK(u.volume == doctest::Approx(va).epsilon(0.01));
    CHECK(u.sumVolume == doctest::Approx(2 * va));
  }
  SUBCASE("a crossing pair is less than the sum") {
    Seg b{{3, -3, 0}, {3, 3, 0}, 0, 0};
    auto u = unionVolume(Lines{a, b}, r, n);
    const double sum = va + prismVolume(b, r, n);
    CHECK(u.volume < sum - 0.5 * r * r * r);
    CHECK(u.volume > std::max(va, prismVolume(b, r, n)));
    CHECK(u.errorEstimate < 0.02 * u.overlap);
  }
  SUBCASE("two perpendicular near-cylinders overlap by Steinmetz's 16/3 r^3") {
    const int m = 64;
    Seg x{{-3, 0, 0}, {3, 0, 0}, 0, 0}, y{{0, -3, 0}, {0, 3, 0}, 0, 0};
    auto u = unionVolume(Lines{x, y}, r, m);
    CHECK(u.overlap == doctest::Approx(16.0 / 3 * r * r * r).epsilon(0.01));
  }
  SUBCASE("own radii, tapered, and many prisms") {
    std::mt19937 rng(8);
    const Lines ls = withRadii(randomLines(rng, 200, {0, 0, 0}, 3, 2), 0.1, 0.2);
    auto u = unionVolume(ls, 1, 8);
    CHECK(u.volume <= u.sumVolume);
    CHECK(u.volume > 0.5 * u.sumVolume);
    auto fine = unionVolume(ls, 1, 8, 0.005);
    CHECK(u.volume == doctest::Approx(fine.volume).epsilon(0.01));
  }
  CHECK_THROWS_AS(unionVolume(Lines{a}, r, 2), GeomError);
  CHECK(unionVolume(Lines{}, r, 6).volume == 0);
}
