// test_read_ply.cpp: PLY, ASCII and binary of both byte orders, tristrips (read_ply.cpp).
#include "test_mesh_io.h"

TEST_CASE("mesh io: ASCII PLY with vertex colours and quads") {
  TempDir tmp("mesh_plya");
  const std::string path = tmp / "cube.ply";
  std::string s =
      "ply\r\nformat ascii 1.0\r\ncomment coloured cube\r\nelement vertex 8\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nproperty uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
      "element face 6\r\nproperty list uchar int vertex_indices\r\nend_header\r\n";
  for (int i = 0; i < 8; ++i)
    s += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) +
         " 255 128 0\r\n";
  s += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  writeBytes(path, s);
  checkClosedSolid(loadMesh(path), 12, 8, 1.0);
}

namespace {
// A binary PLY of the unit cube: double coordinates, an extra element, int quads, given endianness.
std::string binaryPlyCube(bool bigEndian) {
  std::string s = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
                  "property list uchar float texcoord\nelement material 2\nproperty ushort id\n"
                  "element face 6\nproperty uchar flags\nproperty list uint int vertex_indices\nend_header\n";
  auto put = [&](const void* p, size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (bigEndian) std::reverse(b.begin(), b.end());
    s += b;
  };
  for (int i = 0; i < 8; ++i) {
    const double xyz[3] = {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)};
    for (double d : xyz) put(&d, 8);
    s += '\x02';
    const float uv[2] = {0.25f, 0.5f};
    for (float f : uv) put(&f, 4);
  }
  for (uint16_t id : {uint16_t(7), uint16_t(9)}) put(&id, 2);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s += '\x01';
    const uint32_t n = 4;
    put(&n, 4);
    for (int i : q) put(&i, 4);
  }
  return s;
}
}  // namespace

TEST_CASE("mesh io: binary PLY, little and big endian") {
  TempDir tmp("mesh_plyb");
  for (bool be : {false, true}) {
    CAPTURE(be);
    const std::string path = tmp / (be ? "be.ply" : "le.ply");
    writeBytes(path, binaryPlyCube(be));
    const Mesh m = loadMesh(path);
    CHECK(m.F.size() == 12);
    CHECK(m.V.size() == 8);
    const MeshStats st = analyze(m);
    CHECK(st.closed());
    CHECK(st.volume == doctest::Approx(1.0));
  }
}

TEST_CASE("mesh io: PLY tristrips with restarts and alternating winding") {
  TempDir tmp("mesh_strip");
  // A 4 x 2 grid of vertices in the z=0 plane: row 0 is y=0, row 1 is y=1, x = 0..3.
  std::string head =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  std::string verts;
  for (int i = 0; i < 8; ++i) verts += std::to_string(i % 4) + " " + std::to_string(i / 4) + " 0\n";
  // Strip 1 covers columns 0..2 (4 triangles), restart, strip 2 covers column 2..3 (2 triangles).
  const std::string ascii = head + verts + "11 0 4 1 5 2 6 -1 2 6 3 7\n";
  const std::string path = tmp / "strip.ply";
  writeBytes(path, ascii);
  const Mesh m = loadMesh(path);
  CHECK(m.F.size() == 6);
  for (const auto& f : m.F) {  // consistent winding: all normals face the same way (-z for this order)
    const V3 n = cross(m.V[f[1]] - m.V[f[0]], m.V[f[2]] - m.V[f[0]]);
    CHECK(n.z < 0);
  }
  const MeshStats s = analyze(m);
  CHECK(s.oriented);
  CHECK(s.boundary_edges == 8);
  CHECK(s.area == doctest::Approx(3.0));

  // The same strips in binary, uint indices with 0xffffffff as the restart marker.
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int uint vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) putF(bin, float(i % 4)), putF(bin, float(i / 4)), putF(bin, 0.f);
  put32(bin, 11);
  for (uint32_t i : {0u, 4u, 1u, 5u, 2u, 6u, 0xffffffffu, 2u, 6u, 3u, 7u}) put32(bin, i);
  writeBytes(tmp / "strip_bin.ply", bin);
  CHECK(loadMesh(tmp / "strip_bin.ply").F.size() == 6);
}
