// test_convex_union_cache.cpp: convexUnionAt and ConvexUnionCache (convex_union.h): an octet
// node's stubs about two nodes of a lattice (one output grid) are one cache entry, the copy served at the second
// node is the mesh computed there and the first one's moved; another configuration is not served
// the first one's union; the union about a node is the plain union's solid.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "convex_union.h"
#include "solid_check.h"

using gk::V3;

namespace {

// An octet node's twelve stubs (<110> directions, 8 sides, radius 0.75, cut at 1.5) about node;
// stub `shorter` (if any) cut at 0.3.
std::vector<gk::UnionPolytope> octetStubs(V3 node, int shorter = -1) {
  std::vector<gk::UnionPolytope> p;
  int k = 0;
  for (int i = 0; i < 3; i++)
    for (int s = -1; s <= 1; s += 2)
      for (int t = -1; t <= 1; t += 2, k++) {
        V3 d{0, 0, 0};
        d[i] = s;
        d[(i + 1) % 3] = t;
        p.push_back(gk::frustumPolytope(node, node + normalized(d) * (k == shorter ? 0.3 : 1.5), 0.75, 0.75, 8));
      }
  return p;
}

double volume(const gk::Mesh& m) {
  double v = 0;
  for (const auto& f : m.F) v += dot(m.V[f[0]], cross(m.V[f[1]], m.V[f[2]])) / 6;
  return v;
}

}  // namespace

TEST_CASE("convex union cache: a lattice's repeated node is served, the same mesh as computed there") {
  // Two nodes 10 mm apart with coordinates in the same power-of-two range (one output grid).
  const V3 a{40.25, -42.5, 43.75}, b = a + V3{10, -10, 0};
  gk::ConvexUnionCache cache;
  gk::Mesh ma, mb, fresh, plain;
  CHECK(gk::convexUnionAt(a, octetStubs(a), ma, nullptr, &cache));
  CHECK(cache.misses == 1);
  CHECK(cache.hits == 0);
  CHECK(gk::convexUnionAt(b, octetStubs(b), mb, nullptr, &cache));
  CHECK(cache.hits == 1);
  CHECK(cache.size() == 1);
  CHECK(gk::convexUnionAt(b, octetStubs(b), fresh));  // no cache: computed at b
  REQUIRE(mb.V.size() == fresh.V.size());
  CHECK(mb.F == fresh.F);
  CHECK(std::memcmp(mb.V.data(), fresh.V.data(), mb.V.size() * sizeof(V3)) == 0);
  // The copy is the first union moved rigidly (within half an output grid step of b - a).
  REQUIRE(mb.V.size() == ma.V.size());
  CHECK(mb.F == ma.F);
  const V3 shift = mb.V[0] - ma.V[0];
  CHECK(norm(shift - (b - a)) < 1e-9);
  bool rigid = true;
  for (size_t i = 0; i < ma.V.size(); i++) {
    const V3 d = mb.V[i] - ma.V[i];
    rigid &= d.x == shift.x && d.y == shift.y && d.z == shift.z;
  }
  CHECK(rigid);
  // A solid, and the plain union's up to the snapping (under 1e-9 of the extent).
  const solidcheck::Topology t = solidcheck::topology(mb);
  CHECK(t.closed());
  CHECK(t.manifold());
  CHECK(t.oriented());
  CHECK(t.shells == 1);
  CHECK(solidcheck::selfIntersections(mb).pairs == 0);
  CHECK(gk::convexUnion(octetStubs(b), plain));
  CHECK(std::fabs(volume(mb) - volume(plain)) < 1e-6 * volume(plain));
}

TEST_CASE("convex union cache: another configuration is computed, not served") {
  const V3 a{40.5, 40.25, -44}, b = a + V3{0, 10, 10};
  gk::ConvexUnionCache cache;
  gk::Mesh ma, mb;
  CHECK(gk::convexUnionAt(a, octetStubs(a), ma, nullptr, &cache));
  CHECK(gk::convexUnionAt(b, octetStubs(b, 4), mb, nullptr, &cache));
  CHECK(cache.hits == 0);
  CHECK(cache.misses == 2);
  CHECK(volume(mb) < volume(ma) - 0.1);  // a stub cut short: less solid
  gk::ConvexUnionCache small(1);         // full after one entry: computes, keeps no more
  gk::Mesh m1, m2, m3;
  gk::convexUnionAt(a, octetStubs(a), m1, nullptr, &small);
  gk::convexUnionAt(b, octetStubs(b, 4), m2, nullptr, &small);
  gk::convexUnionAt(b, octetStubs(b, 4), m3, nullptr, &small);
  CHECK(small.size() == 1);
  CHECK(small.hits == 0);
  CHECK(m2.F == m3.F);
}
