// test_mesh_check.cpp: analyze() invariants on small built meshes, and the mesh_ops transforms
// (translate, scale, flip, merge, weld) checked through those invariants.
#include <doctest/doctest.h>

#include <cmath>

#include "test_meshes.h"
#include "mesh_check.h"
#include "mesh_ops.h"

using namespace gk;

namespace {

// The unit cube [0,1]^3, 8 vertices, 12 outward counter-clockwise triangles.
Mesh unitCube() { return testmesh::cube({0, 0, 0}, {1, 1, 1}); }

// The same cube with every triangle owning its three corners (as an STL stores it).
Mesh unweldedCube() {
  const Mesh c = unitCube();
  Mesh m;
  for (const auto& f : c.F) {
    const uint32_t b = static_cast<uint32_t>(m.V.size());
    for (uint32_t i : f) m.V.push_back(c.V[i]);
    m.F.push_back({b, b + 1, b + 2});
  }
  return m;
}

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

TEST_CASE("mesh weld: an unwelded cube becomes the closed 8-vertex cube") {
  const Mesh soup = unweldedCube();
  CHECK(analyze(soup).boundary_edges == 36);
  WeldStats st;
  const Mesh m = weld(soup, 0.0, &st);
  CHECK(m.V.size() == 8);
  CHECK(m.F.size() == 12);
  CHECK(st.merged == 28);
  CHECK(st.degenerate == 0);
  const MeshStats s = analyze(m);
  CHECK(s.closed());
  CHECK(s.oriented);
  CHECK(s.volume == doctest::Approx(1.0));
}

TEST_CASE("mesh weld: -0 equals +0, degenerate triangles and unreferenced vertices are dropped") {
  Mesh m;
  m.V = {{0, 0, 0}, {-0.0, 0, -0.0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.F = {{0, 2, 3}, {1, 2, 0}};
  WeldStats st;
  const Mesh w = weld(m, 0.0, &st);
  CHECK(w.V.size() == 3);
  CHECK(w.F.size() == 1);
  CHECK(st.degenerate == 1);
  CHECK(st.unreferenced == 1);
  Mesh bad;
  bad.V.emplace_back(0, 0, 0);
  bad.F.push_back({0, 1, 2});
  CHECK_THROWS_AS(weld(bad), GeomError);
}

TEST_CASE("mesh weld with tolerance merges near vertices only") {
  Mesh soup = unweldedCube();
  for (size_t i = 0; i < soup.V.size(); ++i) soup.V[i] = soup.V[i] + V3(1e-7 * double(i % 5), 0, -1e-7 * double(i % 3));
  CHECK(weld(soup).V.size() > 8);  // exact weld leaves the jittered copies apart
  const Mesh w = weld(soup, 1e-5);
  CHECK(w.V.size() == 8);
  const MeshStats s = analyze(w);
  CHECK(s.closed());
  CHECK(s.volume == doctest::Approx(1.0).epsilon(1e-5));
  // A tolerance smaller than the cube's edge keeps its corners apart.
  CHECK(weld(unitCube(), 0.5).V.size() == 8);
  // A tolerance larger than the cube collapses it entirely.
  CHECK(weld(unitCube(), 2.0).F.empty());
}

TEST_CASE("mesh scale and translate keep invariants") {
  const Mesh c = unitCube();
  const Mesh s = scale(c, 2.0);
  CHECK(signedVolume(s) == doctest::Approx(8.0));
  const Mesh a = scale(c, V3(1, 2, 3));
  CHECK(signedVolume(a) == doctest::Approx(6.0));
  const Mesh mirrored = scale(c, V3(-1, 1, 1));
  CHECK(signedVolume(mirrored) == doctest::Approx(1.0));  // winding reversed with the mirror
  CHECK(analyze(mirrored).oriented);
  const Box b = translate(c, V3(10, 20, 30)).bbox();
  CHECK(b.min.x == doctest::Approx(10));
  CHECK(b.max.z == doctest::Approx(31));
  CHECK_THROWS_AS(scale(c, 0.0), GeomError);
  CHECK_THROWS_AS(scale(c, V3(1, NAN, 1)), GeomError);
}

TEST_CASE("mesh box helpers") {
  Box a = unitCube().bbox();
  Box b = translate(unitCube(), V3(2, 0, 0)).bbox();
  const Box u = boxUnion(a, b);
  CHECK(u.max.x == doctest::Approx(3));
  CHECK(boxVolume(u) == doctest::Approx(3));
  CHECK(boxCenter(u).x == doctest::Approx(1.5));
  CHECK(boxDiagonal(a) == doctest::Approx(std::sqrt(3.0)));
  CHECK(boxInflate(a, 1).min.y == doctest::Approx(-1));
  CHECK(boxUnion(Box{}, a).max.z == doctest::Approx(1));
  CHECK(boxUnion(a, Box{}).min.x == doctest::Approx(0));
  CHECK(boxVolume(Box{}) == 0);
  CHECK(merge(std::vector<const Mesh*>{}).V.empty());
}
