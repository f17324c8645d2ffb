// write_gltf.cpp: glTF scenes, .glb and .gltf (buffer as a base64 data URI), written directly.
#include "mesh_io_detail.h"

#include "atomic_file.h"
#include "json_out.h"
#include "write_3mf.h"

namespace gk {
namespace io {

namespace {

// Written directly, not through tinygltf's serialiser (which is still what reads them): the
// buffer is streamed from the meshes into the file, where tinygltf's writer held the model's
// buffer, its stream and a copy of the stream (~4x the file, all freshly faulted-in memory,
// which was most of the time of writing it). tests/unit/test_mesh_io.cpp
// loads every file back with tinygltf itself; the Khronos glTF validator (npm gltf-validator)
// reported no errors and no warnings on the job's GLB and on a .gltf.

// A glTF's unit is the metre: the parts hang under one root node "mm" that scales by 0.001, so
// viewers show the frame at its size. A root scale rather than positions divided by 1000: the
// positions stay the float millimetres an STL holds and load back bit for bit (the loader's
// 1000 x 0.001 is exactly 1 in double), where float(x / 1000) * 1000 misses x by up to ~1 ulp.
constexpr double kGltfRootScale = 0.001;

using Json = nlohmann::ordered_json;  // glTF's members in the order they were always written

// Floats with 9 significant digits, enough to give every float back (gk::jsonNumber).
Json jsonNumber(double x) { return gk::jsonNumber<Json>(x, 9); }

// Refuses parts that cannot be written (no mesh, a bad index or coordinate, too large for glTF's
// 32-bit counts); returns the length of their buffer: positions as float VEC3, then indices as
// uint32, per part with triangles, in order.
size_t checkScene(const std::vector<ScenePart>& parts, const std::string& path) {
  size_t bytes = 0;
  for (const ScenePart& part : parts) {
    if (!part.mesh) failWrite(path, "scene part '" + part.name + "' has no mesh");
    const Mesh& m = *part.mesh;
    checkWritable(m, path);
    if (m.F.empty()) continue;
    if (m.V.size() > std::numeric_limits<uint32_t>::max() || m.F.size() > std::numeric_limits<uint32_t>::max() / 3)
      failWrite(path, "mesh too large for glTF");
    bytes += 12 * m.V.size() + 12 * m.F.size();
  }
  return bytes;
}

// The glTF JSON for parts that passed checkScene; their buffer is `uri` when not empty (.gltf)
// or the GLB's BIN chunk.
std::string sceneJson(const std::vector<ScenePart>& parts, const std::string& uri) {
  Json nodes = Json::array(), meshes = Json::array(), materials = Json::array(), accessors = Json::array(),
       views = Json::array(), list = Json::array();
  size_t offset = 0, nmesh = 0;
  for (size_t k = 0; k < parts.size(); ++k) {
    const ScenePart& part = parts[k];
    const Mesh& m = *part.mesh;
    list.push_back(k);
    Json node = {{"name", part.name}};
    if (m.F.empty()) {
      nodes.push_back(std::move(node));
      continue;
    }
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const auto& p : m.V)
      for (int i = 0; i < 3; ++i) {
        const float x = static_cast<float>(p[i]);
        lo[i] = std::min(lo[i], x);
        hi[i] = std::max(hi[i], x);
      }
    const size_t posBytes = 12 * m.V.size(), idxBytes = 12 * m.F.size();
    const size_t mi = nmesh, a0 = 2 * nmesh, a1 = 2 * nmesh + 1;
    node["mesh"] = mi;
    nodes.push_back(std::move(node));
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", posBytes}, {"target", 34962}});
    views.push_back({{"buffer", 0}, {"byteOffset", offset + posBytes}, {"byteLength", idxBytes}, {"target", 34963}});
    offset += posBytes + idxBytes;
    accessors.push_back({{"bufferView", a0},
                         {"componentType", 5126},
                         {"type", "VEC3"},
                         {"count", m.V.size()},
                         {"min", {jsonNumber(lo[0]), jsonNumber(lo[1]), jsonNumber(lo[2])}},
                         {"max", {jsonNumber(hi[0]), jsonNumber(hi[1]), jsonNumber(hi[2])}}});
    accessors.push_back({{"bufferView", a1}, {"componentType", 5125}, {"type", "SCALAR"}, {"count", 3 * m.F.size()}});
    double rgba[4];
    for (int i = 0; i < 4; ++i)
      rgba[i] = std::isfinite(part.color[i]) ? std::clamp<double>(part.color[i], 0.0, 1.0) : 1.0;
    Json material = {
        {"name", part.name},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {jsonNumber(rgba[0]), jsonNumber(rgba[1]), jsonNumber(rgba[2]), jsonNumber(rgba[3])}},
          {"metallicFactor", 0},
          {"roughnessFactor", jsonNumber(0.8)}}},
        {"doubleSided", true}};
    if (rgba[3] < 1.0) material["alphaMode"] = "BLEND";
    materials.push_back(std::move(material));
    meshes.push_back(
        {{"name", part.name},
         {"primitives",
          Json::array({{{"attributes", {{"POSITION", a0}}}, {"indices", a1}, {"material", mi}, {"mode", 4}}})}});
    nmesh++;
  }
  Json root = {{"name", "mm"},
               {"scale", {jsonNumber(kGltfRootScale), jsonNumber(kGltfRootScale), jsonNumber(kGltfRootScale)}}};
  if (!list.empty()) root["children"] = std::move(list);
  nodes.push_back(std::move(root));
  Json j = {{"asset", {{"version", "2.0"}, {"generator", "gmlrun"}}},
            {"scene", 0},
            {"scenes", Json::array({{{"nodes", {parts.size()}}}})},
            {"nodes", std::move(nodes)}};
  if (nmesh) {
    j["meshes"] = std::move(meshes);
    j["materials"] = std::move(materials);
    j["accessors"] = std::move(accessors);
    j["bufferViews"] = std::move(views);
    Json buffer = {{"byteLength", offset}};
    if (!uri.empty()) buffer["uri"] = uri;
    j["buffers"] = Json::array({std::move(buffer)});
  }
  return jsonDump(j);
}

// Calls put(bytes, n) with the parts' buffer, in pieces of at most ~1 MB.
template <class Put>
void streamSceneBuffer(const std::vector<ScenePart>& parts, Put&& put) {
  static_assert(sizeof(std::array<uint32_t, 3>) == 12, "indices are written straight from Mesh::F");
  if constexpr (!kHostLittle) throw GeomError("glTF writing needs a little-endian host");
  std::vector<float> buf;
  constexpr size_t kBatch = 1 << 16;  // vertices
  for (const ScenePart& part : parts) {
    const Mesh& m = *part.mesh;
    if (m.F.empty()) continue;
    for (size_t b = 0; b < m.V.size(); b += kBatch) {
      const size_t e = std::min(m.V.size(), b + kBatch);
      buf.resize(3 * (e - b));
      for (size_t i = b; i < e; ++i)
        for (int k = 0; k < 3; ++k) buf[3 * (i - b) + k] = static_cast<float>(m.V[i][k]);
      put(buf.data(), buf.size() * sizeof(float));
    }
    for (size_t b = 0; b < m.F.size(); b += kBatch) put(m.F.data() + b, (std::min(m.F.size(), b + kBatch) - b) * 12);
  }
}

}  // namespace

void writeScene(const std::vector<ScenePart>& parts, const std::string& path, bool binary, OutputPlace* place) {
  const size_t bin = checkScene(parts, path);
  if (binary) {
    std::string json = sceneJson(parts, "");
    while (json.size() % 4) json += ' ';
    const size_t total = 12 + 8 + json.size() + (bin ? 8 + bin : 0);
    if (total > std::numeric_limits<uint32_t>::max()) failWrite(path, "scene too large for GLB (4 GB)");
    AtomicFile f(path, place);
    auto u32 = [&](uint32_t x) { f.write(&x, 4); };
    u32(0x46546C67u);  // "glTF"
    u32(2);
    u32(uint32_t(total));
    u32(uint32_t(json.size()));
    u32(0x4E4F534Au);  // "JSON"
    f.write(json);
    if (bin) {
      u32(uint32_t(bin));  // a multiple of 4 already: every view is 12 bytes an element
      u32(0x004E4942u);    // "BIN\0"
      streamSceneBuffer(parts, [&](const void* p, size_t n) { f.write(p, n); });
    }
    f.commit();
    return;
  }
  // .gltf: one self-contained file, the buffer as a base64 data URI.
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string uri = "data:application/octet-stream;base64,";
  uri.reserve(uri.size() + 4 * ((bin + 2) / 3));
  unsigned acc = 0;
  int nacc = 0;
  streamSceneBuffer(parts, [&](const void* p, size_t n) {
    for (const unsigned char* c = static_cast<const unsigned char*>(p); n--; ++c) {
      acc = acc << 8 | *c;
      if (++nacc == 3) {
        uri += b64[acc >> 18 & 63], uri += b64[acc >> 12 & 63], uri += b64[acc >> 6 & 63], uri += b64[acc & 63];
        acc = 0, nacc = 0;
      }
    }
  });
  if (nacc == 1) uri += b64[acc >> 2 & 63], uri += b64[(acc & 3) << 4], uri += "==";
  if (nacc == 2) uri += b64[acc >> 10 & 63], uri += b64[acc >> 4 & 63], uri += b64[(acc & 15) << 2], uri += '=';
  const std::string json = sceneJson(parts, bin ? uri : "");
  writeFileAtomic(path, json, place);
}

}  // namespace io

using namespace io;

void saveScene(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place) {
  const std::string ext = lowerExtension(path);
  if (ext == ".3mf") return save3mf(parts, path, place);
  if (ext != ".gltf" && ext != ".glb") failWrite(path, "a scene is written as .glb, .gltf or .3mf");
  writeScene(parts, path, ext == ".glb", place);
}

}  // namespace gk
