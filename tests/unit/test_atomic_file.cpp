// test_atomic_file.cpp: atomic writes leave no temporary and never touch the old file on failure
// (atomic_file.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: atomic writes leave no temporary and never touch the old file on failure") {
  TempDir tmp("mesh_atomic");
  const Mesh cube = unitCube();
  // Into a directory that does not exist.
  const std::string nowhere = tmp / "no/such/dir/out.stl";
  const std::string msg = geomErrorOf([&] { saveMesh(cube, nowhere); });
  CHECK(msg.find(nowhere) != std::string::npos);
  CHECK_FALSE(fs::exists(nowhere));

  // Onto an existing directory: the rename fails, the temporary is removed.
  fs::create_directories(tmp / "taken.stl");
  CHECK_THROWS_AS(saveMesh(cube, tmp / "taken.stl"), GeomError);
  CHECK(fs::is_directory(tmp / "taken.stl"));
  CHECK_FALSE(hasTempFiles(tmp.dir));

  // An invalid mesh or an unknown extension: the existing file stays as it was.
  const std::string keep = tmp / "keep.obj";
  writeBytes(keep, "original");
  Mesh broken = cube;
  broken.F.push_back({0, 1, 42});
  CHECK(geomErrorOf([&] { saveMesh(broken, keep); }).find(keep) != std::string::npos);
  Mesh nan = cube;
  nan.V[0].x = NAN;
  CHECK_THROWS_AS(saveMesh(nan, keep), GeomError);
  CHECK(readBytes(keep) == "original");
  CHECK(geomErrorOf([&] { saveMesh(cube, tmp / "keep.docx"); }).find("supported") != std::string::npos);

  // A write that fails half way (file size limit): old content kept, no temporary left.
  const std::string big = tmp / "big.stl";
  writeBytes(big, "original");
  const Mesh sphere = testmesh::icosphere(1.0, 5, V3(0, 0, 0));  // 20480 triangles, 1 MB of STL
  rlimit old{};
  REQUIRE(getrlimit(RLIMIT_FSIZE, &old) == 0);
  auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string failure;
  for (const std::string ext : {".stl", ".obj", ".ply", ".glb"}) {
    const std::string target = tmp / ("big" + ext);
    try {
      saveMesh(sphere, target);
      failure += ext + " did not fail; ";
    } catch (const GeomError& e) {
      if (std::string(e.what()).find(target) == std::string::npos) failure += ext + " message lacks path; ";
    }
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);
  CHECK_MESSAGE(failure.empty(), failure);
  CHECK(readBytes(big) == "original");
  CHECK_FALSE(fs::exists(tmp / "big.obj"));
  CHECK_FALSE(hasTempFiles(tmp.dir));

  // And the same write succeeds without the limit, replacing the old file.
  saveMesh(sphere, big);
  CHECK(loadMesh(big).F.size() == sphere.F.size());
  CHECK_FALSE(hasTempFiles(tmp.dir));
  writeFileAtomic(tmp / "report.json", "{}\n");
  CHECK(readBytes(tmp / "report.json") == "{}\n");
}
