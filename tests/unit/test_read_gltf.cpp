// test_read_gltf.cpp: glTF and GLB made with tinygltf: transforms, index types, modes (read_gltf.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: glTF node transforms, mirrored nodes, u16 indices, strips, fans, no indices") {
  TempDir tmp("mesh_gltf");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.buffers.emplace_back();
  const Mesh cube = unitCube();
  std::vector<float> pos;
  for (auto& p : cube.V) pos.insert(pos.end(), {float(p.x), float(p.y), float(p.z)});
  std::vector<uint16_t> idx;
  for (auto& f : cube.F) idx.insert(idx.end(), {uint16_t(f[0]), uint16_t(f[1]), uint16_t(f[2])});
  const int pa = addAccessor(model, pos.data(), pos.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 8);
  const int ia =
      addAccessor(model, idx.data(), idx.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 36);
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = pa;
  prim.indices = ia;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gm;
  gm.primitives.push_back(prim);
  model.meshes.push_back(gm);

  // Mesh 1: a non-indexed triangle, a 4-vertex strip, a 4-vertex fan and a point primitive, all in z = 50.
  const float tri[9] = {0, 0, 50, 1, 0, 50, 0, 1, 50};
  const float quad[12] = {2, 0, 50, 3, 0, 50, 2, 1, 50, 3, 1, 50};
  const float fan[12] = {5, 0, 50, 6, 0, 50, 6, 1, 50, 5, 1, 50};
  tinygltf::Mesh flat;
  tinygltf::Primitive p1;
  p1.attributes["POSITION"] = addAccessor(model, tri, sizeof tri, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
  p1.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Primitive p2;
  p2.attributes["POSITION"] =
      addAccessor(model, quad, sizeof quad, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  p2.mode = TINYGLTF_MODE_TRIANGLE_STRIP;
  tinygltf::Primitive p3;
  p3.attributes["POSITION"] = addAccessor(model, fan, sizeof fan, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  p3.mode = TINYGLTF_MODE_TRIANGLE_FAN;
  tinygltf::Primitive p4 = p1;
  p4.mode = TINYGLTF_MODE_POINTS;
  flat.primitives = {p1, p2, p3, p4};
  model.meshes.push_back(flat);

  tinygltf::Node n0;  // cube at x = 10..11
  n0.mesh = 0;
  n0.translation = {10, 0, 0};
  tinygltf::Node n1;  // mirror in x: a child cube ends at x = -1..0, z = 5..6
  n1.scale = {-1, 1, 1};
  n1.children = {2};
  tinygltf::Node n2;
  n2.mesh = 0;
  n2.translation = {0, 0, 5};
  tinygltf::Node n3;
  n3.mesh = 1;
  tinygltf::Node unused;  // not in the scene: must not be loaded
  unused.mesh = 0;
  unused.translation = {0, 1000, 0};
  model.nodes = {n0, n1, n2, n3, unused};
  tinygltf::Scene scene;
  scene.nodes = {0, 1, 3};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  for (bool binary : {false, true}) {
    CAPTURE(binary);
    const std::string path = tmp / (binary ? "scene.glb" : "scene.gltf");
    writeBytes(path, gltfBytes(model, binary));
    std::string warnings;
    const Mesh m = loadMesh(path, &warnings);
    CHECK(m.F.size() == 12 + 12 + 1 + 2 + 2);
    CHECK(warnings.find("skipped 1 primitive") != std::string::npos);
    // glTF's metres load as millimetres.
    const Box b = m.bbox();
    CHECK(b.min.x == doctest::Approx(-1000));
    CHECK(b.max.x == doctest::Approx(11000));
    CHECK(b.max.y == doctest::Approx(1000));
    CHECK(b.max.z == doctest::Approx(50000));
    // Both cubes outward (the mirrored one had its winding corrected): the flat parts add no volume
    // about an origin in their plane, so keep only the cubes.
    Mesh cubes = m;
    cubes.F.erase(std::remove_if(cubes.F.begin(), cubes.F.end(), [&](auto& f) { return m.V[f[0]].z > 40000; }),
                  cubes.F.end());
    const MeshStats s = analyze(cubes);
    CHECK(s.components == 2);
    CHECK(s.closed());
    CHECK(s.volume == doctest::Approx(2e9));
    // All flat triangles face +z (strip and fan winding).
    for (const auto& f : m.F)
      if (m.V[f[0]].z > 40000) CHECK(cross(m.V[f[1]] - m.V[f[0]], m.V[f[2]] - m.V[f[0]]).z > 0);
  }
}
