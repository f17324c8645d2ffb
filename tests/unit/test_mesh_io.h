// test_mesh_io.h: what the mesh reader and writer tests (test_read_*.cpp, test_mesh_read.cpp,
// test_mesh_write.cpp, test_write_gltf.cpp, test_atomic_file.cpp) share: a temporary folder,
// bytes in and out, GeomError messages, hand-made binary STLs and shape comparison.
#pragma once
#include <doctest/doctest.h>

#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include "test_meshes.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "fptraps.h"

using namespace gk;
namespace fs = std::filesystem;

namespace mio {

struct TempDir {
  fs::path dir;
  explicit TempDir(const std::string& tag) {
    dir = fs::temp_directory_path() / ("gmlrun_test_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
  // How many regular files the folder holds (a failed write must leave none behind).
  size_t files() const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
    return n;
  }
};

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(f.good());
}

inline std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline bool hasTempFiles(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

inline Mesh unitCube() { return testmesh::cube({0, 0, 0}, {1, 1, 1}); }

// Checks that m has nf triangles and nv vertices and bounds a closed, oriented solid of that volume.
inline void checkClosedSolid(const Mesh& m, size_t nf, size_t nv, double volume) {
  CHECK(m.F.size() == nf);
  CHECK(m.V.size() == nv);
  const MeshStats st = analyze(m);
  CHECK(st.closed());
  CHECK(st.oriented);
  CHECK(st.volume == doctest::Approx(volume));
}

// The message of the GeomError that f throws; fails the test if it throws nothing or something else.
inline std::string geomErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const GeomError& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL_CHECK("expected GeomError, got std::exception: " << e.what());
    return "";
  }
  FAIL_CHECK("expected GeomError, nothing was thrown");
  return "";
}

inline void put32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}
inline void putF(std::string& s, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put32(s, v);
}

// A binary STL of m (one record per triangle, unwelded), with the given 80-byte header text.
inline std::string binaryStl(const Mesh& m, const std::string& header, uint32_t claimed = UINT32_MAX) {
  gk::FpTrapsOff off;  // malformed-input tests store coordinates past float on purpose (inf)
  std::string s = header;
  s.resize(80, ' ');
  put32(s, claimed == UINT32_MAX ? static_cast<uint32_t>(m.F.size()) : claimed);
  for (const auto& f : m.F) {
    const V3 n = normalized(cross(m.V[f[1]] - m.V[f[0]], m.V[f[2]] - m.V[f[0]]));
    putF(s, float(n.x)), putF(s, float(n.y)), putF(s, float(n.z));
    for (uint32_t i : f) putF(s, float(m.V[i].x)), putF(s, float(m.V[i].y)), putF(s, float(m.V[i].z));
    s += std::string(2, '\0');
  }
  return s;
}

inline void checkSameShape(const Mesh& a, const Mesh& b, double tol) {
  CHECK(a.F.size() == b.F.size());
  CHECK(a.V.size() == b.V.size());
  CHECK(signedVolume(a) == doctest::Approx(signedVolume(b)).epsilon(tol));
  const Box ba = a.bbox(), bb = b.bbox();
  const double scale = boxDiagonal(ba);
  for (int k = 0; k < 3; ++k) {
    CHECK(std::fabs(ba.min[k] - bb.min[k]) <= tol * scale);
    CHECK(std::fabs(ba.max[k] - bb.max[k]) <= tol * scale);
  }
}

inline int addAccessor(tinygltf::Model& model, const void* p, size_t bytes, int componentType, int type, size_t count) {
  auto& data = model.buffers[0].data;
  while (data.size() % 4) data.push_back(0);
  tinygltf::BufferView bv;
  bv.buffer = 0;
  bv.byteOffset = data.size();
  bv.byteLength = bytes;
  const auto* b = static_cast<const unsigned char*>(p);
  data.insert(data.end(), b, b + bytes);
  model.bufferViews.push_back(bv);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

inline std::string gltfBytes(const tinygltf::Model& model, bool binary) {
  tinygltf::TinyGLTF w;
  std::ostringstream out;
  REQUIRE(w.WriteGltfSceneToStream(&model, out, false, binary));
  return out.str();
}

}  // namespace mio

using namespace mio;
