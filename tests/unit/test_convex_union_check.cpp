// test_convex_union_check.cpp: the union's rounding check (roundingClashes, convex_union_check.cpp)
// and the tests' exact self-intersection check (solid_check.h) on touching contacts between a big
// triangle and a small one: a corner of one exactly on the other's plane (inside it, on its edge,
// at its corner under another index, a step outside), an edge touching an edge, coplanar overlap,
// and triangles sharing an edge or a corner by index (which alone is no contact). Both must call
// every contact a clash: a surface whose parts touch is not embedded, and not a printable solid.
// Then a seeded sweep of small triangle pairs on a coarse integer grid (exact contacts of every
// kind are common there), and a closed mesh with a triangle of collinear corners (the one place
// the two differ: the tests' check counts such a triangle apart, as degenerate).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "convex_union_detail.h"
#include "exact.h"
#include "solid_check.h"

using gk::V3;

namespace {

struct Case {
  const char* what;
  std::vector<V3> extra;  // the small triangle's corners not shared (indices 3, 4, ...)
  std::array<uint32_t, 3> small;
  bool meet;
};

}  // namespace

TEST_CASE("convex union: the rounding check and the tests' check agree on touching contacts") {
  // On the integer grid (grid 1): a big triangle of side S = 2^30 in z = 0, a small one (side d,
  // under 1e-6 of the extent: the rounding check tests it) at or near it.
  const double S = std::ldexp(1.0, 30), d = 256, q = S / 4;
  const std::vector<V3> big = {{0, 0, 0}, {S, 0, 0}, {0, S, 0}};
  const std::vector<Case> cases = {
      {"apart, above", {{q, q, 1}, {q + d, q, d}, {q, q + d, d}}, {3, 4, 5}, false},
      {"apart, below", {{q, q, -1}, {q + d, q, -d}, {q, q + d, -d}}, {3, 4, 5}, false},
      {"through", {{q, q, -1}, {q + d, q, d}, {q, q + d, d}}, {3, 4, 5}, true},
      {"a corner on the plane inside", {{q, q, 0}, {q + d, q, d}, {q, q + d, d}}, {3, 4, 5}, true},
      {"a corner on the plane inside, below", {{q, q, 0}, {q + d, q, -d}, {q, q + d, -d}}, {3, 4, 5}, true},
      {"a corner on an edge", {{q, 0, 0}, {q + d, d, d}, {q, d, d}}, {3, 4, 5}, true},
      {"a corner on a corner under another index", {{0, 0, 0}, {d, 2 * d, d}, {2 * d, d, d}}, {3, 4, 5}, true},
      {"a corner on the plane a step outside", {{-1, q, 0}, {-1 - d, q, d}, {-1, q + d, d}}, {3, 4, 5}, false},
      {"an edge touching an edge", {{-d, q, d}, {d, q, -d}, {-d, q + d, -d}}, {3, 4, 5}, true},
      {"an edge along an edge", {{-d, q, d}, {d, q, -d}, {-d, q + d, d}}, {3, 4, 5}, true},
      {"coplanar inside", {{q, q, 0}, {q + d, q, 0}, {q, q + d, 0}}, {3, 4, 5}, true},
      {"coplanar, a corner on an edge", {{0, q, 0}, {-d, q, 0}, {-d, q + d, 0}}, {3, 4, 5}, true},
      {"coplanar, an edge along an edge", {{0, q, 0}, {-d, q, 0}, {0, q + d, 0}}, {3, 5, 4}, true},
      {"coplanar, a step outside", {{-1, q, 0}, {-1 - d, q, 0}, {-1, q + d, 0}}, {3, 4, 5}, false},
      {"sharing an edge, bent", {{S / 2, -d, d}}, {1, 0, 3}, false},
      {"sharing an edge, flat", {{S / 2, -d, 0}}, {1, 0, 3}, false},
      {"sharing an edge, folded over", {{S / 2, d, 0}}, {1, 0, 3}, true},
      {"sharing a corner", {{d, 2 * d, d}, {2 * d, d, d}}, {0, 3, 4}, false},
      {"sharing a corner, below", {{d, 2 * d, -d}, {2 * d, d, -d}}, {0, 3, 4}, false},
      {"sharing a corner, flat outside", {{-d, -2 * d, 0}, {-2 * d, -d, 0}}, {0, 3, 4}, false},
      {"sharing a corner, another on the plane inside", {{d, d, 0}, {2 * d, d, d}}, {0, 3, 4}, true},
      {"sharing a corner, an edge along an edge", {{d, 0, 0}, {d, d, d}}, {0, 3, 4}, true},
      {"sharing a corner, flat inside", {{d, 2 * d, 0}, {2 * d, d, 0}}, {0, 3, 4}, true},
  };
  std::string wrongUnion, wrongTests;
  for (const Case& c : cases) {
    CAPTURE(c.what);
    gk::Mesh m;
    m.V = big;
    m.V.insert(m.V.end(), c.extra.begin(), c.extra.end());
    m.F = {{0, 1, 2}, c.small};
    const bool u = gk::cu::roundingClashes(m, 0, 1.0) > 0, t = solidcheck::selfIntersections(m).pairs > 0;
    if (u != c.meet) wrongUnion += std::string(wrongUnion.empty() ? "" : "; ") + c.what;
    if (t != c.meet) wrongTests += std::string(wrongTests.empty() ? "" : "; ") + c.what;
  }
  CHECK_MESSAGE(wrongUnion.empty(), "the rounding check: " << wrongUnion);
  CHECK_MESSAGE(wrongTests.empty(), "the tests' check: " << wrongTests);
}

TEST_CASE("convex union: the rounding check and the tests' check agree on random small triangle pairs") {
  // Two triangles with corners on the integer grid within [-R, R]^3 (R = 2..4), some corners that
  // coincide shared by index, some corners forced shared; a far big triangle makes the extent
  // large, so the rounding check tests the small ones. Some pairs far from the origin (2^45), where
  // the checks' floating-point filters cannot decide alone.
  uint64_t x = 0x2545F4914F6CDD1Dull;
  auto next = [&] {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return x;
  };
  auto r = [&](int R) { return double(int64_t(next() % uint64_t(2 * R + 1)) - R); };
  size_t n = 0, degenerate = 0, disagree = 0, clashes = 0, touching = 0, shared = 0;
  std::string first;
  for (int it = 0; it < 60000; it++) {
    const int R = 2 + it % 3;
    const V3 o = it % 4 < 2 ? V3{0, 0, 0} : V3{0x1p45 + 3, -0x1p44 + 7, 0x1p43 + 1};
    gk::Mesh m;
    for (int k = 0; k < 6; k++) m.V.push_back(V3{r(R), r(R), r(R)} + o);
    m.F = {{0, 1, 2}, {3, 4, 5}};
    if (it % 2)
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
          if (norm(m.V[m.F[0][size_t(k)]] - m.V[m.F[1][size_t(l)]]) == 0) m.F[1][size_t(l)] = m.F[0][size_t(k)];
    if (it % 5 == 0) m.F[1][0] = m.F[0][0];
    if (it % 7 == 0) m.F[1][1] = m.F[0][1];
    const auto& f = m.F[1];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    m.V.push_back(o + V3{1e9, 0, 0});
    m.V.push_back(o + V3{1e9, 1e9, 0});
    m.V.push_back(o + V3{1e9, 0, 1e9});
    m.F.push_back({6, 7, 8});
    const solidcheck::Intersections si = solidcheck::selfIntersections(m);
    if (si.degenerate) {
      degenerate++;
      continue;
    }
    n++;
    const bool u = gk::cu::roundingClashes(m, 0, 1.0) > 0, t = si.pairs > 0;
    clashes += t;
    bool onPlane = false;  // a corner not shared exactly on the other triangle's plane
    int common = 0;
    for (int a = 0; a < 2; a++)
      for (uint32_t c : m.F[size_t(1 - a)]) {
        const auto& g = m.F[size_t(a)];
        const bool in = c == g[0] || c == g[1] || c == g[2];
        common += in;
        onPlane |= !in && exact::orient3d(m.V[g[0]], m.V[g[1]], m.V[g[2]], m.V[c]) == 0;
      }
    touching += t && onPlane;
    shared += common > 0;
    if (u != t && disagree++ == 0) first = "sweep pair " + std::to_string(it);
  }
  INFO("pairs " << n << ", clashing " << clashes << " (with a corner on the other's plane " << touching
                << "), sharing a corner " << shared << ", degenerate " << degenerate << "; " << first);
  CHECK(disagree == 0);
  // The sweep has what it is for: many pairs, clashing and not, exact plane contacts, shared corners.
  CHECK(n > 50000);
  CHECK(clashes > n / 10);
  CHECK(clashes < n * 9 / 10);
  CHECK(touching > n / 20);
  CHECK(shared > n / 10);
}

TEST_CASE("convex union: a closed mesh with a triangle of collinear corners fails both checks") {
  // A tetrahedron with its edge 0-1 split by vertex 4 on one side only, closed by the triangle
  // (0, 4, 1), whose corners are collinear: the tests' check counts it as degenerate (and leaves
  // it out of the pairs), and finds vertex 4 on the edge 0-1 of triangle (1, 3, 0), met by the two
  // halves of the split face; the rounding check sees that too (and 4 on the flat triangle).
  const double d = 256;  // small against the extent: the rounding check tests the flat triangle
  const double S = std::ldexp(1.0, 30);
  gk::Mesh m;
  m.V = {{0, 0, 0}, {2 * d, 0, 0}, {0, S, 0}, {0, 0, S}, {d, 0, 0}};
  m.F = {{0, 2, 4}, {4, 2, 1}, {0, 4, 1}, {1, 3, 0}, {0, 3, 2}, {1, 2, 3}};
  const solidcheck::Topology t = solidcheck::topology(m);
  REQUIRE(t.closed());
  REQUIRE(t.manifold());
  const solidcheck::Intersections si = solidcheck::selfIntersections(m);
  CHECK(si.degenerate == 1);
  CHECK(si.pairs == 2);
  CHECK(gk::cu::roundingClashes(m, 0, 1.0) > 0);
  // The control: the same tetrahedron without the split passes both.
  const gk::Mesh tet{{{0, 0, 0}, {2 * d, 0, 0}, {0, S, 0}, {0, 0, S}}, {{0, 2, 1}, {1, 3, 0}, {0, 3, 2}, {1, 2, 3}}};
  REQUIRE(solidcheck::topology(tet).closed());
  CHECK(solidcheck::selfIntersections(tet).degenerate == 0);
  CHECK(solidcheck::selfIntersections(tet).pairs == 0);
  CHECK(gk::cu::roundingClashes(tet, 0, 1.0) == 0);
}
