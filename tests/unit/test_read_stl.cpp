// test_read_stl.cpp: binary and ASCII STL (read_stl.cpp), the welding loader, odd headers and bytes.
#include "test_mesh_io.h"

TEST_CASE("mesh io: binary STL has unit facet normals, also for degenerate triangles") {
  TempDir tmp("mesh_normals");
  Mesh m = unitCube();
  m.V.emplace_back(0.5, 0, 0);
  m.F.push_back({0, 1, 8});  // zero area: still needs a non-zero normal
  const std::string path = tmp / "n.stl";
  saveMesh(m, path);
  const std::string bytes = readBytes(path);
  REQUIRE(bytes.size() == 84 + 50 * m.F.size());
  CHECK(bytes.compare(0, 5, "solid") != 0);  // a binary STL must not look like ASCII
  for (size_t t = 0; t < m.F.size(); ++t) {
    float n[3];
    std::memcpy(n, bytes.data() + 84 + 50 * t, 12);
    const double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    CHECK(len == doctest::Approx(1.0).epsilon(1e-6));
    if (t < 12) {  // agrees with the winding
      const auto& f = m.F[t];
      const V3 g = normalized(cross(m.V[f[1]] - m.V[f[0]], m.V[f[2]] - m.V[f[0]]));
      CHECK(dot(g, V3(n[0], n[1], n[2])) == doctest::Approx(1.0));
    }
  }
}

TEST_CASE("mesh io: ASCII STL, several solids, upper case keywords, odd normals") {
  TempDir tmp("mesh_astl");
  const std::string path = tmp / "tet.stl";
  writeBytes(
      path,
      "solid tetra\n"
      "  facet normal 0 0 -1\n    outer loop\n      vertex 0 0 0\n      vertex 0 1 0\n      vertex 1 0 0\n"
      "    endloop\n  endfacet\n"
      "  facet normal nan nan nan\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 0 1\n"
      "    endloop\n  endfacet\n"
      "endsolid tetra\n"
      "SOLID second\r\n"
      "FACET NORMAL 0 0 0\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 0 0 1\r\nVERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\n"
      "facet normal 1 1 1\nouter loop\nvertex 1e0 0 0\nvertex +0 1 0\nvertex 0 0 1.0\nendloop\nendfacet\n"
      "endsolid second\n");
  checkClosedSolid(loadMesh(path), 4, 4, 1.0 / 6);
}

TEST_CASE("mesh io: binary STL whose header starts with 'solid'") {
  TempDir tmp("mesh_bstl");
  const std::string path = tmp / "solid_header.stl";
  writeBytes(path, binaryStl(unitCube(), "solid cube exported by a CAD program"));
  const Mesh m = loadMesh(path);
  CHECK(m.F.size() == 12);
  CHECK(m.V.size() == 8);
  CHECK(analyze(m).closed());
  CHECK(signedVolume(m) == doctest::Approx(1.0));
}

TEST_CASE("mesh io: unwelded STL welds to a closed mesh") {
  TempDir tmp("mesh_weld");
  const Mesh sphere = testmesh::icosphere(3.0, 2, V3(1, 2, 3));
  const std::string path = tmp / "soup.stl";
  writeBytes(path, binaryStl(sphere, "each triangle has its own corners"));
  const Mesh soup = loadMeshSoup(path);
  CHECK(soup.V.size() == 3 * sphere.F.size());
  CHECK(analyze(soup).boundary_edges == 3 * sphere.F.size());
  const Mesh m = loadMesh(path);
  CHECK(m.V.size() == sphere.V.size());
  CHECK(m.F.size() == sphere.F.size());
  const MeshStats s = analyze(m);
  CHECK(s.closed());
  CHECK(s.manifold());
  CHECK(s.oriented);
  CHECK(s.components == 1);
  // The streaming binary-STL path gives what the general path (soup, then weld) gives.
  const Mesh general = weld(soup);
  CHECK(general.V.size() == m.V.size());
  CHECK(general.F.size() == m.F.size());
  CHECK(signedVolume(general) == doctest::Approx(signedVolume(m)).epsilon(1e-12));
}

TEST_CASE("mesh io: binary STL with degenerate and -0 corners") {
  TempDir tmp("mesh_degen");
  Mesh m = unitCube();
  m.V.emplace_back(-0.0, 0.0, -0.0);  // the same point as vertex 0
  m.F.push_back({0, 8, 1});           // collapses once welded
  m.F.push_back({2, 2, 3});           // repeated corner
  m.F[0][0] = 8;                      // use the -0 copy in a real triangle
  const std::string path = tmp / "degen.stl";
  writeBytes(path, binaryStl(m, "binary"));
  std::string w;
  const Mesh back = loadMesh(path, &w);
  CHECK(back.F.size() == 12);
  CHECK(back.V.size() == 8);
  CHECK(analyze(back).closed());
  CHECK(w.find("dropped 2 degenerate triangles") != std::string::npos);
  const Mesh general = weld(loadMeshSoup(path));
  CHECK(general.F.size() == 12);
  CHECK(general.V.size() == 8);
}

TEST_CASE("mesh io: binary STL with trailing bytes loads with a warning") {
  TempDir tmp("mesh_trail");
  const std::string path = tmp / "trail.stl";
  writeBytes(path, binaryStl(unitCube(), "binary") + std::string(7, 'x'));
  std::string w;
  const Mesh m = loadMesh(path, &w);
  CHECK(m.F.size() == 12);
  CHECK(w.find("7 bytes") != std::string::npos);
  CHECK(w.find(path) != std::string::npos);
}
