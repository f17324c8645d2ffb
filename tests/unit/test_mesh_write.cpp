// test_mesh_write.cpp: saveMesh round trips through every writable format (mesh_write.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: round trip through every writable format") {
  TempDir tmp("mesh_rt");
  const Mesh sphere = testmesh::icosphere(25.0, 3, V3(100, -40, 7.5));
  const Mesh cube = translate(scale(unitCube(), V3(10, 20, 30)), V3(-5, 3, 1000));
  for (const std::string ext : {".stl", ".obj", ".ply", ".off", ".gltf", ".glb", ".STL", ".Obj"}) {
    for (const Mesh* src : {&sphere, &cube}) {
      CAPTURE(ext);
      const std::string path = tmp / ("shape" + ext);
      saveMesh(*src, path);
      CHECK(fs::exists(path));
      CHECK_FALSE(hasTempFiles(tmp.dir));
      std::string warnings;
      const Mesh back = loadMesh(path, &warnings);
      CHECK(warnings.empty());
      checkSameShape(back, *src, 1e-6);
      const MeshStats s = analyze(back);
      CHECK(s.closed());
      CHECK(s.oriented);
      CHECK(s.components == 1);
      CHECK(s.volume > 0);
    }
  }
  // Text formats are lossless.
  saveMesh(sphere, tmp / "exact.obj");
  const Mesh exact = loadMesh(tmp / "exact.obj");
  REQUIRE(exact.V.size() == sphere.V.size());
  for (size_t i = 0; i < exact.V.size(); ++i) CHECK(norm(exact.V[i] - sphere.V[i]) == 0.0);
}
