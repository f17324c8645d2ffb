// test_3mf.cpp: 3MF written through saveScene/saveMesh and read back with lib3mf: the objects,
// their names, triangle counts, volumes (millimetres: no unit change) and colours.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>

#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "test_meshes.h"
#include "write_3mf.h"

using namespace gk;
namespace fs = std::filesystem;

// lib3mf 1.8's reader leaks libzip's handles (160 bytes, 3 a read, also in a five-line program
// that only opens a file and releases everything): not ours, so LeakSanitizer skips them in the
// sanitizer build. The hook is only called when the binary runs under LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() { return "leak:libzip.so\n"; }

namespace {
struct Dir {
  fs::path dir = fs::temp_directory_path() / ("gmlrun_test_3mf_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string operator/(const std::string& n) const { return (dir / n).string(); }
  size_t files() const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
    return n;
  }
};
}  // namespace

TEST_CASE("3mf: a scene's parts come back as named, coloured objects with their volumes") {
  Dir tmp;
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

  // saveMesh takes .3mf too: one object named by the file's stem.
  saveMesh(summit, tmp / "half.3mf");
  const auto one = read3mf(tmp / "half.3mf");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == "half");
  CHECK(one[0].mesh.F.size() == summit.F.size());
  CHECK(tmp.files() == 2);

  // Failures leave nothing: a missing folder, a broken mesh; an existing file stays as it was.
  CHECK_THROWS_AS(saveScene(parts, tmp / "no/such/f.3mf"), GeomError);
  Mesh broken = base;
  broken.F.push_back({0, 1, 99});
  CHECK_THROWS_WITH_AS(saveMesh(broken, path), doctest::Contains("missing vertex"), GeomError);
  CHECK(read3mf(path).size() == 2);
  CHECK(tmp.files() == 2);
  CHECK_THROWS_AS(read3mf(tmp / "absent.3mf"), GeomError);
}
