// test_parting.cpp: parting-plane candidates (ops/kernel/parting.cpp, fit.h).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "fit.h"
#include "lattice.h"
#include "scene.h"
#include "mesh_check.h"
#include "test_meshes.h"

using namespace gk;
using testmesh::grid;

TEST_CASE("partingCandidates puts the plane of a double cone at its waist") {
  // Two cones base to base: widest at z = 0, the middle of its extent; split anywhere else, one
  // half's struts beside the wide waist would block demoulding and go.
  Mesh m;
  const int n = 48;
  m.V.push_back({0, 0, -10});
  m.V.push_back({0, 0, 10});
  for (int k = 0; k < n; k++) m.V.push_back({8 * std::cos(2 * M_PI * k / n), 8 * std::sin(2 * M_PI * k / n), 0});
  for (int k = 0; k < n; k++) {
    uint32_t a = 2 + k, b = 2 + (k + 1) % n;
    m.F.push_back({0, b, a});
    m.F.push_back({1, a, b});
  }
  REQUIRE(analyze(m).closed());
  Scene sc(m);
  Lines l = grid({-14, -14, -14}, {14, 14, 14}, 2);
  // Only what stays d away from the surface, as after erosion: a rough stand-in, drop segments
  // that pass near it.
  const double d = 1.75;
  Lines far;
  for (const Seg& g : l) {
    bool ok = true;
    for (int k = 0; k <= 40 && ok; k++) ok = sc.distance(g.a + (g.b - g.a) * (k / 40.0)) > d;
    if (ok) far.push_back(g);
  }
  Shadow down(m, {0, 0, -1}, d), up(m, {0, 0, 1}, d);
  auto cs = partingCandidates(far, sc, 4u, d + 3, {-8, -8, -10}, {8, 8, 10},
                              [&](int, bool isUp) -> const Shadow& { return isUp ? up : down; });
  REQUIRE(cs.size() == 91);
  CHECK(cs[0].axis == 2);
  CHECK(std::fabs(cs[0].at - 0.5) <= 0.05);
  CHECK(cs[0].support > 0);
  // Far from the waist is worse.
  for (const auto& c : cs)
    if (std::fabs(c.at - 0.5) > 0.2) CHECK(c.support < cs[0].support);
}
