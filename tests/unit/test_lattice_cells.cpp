// test_lattice_cells.cpp: unit tests of tile and gabriel (ops/kernel/lattice_cells.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "lattice.h"
#include "mesh_check.h"
#include "test_lines.h"
#include "test_meshes.h"

using namespace gk;
using namespace testlines;

TEST_CASE("lattice: tile makes a strut two cells share once, and gabriel drops a blocked diagonal") {
  Lines cube;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      cube.push_back({{0, double(a), double(b)}, {1, double(a), double(b)}});
      cube.push_back({{double(a), 0, double(b)}, {double(a), 1, double(b)}});
      cube.push_back({{double(a), double(b), 0}, {double(a), double(b), 1}});
    }
  // n^3 cells of a cube's edges: 3 n (n+1)^2 distinct struts
  for (int n : {1, 2, 3, 5}) CHECK(tile(cube, {1, 2, 3}, n, n, n, 0.1).size() == size_t(3 * n * (n + 1) * (n + 1)));
  // a jittered grid's Gabriel graph: every edge's diametral ball empty, checked by brute force
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> j(-0.25, 0.25);
  std::vector<V3> pts;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z) pts.push_back({x + j(rng), y + j(rng), z + j(rng)});
  auto edges = gabriel(pts, 2);
  CHECK(edges.size() > pts.size());
  size_t bad = 0, missed = 0;
  std::set<std::pair<uint32_t, uint32_t>> got(edges.begin(), edges.end());
  for (uint32_t a = 0; a < pts.size(); ++a)
    for (uint32_t b = a + 1; b < pts.size(); ++b) {
      const V3 m = (pts[a] + pts[b]) * 0.5;
      const double r2 = dot(pts[b] - m, pts[b] - m);
      bool empty = true;
      for (uint32_t k = 0; k < pts.size() && empty; ++k)
        if (k != a && k != b && dot(pts[k] - m, pts[k] - m) < r2 * (1 - 1e-9)) empty = false;
      const bool has = got.count({a, b}) > 0;
      bad += has && !empty;
      missed += empty && !has && norm(pts[b] - pts[a]) <= 2;
    }
  CHECK(bad == 0);
  CHECK(missed == 0);
}
