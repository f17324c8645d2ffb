// test_brep_tools.cpp: a B-rep rebuilt from polygons, and OpenMesh's tools reached through
// libgmlopenmesh (brep_tools.cpp): Catmull-Clark keeps the B-rep valid and its genus, quadric
// decimation keeps a sphere closed and near its surface; bad input is refused, not passed on.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "brep.h"
#include "mesh_check.h"
#include "test_meshes.h"

using namespace gk;

TEST_CASE("brep: fromPolygons rebuilds a closed surface and refuses an open one; Catmull-Clark keeps the genus") {
  std::vector<V3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Brep t = Brep::fromPolygons(p, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  CHECK(t.valid());
  CHECK(t.faces() == 4);
  CHECK(t.edges() == 6);
  CHECK(t.genus() == 0);
  CHECK_THROWS_AS(Brep::fromPolygons(p, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}}), GeomError);             // open
  CHECK_THROWS_AS(Brep::fromPolygons(p, {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}), GeomError);  // 0→1 twice
  CHECK_THROWS_AS(Brep::fromPolygons(p, {{0, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}), GeomError);     // a 2-gon
  CHECK_THROWS_AS(Brep::fromPolygons(p, {{0, 2, 9}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}), GeomError);  // no vertex 9
  Brep s = catmullClark(t, 2);  // each triangle gives 3 quads, then each quad 4
  CHECK(s.valid());
  CHECK(s.faces() == 4 * 3 * 4);
  CHECK(s.genus() == 0);
  MeshStats r = analyze(s.toMesh());
  CHECK(r.boundary_edges == 0);
  CHECK(r.oriented);
  CHECK(r.volume > 0);
  CHECK(r.volume < std::fabs(analyze(t.toMesh()).volume));  // the limit surface lies inside
}

TEST_CASE("brep tools: Catmull-Clark of a cube stays inside it, one shell of genus 0") {
  const Mesh c = testmesh::cube({-1, -1, -1}, {1, 1, 1});
  std::vector<std::vector<int>> tris;
  for (const auto& f : c.F) tris.push_back({int(f[0]), int(f[1]), int(f[2])});
  const Brep cube = Brep::fromPolygons(c.V, tris);
  REQUIRE(cube.valid());
  const Brep s = catmullClark(cube, 3);
  CHECK(s.valid());
  CHECK(s.faces() == 12 * 3 * 4 * 4);
  CHECK(s.shells() == 1);
  CHECK(s.genus() == 0);
  const Mesh m = s.toMesh();
  const MeshStats r = analyze(m);
  CHECK(r.closed());
  CHECK(r.manifold());
  const Box b = m.bbox();
  CHECK(b.max.x <= 1);
  CHECK(b.min.z >= -1);
  CHECK(r.volume < 8);
  CHECK(r.volume > 4.0 / 3 * std::numbers::pi * 0.5 * 0.5 * 0.5);  // more than the inscribed ball's
}

TEST_CASE("brep tools: decimation brings a sphere down to about the target, closed and on its surface") {
  const Mesh sphere = testmesh::icosphere(10, 4);  // 5120 triangles
  const Mesh d = decimate(sphere, 500);
  CHECK(d.F.size() <= 520);
  CHECK(d.F.size() >= 400);
  const MeshStats r = analyze(d), o = analyze(sphere);
  CHECK(r.closed());
  CHECK(r.manifold());
  CHECK(r.oriented);
  CHECK(r.components == 1);
  CHECK(r.volume == doctest::Approx(o.volume).epsilon(0.03));
  double off = 0;
  for (const V3& v : d.V) off = std::max(off, std::fabs(norm(v) - 10));
  CHECK(off < 0.2);  // the vertices stay on the sphere (the quadrics keep them there)
  // non-manifold input is refused before OpenMesh sees it
  Mesh fin = sphere;
  fin.V.push_back({0, 0, 20});
  fin.F.push_back({sphere.F[0][0], sphere.F[0][1], uint32_t(fin.V.size() - 1)});
  CHECK_THROWS_AS(decimate(fin, 100), GeomError);
  Mesh bad = sphere;
  bad.F.push_back({0, 1, 999999});
  CHECK_THROWS_AS(decimate(bad, 100), GeomError);
}
