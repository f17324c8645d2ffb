// test_mesh_ops.cpp: the whole-mesh transforms and clean-up of mesh_ops.cpp (translate, scale,
// flip, merge, weld, the box helpers), checked through analyze()'s invariants: counts, closedness,
// orientation and volume, and round trips (a transform and its inverse give the mesh back).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesh_check.h"
#include "mesh_ops.h"
#include "test_meshes.h"

using namespace gk;

namespace {

Mesh unitCube() { return testmesh::cube({0, 0, 0}, {1, 1, 1}); }

// What a weld must leave: the counts of the mesh and of what it dropped.
struct WeldExpect {
  size_t vertices, triangles, merged, degenerate, unreferenced;
};

Mesh checkWeld(const Mesh& in, double tolerance, const WeldExpect& e) {
  WeldStats st;
  const Mesh m = weld(in, tolerance, &st);
  CHECK(m.V.size() == e.vertices);
  CHECK(m.F.size() == e.triangles);
  CHECK(st.merged == e.merged);
  CHECK(st.degenerate == e.degenerate);
  CHECK(st.unreferenced == e.unreferenced);
  CHECK(indicesValid(m));
  return m;
}

// The largest distance between corresponding vertices (same triangles assumed).
double maxVertexGap(const Mesh& a, const Mesh& b) {
  REQUIRE(a.V.size() == b.V.size());
  double d = 0;
  for (size_t i = 0; i < a.V.size(); ++i) d = std::max(d, norm(a.V[i] - b.V[i]));
  return d;
}

}  // namespace

TEST_CASE("mesh weld: an unwelded cube becomes the closed 8-vertex cube") {
  const Mesh soup = testmesh::soup(unitCube());
  CHECK(analyze(soup).boundary_edges == 36);
  const Mesh m = checkWeld(soup, 0.0, {8, 12, 28, 0, 0});
  const MeshStats s = analyze(m);
  CHECK(s.closed());
  CHECK(s.oriented);
  CHECK(s.volume == doctest::Approx(1.0));
}

TEST_CASE("mesh weld: -0 equals +0, degenerate triangles and unreferenced vertices are dropped") {
  Mesh m;
  m.V = {{0, 0, 0}, {-0.0, 0, -0.0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.F = {{0, 2, 3}, {1, 2, 0}};
  checkWeld(m, 0.0, {3, 1, 1, 1, 1});
  Mesh bad;
  bad.V.emplace_back(0, 0, 0);
  bad.F.push_back({0, 1, 2});
  CHECK_FALSE(indicesValid(bad));
  CHECK_THROWS_AS(weld(bad), GeomError);
}

TEST_CASE("mesh weld with tolerance merges near vertices only") {
  Mesh soup = testmesh::soup(unitCube());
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

TEST_CASE("mesh weld: a shuffled triangle soup of a sphere welds back to the sphere") {
  const Mesh sphere = testmesh::icosphere(3, 3);
  Mesh soup = testmesh::soup(sphere);
  std::mt19937 rng(7);
  std::shuffle(soup.F.begin(), soup.F.end(), rng);
  const size_t corners = 3 * sphere.F.size();
  const Mesh w = checkWeld(soup, 0.0, {sphere.V.size(), sphere.F.size(), corners - sphere.V.size(), 0, 0});
  const MeshStats s = analyze(w), o = analyze(sphere);
  CHECK(s.closed());
  CHECK(s.manifold());
  CHECK(s.oriented);
  CHECK(s.components == 1);
  CHECK(s.volume == doctest::Approx(o.volume).epsilon(1e-12));
  CHECK(s.area == doctest::Approx(o.area).epsilon(1e-12));
  // Every triangle keeps its place and its corners' positions.
  size_t moved = 0;
  for (size_t f = 0; f < w.F.size(); ++f)
    for (int k = 0; k < 3; ++k) moved += norm(w.V[w.F[f][k]] - soup.V[soup.F[f][k]]) != 0;
  CHECK(moved == 0);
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

TEST_CASE("mesh transforms undone by their inverses give the mesh back") {
  const Mesh m = testmesh::icosphere(2, 2, {1, -2, 3});
  const double v = signedVolume(m);
  CHECK(maxVertexGap(translate(translate(m, V3(5, -7, 11)), V3(-5, 7, -11)), m) < 1e-12);
  CHECK(maxVertexGap(scale(scale(m, V3(2, 4, 0.5)), V3(0.5, 0.25, 2)), m) < 1e-12);
  const Mesh twice = flip(flip(m));
  CHECK(twice.F == m.F);
  CHECK(signedVolume(flip(m)) == doctest::Approx(-v));
  // two mirrors are a proper turn: the winding is kept, the volume too
  const Mesh two = scale(m, V3(-1, -1, 1));
  CHECK(two.F == m.F);
  CHECK(signedVolume(two) == doctest::Approx(v));
  // one mirror reverses every triangle, so the volume stays positive
  const Mesh one = scale(m, V3(1, 1, -1));
  CHECK(one.F != m.F);
  CHECK(signedVolume(one) == doctest::Approx(v));
}

TEST_CASE("mesh merge: the parts' counts and volumes add up, the later parts' indices shifted") {
  const Mesh a = unitCube(), b = testmesh::icosphere(1, 1, {5, 0, 0}), c = testmesh::cube({-4, 0, 0}, {-2, 1, 1});
  const Mesh m = merge({&a, &b, &c});
  CHECK(m.V.size() == a.V.size() + b.V.size() + c.V.size());
  CHECK(m.F.size() == a.F.size() + b.F.size() + c.F.size());
  CHECK(indicesValid(m));
  for (size_t f = 0; f < b.F.size(); ++f)
    for (int k = 0; k < 3; ++k) CHECK(norm(m.V[m.F[a.F.size() + f][k]] - b.V[b.F[f][k]]) == 0);
  const MeshStats s = analyze(m);
  CHECK(s.components == 3);
  CHECK(s.closed());
  CHECK(s.volume == doctest::Approx(signedVolume(a) + signedVolume(b) + signedVolume(c)));
  CHECK(merge(a, b).F.size() == a.F.size() + b.F.size());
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
