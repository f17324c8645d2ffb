// test_pull_test.cpp: the ray test for removability (ops/kernel/pull_test.cpp, fit.h) against
// Embree's occlusion rays.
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

TEST_CASE("blockedVertices sees a part in the way and not one beside it") {
  Mesh art = testmesh::icosphere(5, 2);
  Mesh above = testmesh::cube({-20, -20, 8}, {20, 20, 10});
  Mesh beside = testmesh::cube({8, 0, -20}, {10, 20, 20});
  CHECK(blockedVertices(above, art, {0, 0, 1}) == art.V.size());
  CHECK(blockedVertices(above, art, {0, 0, -1}) == 0);
  CHECK(blockedVertices(beside, art, {0, 0, 1}) == 0);
  size_t some = blockedVertices(beside, art, {1, 0, 0});
  CHECK(some > 0);
  CHECK(some < art.V.size());
  // A chip a hair above the lowest vertex, under nothing else: only vertices that low are
  // blocked, so the shortcuts on the lowest vertex must not skip it.
  V3 low = art.V[0];
  for (const V3& v : art.V)
    if (v.z < low.z) low = v;
  Mesh chip = testmesh::cube(low + V3{-0.05, -0.05, 1e-3}, low + V3{0.05, 0.05, 2e-3});
  CHECK(blockedVertices(chip, art, {0, 0, 1}) >= 1);
  CHECK(blockedVertices(chip, art, {0, 0, 1}) < 4);
}

// Pulls art along `dirs` random directions and checks blockedVertices against Embree's
// occlusion of each vertex's ray; counts the directions where some (nonzero) and where some but
// not all (partial) vertices were blocked, so a caller can make sure the check could fail.
namespace {
struct RayAgreement {
  int nonzero = 0, partial = 0;
};
RayAgreement checkAgainstRays(const Mesh& part, const Mesh& art, int dirs, std::mt19937& rng) {
  Scene ps(part);
  std::normal_distribution<double> g;
  RayAgreement r;
  for (int k = 0; k < dirs; k++) {
    V3 dir = normalized(V3{g(rng), g(rng), g(rng)});
    size_t expect = 0;
    for (const V3& v : art.V) expect += ps.occluded(v, dir);
    CHECK(blockedVertices(part, art, dir) == expect);
    r.nonzero += expect > 0;
    r.partial += expect > 0 && expect < art.V.size();
  }
  return r;
}
}  // namespace

TEST_CASE("blockedVertices agrees with ray casting vertex by vertex") {
  // Random small spheres around a sphere, pulled along random directions: the count must be
  // the number of vertices whose ray Embree finds occluded.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-12, 12), r(0.5, 2.5);
  Mesh art = testmesh::icosphere(5, 3);
  Mesh part;
  for (int i = 0; i < 40; i++) {
    V3 c{u(rng), u(rng), u(rng)};
    if (norm(c) < 8) continue;
    part = testmesh::concat(std::move(part), testmesh::icosphere(r(rng), 2, c));
  }
  CHECK(checkAgainstRays(part, art, 12, rng).nonzero > 3);  // the directions do meet the spheres
}

TEST_CASE("blockedVertices agrees with ray casting under long thin diagonal struts") {
  // A frame's triangles are long and thin and lie across the vertex grid at every angle; only
  // the cells they cross are tested (row spans; the lowest vertex of each cell, 8x8 block and
  // of all), so check those
  // shortcuts against Embree on struts like a lattice's, vertex by vertex.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-14, 14);
  std::normal_distribution<double> g;
  Mesh art = testmesh::icosphere(6, 4);
  Lines struts;
  for (int i = 0; i < 300; i++) {
    V3 a{u(rng), u(rng), u(rng)};
    V3 b = a + normalized(V3{g(rng), g(rng), g(rng)}) * 9.0;
    if (norm(a) < 7 || norm(b) < 7) continue;
    struts.push_back(Seg{a, b});
  }
  Mesh part = prism(struts, 0.3, 8);
  CHECK(checkAgainstRays(part, art, 8, rng).partial > 3);  // some vertices blocked, some free: the test can tell
}
