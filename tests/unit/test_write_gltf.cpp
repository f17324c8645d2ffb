// test_write_gltf.cpp: saveScene's nodes and materials, read back with tinygltf (write_gltf.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: saveScene writes named nodes with their own materials") {
  TempDir tmp("mesh_scene");
  const Mesh a = unitCube();
  const Mesh b = testmesh::icosphere(2.0, 2, V3(10, 0, 0));
  const Mesh empty;
  const std::vector<ScenePart> parts{
      {"base", &a, {1, 0, 0, 1}}, {"summit", &b, {0, 0, 1, 0.5f}}, {"nothing", &empty, {1, 1, 1, 1}}};
  for (const std::string ext : {".glb", ".gltf"}) {
    CAPTURE(ext);
    const std::string path = tmp / ("frame" + ext);
    saveScene(parts, path);
    CHECK_FALSE(hasTempFiles(tmp.dir));
    const Mesh m = loadMesh(path);
    CHECK(m.F.size() == a.F.size() + b.F.size());
    CHECK(analyze(m).components == 2);
    CHECK(analyze(m).volume == doctest::Approx(1.0 + signedVolume(b)));

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                  : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    REQUIRE_MESSAGE(ok, err);
    REQUIRE(model.nodes.size() == 4);
    CHECK(model.nodes[0].name == "base");
    CHECK(model.nodes[1].name == "summit");
    CHECK(model.nodes[2].name == "nothing");
    CHECK(model.nodes[2].mesh == -1);
    REQUIRE(model.materials.size() == 2);
    CHECK(model.materials[0].pbrMetallicRoughness.baseColorFactor[0] == doctest::Approx(1.0));
    CHECK(model.materials[1].pbrMetallicRoughness.baseColorFactor[2] == doctest::Approx(1.0));
    CHECK(model.materials[1].alphaMode == "BLEND");
    CHECK(model.meshes[0].primitives[0].material == 0);
    CHECK(model.meshes[1].primitives[0].material == 1);
    // In metres, glTF's unit: the parts are children of one root node that scales by 0.001,
    // their positions the millimetres.
    REQUIRE(model.scenes.size() == 1);
    REQUIRE(model.scenes[0].nodes == std::vector<int>{3});
    CHECK(model.nodes[3].children == std::vector<int>{0, 1, 2});
    CHECK(model.nodes[3].scale == std::vector<double>{0.001, 0.001, 0.001});
    const tinygltf::Accessor& pos = model.accessors[size_t(model.meshes[1].primitives[0].attributes.at("POSITION"))];
    REQUIRE(pos.maxValues.size() == 3);
    CHECK(pos.maxValues[0] == doctest::Approx(b.bbox().max.x).epsilon(1e-6));
    // And loaded back in millimetres, exactly the float positions.
    CHECK(m.bbox().max.x == double(float(b.bbox().max.x)));
    if (ext == ".gltf") CHECK(model.buffers[0].uri.rfind("data:", 0) == 0);  // embedded, single file
  }
  CHECK_THROWS_AS(saveScene(parts, tmp / "frame.stl"), GeomError);
}
