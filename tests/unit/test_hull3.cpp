// test_hull3.cpp: the exact integer convex hull (ops/kernel/hull3.cpp), checked as a closed,
// oriented, convex mesh.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "hull3.h"
#include "lattice_graph.h"
#include "mesh_check.h"
#include "octet_lines.h"

using namespace gk;
using namespace testmesh;

TEST_CASE("solidify: exact hull of random and degenerate point sets") {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int64_t> u(-1000, 1000);
  HullWorkspace ws;
  std::vector<std::array<uint32_t, 3>> tris;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<IP3> p(4 + trial * 7);
    for (auto& q : p) q = {u(rng), u(rng), trial % 3 == 0 ? u(rng) / 100 * 100 : u(rng)};  // many coplanar ties
    REQUIRE(convexHull(p.data(), p.size(), ws, tris));
    Mesh m;
    for (auto& q : p) m.V.push_back(V3(double(q.x), double(q.y), double(q.z)));
    m.F = tris;
    // drop unreferenced vertices for analyze's counts
    const MeshStats s = analyze(m);
    CHECK(s.boundary_edges == 0);
    CHECK(s.nonmanifold_edges == 0);
    CHECK(s.oriented);
    CHECK(s.volume > 0);
    // every point is behind or on every face
    bool convex = true;
    for (auto& t : tris) {
      const V3 a = m.V[t[0]], b = m.V[t[1]], c = m.V[t[2]];
      const V3 nn = cross(b - a, c - a);
      for (auto& q : m.V) convex &= dot(nn, q - a) <= 1e-9;
    }
    CHECK(convex);
  }
  std::vector<IP3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 5, 0}};
  CHECK_FALSE(convexHull(flat.data(), flat.size(), ws, tris));
  std::vector<IP3> cube;
  for (int i = 0; i < 8; ++i) cube.push_back({i & 1, (i >> 1) & 1, (i >> 2) & 1});
  cube.push_back({0, 0, 0});  // a duplicate
  cube.push_back({1, 0, 0});
  REQUIRE(convexHull(cube.data(), cube.size(), ws, tris));
  CHECK(tris.size() == 12);
}
