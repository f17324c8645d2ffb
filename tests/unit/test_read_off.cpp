// test_read_off.cpp: OFF with comments, colours and polygons (read_off.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: OFF with comments, colours and polygons") {
  TempDir tmp("mesh_off");
  const std::string path = tmp / "cube.off";
  std::string s = "COFF\n# comment line\n\n8 6 12\n";
  for (int i = 0; i < 8; ++i)
    s += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
         " 255 0 0 255\n";
  s += "4 0 2 3 1 1 0 0\n4 4 5 7 6\n4 0 1 5 4  # trailing comment\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  writeBytes(path, s);
  const Mesh m = loadMesh(path);
  CHECK(m.F.size() == 12);
  CHECK(analyze(m).closed());
  CHECK(signedVolume(m) == doctest::Approx(1.0));
  writeBytes(tmp / "inline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(loadMesh(tmp / "inline.off").F.size() == 1);
}
