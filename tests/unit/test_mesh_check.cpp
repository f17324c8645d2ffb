// test_mesh_check.cpp: analyze() invariants on small built meshes (the mesh_ops transforms are
// tested in test_mesh_ops.cpp).
#include <doctest/doctest.h>

#include <cmath>

#include "test_meshes.h"
#include "mesh_check.h"
#include "mesh_ops.h"

using namespace gk;

namespace {

// The unit cube [0,1]^3, 8 vertices, 12 outward counter-clockwise triangles.
Mesh unitCube() { return testmesh::cube({0, 0, 0}, {1, 1, 1}); }

}  // namespace

TEST_CASE("mesh analyze: unit cube is closed, manifold, oriented, one component, volume 1") {
  const MeshStats s = analyze(unitCube());
  CHECK(s.vertices == 8);
  CHECK(s.triangles == 12);
  CHECK(s.boundary_edges == 0);
  CHECK(s.nonmanifold_edges == 0);
  CHECK(s.nonmanifold_vertices == 0);
  CHECK(s.components == 1);
  CHECK(s.degenerate == 0);
  CHECK(s.oriented);
  CHECK(s.closed());
  CHECK(s.manifold());
  CHECK(s.volume == doctest::Approx(1.0));
  CHECK(s.area == doctest::Approx(6.0));
  CHECK(signedVolume(unitCube()) == doctest::Approx(1.0));
}

TEST_CASE("mesh analyze: volume is translation invariant and flips sign inside out") {
  const Mesh far = translate(unitCube(), V3(1e6, -2e6, 3e5));
  CHECK(signedVolume(far) == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(signedVolume(flip(unitCube())) == doctest::Approx(-1.0));
  const MeshStats s = analyze(flip(unitCube()));
  CHECK(s.oriented);  // consistently inside out is still consistent
  CHECK(s.closed());
}

TEST_CASE("mesh analyze: cube with a face removed has a boundary loop") {
  Mesh m = unitCube();
  m.F.erase(m.F.begin(), m.F.begin() + 2);  // the bottom square
  const MeshStats s = analyze(m);
  CHECK(s.boundary_edges == 4);
  CHECK_FALSE(s.closed());
  CHECK(s.manifold());
  CHECK(s.oriented);
  CHECK(s.components == 1);
}

TEST_CASE("mesh analyze: two disjoint cubes are two components") {
  const Mesh a = unitCube();
  const Mesh b = translate(unitCube(), V3(3, 0, 0));
  const Mesh m = merge(a, b);
  const MeshStats s = analyze(m);
  CHECK(s.components == 2);
  CHECK(s.closed());
  CHECK(s.volume == doctest::Approx(2.0));
  CHECK(s.triangles == 24);
  CHECK(s.vertices == 16);
}

TEST_CASE("mesh analyze: one flipped triangle breaks orientation") {
  Mesh m = unitCube();
  std::swap(m.F[5][1], m.F[5][2]);
  const MeshStats s = analyze(m);
  CHECK_FALSE(s.oriented);
  CHECK(s.closed());  // still every edge used twice
}

TEST_CASE("mesh analyze: three triangles on one edge make a non-manifold edge") {
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.F = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshStats s = analyze(m);
  CHECK(s.nonmanifold_edges == 1);
  CHECK(s.boundary_edges == 6);
  CHECK_FALSE(s.manifold());
  CHECK_FALSE(s.closed());
  CHECK(s.nonmanifold_vertices == 2);
  CHECK(s.components == 1);
}

TEST_CASE("mesh analyze: two cubes touching at a corner give a non-manifold vertex") {
  const Mesh m = merge(unitCube(), translate(unitCube(), V3(1, 1, 1)));
  const Mesh w = weld(m);  // shares vertex (1,1,1)
  CHECK(w.V.size() == 15);
  const MeshStats s = analyze(w);
  CHECK(s.nonmanifold_vertices == 1);
  CHECK(s.nonmanifold_edges == 0);
  CHECK(s.closed());
  CHECK_FALSE(s.manifold());
  CHECK(s.components == 2);  // joined by a vertex only, not an edge
}

TEST_CASE("mesh analyze: degenerate and empty input") {
  Mesh m = unitCube();
  m.F.push_back({0, 0, 1});     // repeated corner
  m.V.emplace_back(0.5, 0, 0);  // on the edge 0-1
  m.F.push_back({0, 1, 8});     // zero area, distinct corners
  m.F.push_back({0, 1, 99});    // missing vertex: ignored, not a crash
  const MeshStats s = analyze(m);
  CHECK(s.degenerate == 3);
  const MeshStats e = analyze(Mesh{});
  CHECK(e.triangles == 0);
  CHECK(e.components == 0);
  CHECK(e.volume == 0);
  CHECK(e.closed());
}
