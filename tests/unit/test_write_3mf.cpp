// test_write_3mf.cpp: 3MF written through saveScene/saveMesh (the project's own writer) and read
// back with lib3mf: the objects, their names, triangle counts, volumes (millimetres: no unit
// change), colours (opaque) and the same bytes for the same parts.
#include <doctest/doctest.h>

#include "test_mesh_io.h"
#include "write_3mf.h"

// lib3mf 1.8's reader leaks libzip's handles (160 bytes, 3 a read, also in a five-line program
// that only opens a file and releases everything): not ours, so LeakSanitizer skips them in the
// sanitizer build. The hook is only called when the binary runs under LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() { return "leak:libzip.so\n"; }

TEST_CASE("3mf: a scene's parts come back as named, coloured objects with their volumes") {
  TempDir tmp("3mf");
  const Mesh base = testmesh::cube({0, 0, 0}, {20, 10, 5});  // 1000 mm3
  const Mesh summit = testmesh::icosphere(7.5, 3, {10, 5, 40});
  const Mesh empty;
  const std::vector<ScenePart> parts{{"base", &base, {0.85f, 0.55f, 0.2f, 1}},
                                     {"nothing", &empty, {1, 1, 1, 1}},
                                     {"summit", &summit, {0.2f, 0.5f, 0.85f, 1}}};
  const std::string path = tmp / "frame.3mf";
  saveScene(parts, path);
  const std::vector<Object3mf> objs = read3mf(path);
  REQUIRE(objs.size() == 2);  // the empty part is left out
  CHECK(objs[0].name == "base");
  CHECK(objs[1].name == "summit");
  CHECK(objs[0].mesh.F.size() == base.F.size());
  CHECK(objs[1].mesh.F.size() == summit.F.size());
  CHECK(signedVolume(objs[0].mesh) == doctest::Approx(1000.0).epsilon(1e-6));
  CHECK(signedVolume(objs[1].mesh) == doctest::Approx(signedVolume(summit)).epsilon(1e-6));
  CHECK(analyze(objs[1].mesh).closed());
  // Millimetres as given: the sphere's box is where it was.
  CHECK(objs[1].mesh.bbox().max.z == doctest::Approx(summit.bbox().max.z).epsilon(1e-6));
  // Colours as sRGB: linear 0.85 / 0.55 / 0.2 is 237 / 196 / 124.
  CHECK(objs[0].rgb[0] == 237);
  CHECK(objs[0].rgb[1] == 196);
  CHECK(objs[0].rgb[2] == 124);
  CHECK(objs[1].rgb[2] > objs[1].rgb[0]);
  CHECK(objs[0].alpha == 255);  // opaque (lib3mf's own writer stored alpha 0: see-through colours)
  CHECK(objs[1].alpha == 255);

  // saveMesh takes .3mf too: one object named by the file's stem.
  saveMesh(summit, tmp / "half.3mf");
  const auto one = read3mf(tmp / "half.3mf");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == "half");
  CHECK(one[0].mesh.F.size() == summit.F.size());
  CHECK(tmp.files() == 2);
  // the same parts give the same bytes (no time, no random names in the package)
  saveScene(parts, tmp / "again.3mf");
  CHECK(mio::readBytes(tmp / "again.3mf") == mio::readBytes(path));
  std::filesystem::remove(tmp / "again.3mf");

  // Failures leave nothing: a missing folder, a broken mesh; an existing file stays as it was.
  CHECK_THROWS_AS(saveScene(parts, tmp / "no/such/f.3mf"), GeomError);
  Mesh broken = base;
  broken.F.push_back({0, 1, 99});
  CHECK_THROWS_WITH_AS(saveMesh(broken, path), doctest::Contains("missing vertex"), GeomError);
  CHECK(read3mf(path).size() == 2);
  CHECK(tmp.files() == 2);
  CHECK_THROWS_AS(read3mf(tmp / "absent.3mf"), GeomError);
}

TEST_CASE("3mf: save3mf keeps each part's shape and turns linear colour into sRGB, monotonically") {
  TempDir tmp("3mf_direct");
  std::vector<Mesh> meshes;
  for (int k = 0; k < 5; ++k) meshes.push_back(testmesh::icosphere(2 + k, 2, {12.0 * k, 0, 0}));
  std::vector<ScenePart> parts;
  const float grey[5] = {0.0f, 0.05f, 0.2f, 0.6f, 1.0f};
  for (int k = 0; k < 5; ++k)
    parts.push_back({"part" + std::to_string(k), &meshes[size_t(k)], {grey[k], grey[k], grey[k], 1}});
  const std::string path = tmp / "five.3mf";
  save3mf(parts, path);
  const auto objs = read3mf(path);
  REQUIRE(objs.size() == 5);
  for (int k = 0; k < 5; ++k) {
    CAPTURE(k);
    CHECK(objs[size_t(k)].name == parts[size_t(k)].name);
    checkSameShape(objs[size_t(k)].mesh, meshes[size_t(k)], 1e-6);
    CHECK(analyze(objs[size_t(k)].mesh).closed());
    CHECK(objs[size_t(k)].rgb[0] == objs[size_t(k)].rgb[2]);  // grey stays grey
    if (k) CHECK(objs[size_t(k)].rgb[0] > objs[size_t(k - 1)].rgb[0]);
    // sRGB lifts the dark greys: linear 0.2 is brighter than 0.2 of 255
    if (grey[k] > 0 && grey[k] < 1) CHECK(objs[size_t(k)].rgb[0] > int(grey[k] * 255));
  }
  CHECK(objs[0].rgb[0] == 0);
  CHECK(objs[4].rgb[0] == 255);
  // a non-finite coordinate is refused and the file already there stays
  Mesh nan = meshes[0];
  {
    gk::FpTrapsOff off;
    nan.V[0].x = std::numeric_limits<double>::quiet_NaN();
  }
  const std::vector<ScenePart> bad{{"bad", &nan, {1, 1, 1, 1}}};
  CHECK_THROWS_WITH_AS(save3mf(bad, path), doctest::Contains(path.c_str()), GeomError);
  CHECK(read3mf(path).size() == 5);
  CHECK(tmp.files() == 1);
}
