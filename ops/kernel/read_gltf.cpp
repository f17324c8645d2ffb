// read_gltf.cpp: glTF and GLB through tinygltf, buffers confined to the file's folder.
#include "mesh_io_detail.h"

#include <fcntl.h>
#include <sys/stat.h>

#include <tiny_gltf.h>

#include "safefs.h"

namespace gk::io {

namespace {

using M4 = std::array<double, 16>;  // column-major, as glTF
constexpr M4 kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
// A glTF's unit is the metre (glTF 2.0, 3.4) and gmlrun's the millimetre: the scene's roots start
// from this scale, so a glTF (one gmlrun wrote, or any other) loads in millimetres.
constexpr double kGltfMmPerUnit = 1000;
constexpr M4 kGltfToMm{kGltfMmPerUnit, 0, 0, 0, 0, kGltfMmPerUnit, 0, 0, 0, 0, kGltfMmPerUnit, 0, 0, 0, 0, 1};

M4 mul(const M4& a, const M4& b) {
  M4 r{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      r[col * 4 + row] = s;
    }
  return r;
}

M4 localMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    M4 m;
    std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
    return m;
  }
  M4 t = kIdentity, r = kIdentity, s = kIdentity;
  if (n.translation.size() == 3) t[12] = n.translation[0], t[13] = n.translation[1], t[14] = n.translation[2];
  if (n.rotation.size() == 4) {
    double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    const double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) x /= len, y /= len, z /= len, w /= len;
    r = {1 - 2 * (y * y + z * z),
         2 * (x * y + z * w),
         2 * (x * z - y * w),
         0,
         2 * (x * y - z * w),
         1 - 2 * (x * x + z * z),
         2 * (y * z + x * w),
         0,
         2 * (x * z + y * w),
         2 * (y * z - x * w),
         1 - 2 * (x * x + y * y),
         0,
         0,
         0,
         0,
         1};
  }
  if (n.scale.size() == 3) s[0] = n.scale[0], s[5] = n.scale[1], s[10] = n.scale[2];
  return mul(t, mul(r, s));
}

inline V3 apply(const M4& m, V3 p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}
inline double det3(const M4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

// A validated, strided view of an accessor's elements.
struct AccessorView {
  const unsigned char* base = nullptr;
  size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  bool normalized = false;
  double get(size_t i, int k) const {
    const unsigned char* p = base + i * stride;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return loadScalar<float>(p + 4 * k, !kHostLittle);
      case TINYGLTF_COMPONENT_TYPE_DOUBLE:
        return loadScalar<double>(p + 8 * k, !kHostLittle);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return loadScalar<uint32_t>(p + 4 * k, !kHostLittle);
      case TINYGLTF_COMPONENT_TYPE_INT:
        return loadScalar<int32_t>(p + 4 * k, !kHostLittle);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const double v = loadScalar<uint16_t>(p + 2 * k, !kHostLittle);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const double v = loadScalar<int16_t>(p + 2 * k, !kHostLittle);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? p[k] / 255.0 : p[k];
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = static_cast<int8_t>(p[k]);
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
    }
    return 0;
  }
};

AccessorView viewAccessor(const Ctx& c, const tinygltf::Model& model, int index, int wantComponents, const char* what) {
  const std::string name = std::string(what) + " accessor " + std::to_string(index);
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) c.fail(name + " does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (a.sparse.isSparse) c.fail(name + " is sparse (not supported)");
  if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model.bufferViews.size())
    c.fail(name + " has no buffer view");
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(a.bufferView)];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
    c.fail(name + ": buffer view refers to a missing buffer");
  const tinygltf::Buffer& buf = model.buffers[static_cast<size_t>(bv.buffer)];
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  const int ncomp = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (csize <= 0 || ncomp <= 0) c.fail(name + " has an unknown component type or element type");
  if (ncomp != wantComponents)
    c.fail(name + " has " + std::to_string(ncomp) + " components, expected " + std::to_string(wantComponents));
  const size_t elem = size_t(csize) * size_t(ncomp);
  const size_t stride = bv.byteStride ? bv.byteStride : elem;
  if (stride < elem) c.fail(name + ": byte stride smaller than an element");
  size_t viewEnd, lastEnd;
  if (__builtin_add_overflow(bv.byteOffset, bv.byteLength, &viewEnd) || viewEnd > buf.data.size())
    c.fail(name + ": buffer view lies outside its buffer (missing or short buffer data?)");
  if (a.count > 0) {
    size_t span;
    if (__builtin_mul_overflow(a.count - 1, stride, &span) || __builtin_add_overflow(span, elem, &span) ||
        __builtin_add_overflow(span, a.byteOffset, &lastEnd) || lastEnd > bv.byteLength)
      c.fail(name + ": " + std::to_string(a.count) + " elements do not fit in the buffer view");
  }
  AccessorView v;
  v.base = buf.data.data() + bv.byteOffset + a.byteOffset;
  v.stride = stride;
  v.count = a.count;
  v.componentType = a.componentType;
  v.components = ncomp;
  v.normalized = a.normalized;
  return v;
}

bool requiredExtensionOk(const std::string& ext) {
  return ext == "KHR_mesh_quantization" || ext.rfind("KHR_materials_", 0) == 0 || ext.rfind("KHR_texture_", 0) == 0 ||
         ext == "KHR_lights_punctual";
}

bool noImageLoader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                   void*) {
  return true;  // images are not needed; never decode them
}

// File access for a glTF's external buffers and images: only files inside the glTF file's own
// folder (after resolving `..` and symlinks), so "uri": "../../etc/hostname" reads nothing. The
// first refused path is kept for the message. No `~` or $VAR expansion of URIs either.
struct GltfFolder {
  fs::path base;        // resolved folder of the .gltf / .glb
  std::string escaped;  // the first path refused
  int dir = -1;         // the folder's handle: buffers are opened below it, following no symlink
  size_t maxBytes = 0;  // the memory a buffer may take (0: no limit)
  std::string refused;  // why the first buffer that could not be read was refused
};

bool insideGltfFolder(const std::string& path, void* user) {
  auto* g = static_cast<GltfFolder*>(user);
  if (pathUnder(resolvePath(path), g->base)) return true;
  if (g->escaped.empty()) g->escaped = path;
  return false;
}

// Opens a buffer below the glTF's folder handle (a FIFO or device is refused after an O_NONBLOCK
// open, never read: tinygltf's own FileExists fopen()s, which blocks on a FIFO).
int openGltfBuffer(const std::string& path, GltfFolder* g, int flags) {
  const fs::path rel = resolvePath(path).lexically_relative(g->base);
  if (g->dir < 0 || rel.empty()) return ::open(path.c_str(), flags | O_CLOEXEC);
  return openBeneath(g->dir, rel, flags);
}

bool gltfFileExists(const std::string& path, void* user) {
  if (!insideGltfFolder(path, user)) return false;
  Fd fd(openGltfBuffer(path, static_cast<GltfFolder*>(user), O_PATH));
  return bool(fd);
}
std::string gltfExpandPath(const std::string& path, void*) { return path; }
bool gltfReadFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  if (!insideGltfFolder(path, user)) {
    if (err) *err += "outside the glTF file's folder";
    return false;
  }
  auto* g = static_cast<GltfFolder*>(user);
  auto refuse = [&](const std::string& why) {
    if (g->refused.empty()) g->refused = "its buffer '" + excerpt(path, 200) + "' " + why;
    if (err) *err += why;
    return false;
  };
  Fd fd(openGltfBuffer(path, g, O_RDONLY | O_NONBLOCK | O_NOCTTY));
  if (!fd) return refuse(std::strerror(errno));
  struct stat st;
  const std::string why = notRegular(fd.get(), &st);
  if (!why.empty()) return refuse(why);
  if (g->maxBytes && uint64_t(st.st_size) > g->maxBytes)
    throw MemoryLimitError("cannot read buffer '" + excerpt(path, 200) + "': its " +
                           std::to_string(uint64_t(st.st_size) >> 20) + " MB would pass --max-memory");
  out->resize(size_t(st.st_size));
  size_t got = 0;
  if (!readAll(fd.get(), reinterpret_cast<char*>(out->data()), out->size(), got)) return refuse(std::strerror(errno));
  out->resize(got);
  return true;
}
bool gltfNoWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed";
  return false;
}

std::string firstLine(std::string s) {
  const size_t nl = s.find('\n');
  if (nl != std::string::npos) s.resize(nl);
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos) s.erase(0, s.find("] ") + 2);
  while (!s.empty() && isSpace(s.back())) s.pop_back();
  return excerpt(s, 200);
}

void addPrimitive(const Ctx& c, const tinygltf::Model& model, const tinygltf::Primitive& prim, const M4& world,
                  Mesh& out, size_t& skipped) {
  int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    ++skipped;
    return;
  }
  if (prim.extensions.count("KHR_draco_mesh_compression")) c.fail("Draco-compressed primitives are not supported");
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) {
    ++skipped;
    return;
  }
  const AccessorView P = viewAccessor(c, model, pos->second, 3, "POSITION");
  if (P.count == 0) return;
  if (out.V.size() + P.count > std::numeric_limits<uint32_t>::max()) c.fail("too many vertices");
  const uint32_t base = static_cast<uint32_t>(out.V.size());
  for (size_t i = 0; i < P.count; ++i) out.V.push_back(apply(world, V3(P.get(i, 0), P.get(i, 1), P.get(i, 2))));

  std::vector<uint32_t> idx;
  if (prim.indices >= 0) {
    const AccessorView I = viewAccessor(c, model, prim.indices, 1, "index");
    if (I.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || I.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
      c.fail("index accessor " + std::to_string(prim.indices) + " is not of an integer type");
    idx.reserve(I.count);
    for (size_t i = 0; i < I.count; ++i) {
      const double v = I.get(i, 0);
      if (v < 0 || v >= static_cast<double>(P.count))
        c.fail("index accessor " + std::to_string(prim.indices) + " refers to vertex " +
               std::to_string(static_cast<long long>(v)) + " of " + std::to_string(P.count));
      idx.push_back(static_cast<uint32_t>(v));
    }
  } else {
    idx.resize(P.count);
    for (size_t i = 0; i < P.count; ++i) idx[i] = static_cast<uint32_t>(i);
  }
  const bool mirror = det3(world) < 0;
  auto emit = [&](uint32_t a, uint32_t b, uint32_t d) {
    if (mirror) std::swap(b, d);
    out.F.push_back({base + a, base + b, base + d});
  };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < idx.size(); i += 3) emit(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < idx.size(); ++i)
      if (i & 1)
        emit(idx[i + 1], idx[i], idx[i + 2]);
      else
        emit(idx[i], idx[i + 1], idx[i + 2]);
  } else {
    for (size_t i = 1; i + 1 < idx.size(); ++i) emit(idx[0], idx[i], idx[i + 1]);
  }
}

}  // namespace

Mesh readGltf(const Ctx& c, std::string_view data, bool binary) {
  if (binary) {
    // Check the GLB framing before tinygltf sees it.
    const auto* u = reinterpret_cast<const unsigned char*>(data.data());
    if (data.size() < 20 || std::memcmp(u, "glTF", 4) != 0) c.fail("not a GLB file (no 'glTF' magic)");
    const uint32_t version = loadScalar<uint32_t>(u + 4, !kHostLittle);
    const uint32_t length = loadScalar<uint32_t>(u + 8, !kHostLittle);
    const uint32_t jsonLen = loadScalar<uint32_t>(u + 12, !kHostLittle);
    const uint32_t jsonType = loadScalar<uint32_t>(u + 16, !kHostLittle);
    if (version != 2) c.fail("GLB version " + std::to_string(version) + " is not supported (only glTF 2.0)");
    if (length > data.size())
      c.fail("truncated GLB (header says " + std::to_string(length) + " bytes, file holds " +
             std::to_string(data.size()) + ")");
    if (jsonType != 0x4E4F534Au || uint64_t(jsonLen) + 20 > length) c.fail("malformed GLB (bad JSON chunk)");
    if (uint64_t(jsonLen) + 20 + 8 <= length) {
      const uint32_t binLen = loadScalar<uint32_t>(u + 20 + jsonLen, !kHostLittle);
      if (uint64_t(jsonLen) + 28 + binLen > length) c.fail("truncated GLB (binary chunk runs past the end)");
    }
    if (data.size() > std::numeric_limits<unsigned int>::max()) c.fail("GLB files over 4 GiB are not supported");
  } else if (data.size() > std::numeric_limits<unsigned int>::max()) {
    c.fail("glTF files over 4 GiB are not supported");
  }

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(noImageLoader, nullptr);
  const std::string baseDir = fs::path(c.path).parent_path().string();
  GltfFolder folder{
      resolvePath(baseDir.empty() ? fs::path(".") : fs::path(baseDir)), {}, c.in->dir.get(), c.maxBytes, {}};
  // URIs are relative to the folder of the path as given; when that is not the folder the file
  // was opened in (the path is a symlink to a file elsewhere), that folder is opened now.
  Fd ownDir;
  {
    struct stat a, b;
    if (folder.dir < 0 || ::fstat(folder.dir, &a) != 0 || ::stat(folder.base.c_str(), &b) != 0 ||
        !(idOf(a) == idOf(b))) {
      ownDir = Fd(::open(folder.base.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
      folder.dir = ownDir.get();
    }
  }
  loader.SetFsCallbacks({gltfFileExists, gltfExpandPath, gltfReadFile, gltfNoWrite, &folder});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(data.data()),
                                              static_cast<unsigned int>(data.size()), baseDir)
                : loader.LoadASCIIFromString(&model, &err, &warn, data.data(), static_cast<unsigned int>(data.size()),
                                             baseDir);
  } catch (const GeomError&) {
    throw;
  } catch (const std::exception& ex) {
    c.fail(std::string("malformed glTF: ") + firstLine(ex.what()));
  }
  if (!folder.refused.empty()) c.fail(folder.refused);
  if (!folder.escaped.empty() && fs::exists(folder.escaped))  // tinygltf also looks for a missing file in ./
    c.fail("refers to '" + excerpt(folder.escaped, 200) +
           "', outside the glTF file's folder (external files must be beside it or below)");
  if (!ok && err.find("Failed to decode 'uri'") != std::string::npos)
    c.fail("malformed glTF: a buffer's data URI is not valid base64 or does not hold its byteLength bytes");
  if (const size_t nf = err.find("File not found : "); !ok && nf != std::string::npos)
    c.fail("refers to '" + excerpt(firstLine(err.substr(nf + 17)), 200) +
           "', which is missing (no such file in the glTF file's folder)");
  if (!ok) c.fail("malformed glTF: " + (err.empty() ? std::string("unknown error") : firstLine(err)));
  for (const auto& ext : model.extensionsRequired)
    if (!requiredExtensionOk(ext)) c.fail("requires glTF extension " + excerpt(ext, 60) + ", which is not supported");

  Mesh out;
  size_t skipped = 0;
  std::vector<char> visited(model.nodes.size(), 0);
  struct Item {
    int node;
    M4 world;
  };
  std::vector<Item> stack;
  auto pushRoots = [&](const std::vector<int>& roots) {
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, kGltfToMm});
  };
  if (!model.scenes.empty()) {
    const size_t s = model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
                         ? static_cast<size_t>(model.defaultScene)
                         : 0;
    pushRoots(model.scenes[s].nodes);
  } else if (!model.nodes.empty()) {
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const auto& n : model.nodes)
      for (int ch : n.children)
        if (ch >= 0 && static_cast<size_t>(ch) < isChild.size()) isChild[static_cast<size_t>(ch)] = 1;
    std::vector<int> roots;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    pushRoots(roots);
  } else {
    for (const auto& mesh : model.meshes)
      for (const auto& prim : mesh.primitives) addPrimitive(c, model, prim, kGltfToMm, out, skipped);
  }
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (it.node < 0 || static_cast<size_t>(it.node) >= model.nodes.size())
      c.fail("a scene refers to node " + std::to_string(it.node) + ", which does not exist");
    if (visited[static_cast<size_t>(it.node)]) continue;  // a node used twice (or a cycle) is read once
    visited[static_cast<size_t>(it.node)] = 1;
    const tinygltf::Node& n = model.nodes[static_cast<size_t>(it.node)];
    const M4 world = mul(it.world, localMatrix(n));
    if (n.mesh >= 0) {
      if (static_cast<size_t>(n.mesh) >= model.meshes.size())
        c.fail("node " + std::to_string(it.node) + " refers to a missing mesh");
      for (const auto& prim : model.meshes[static_cast<size_t>(n.mesh)].primitives)
        addPrimitive(c, model, prim, world, out, skipped);
    }
    for (auto ch = n.children.rbegin(); ch != n.children.rend(); ++ch) stack.push_back({*ch, world});
  }
  if (skipped)
    c.warn("skipped " + plural(skipped, "primitive", "primitives") +
           " without triangles (points, lines or no POSITION)");
  return out;
}

}  // namespace gk::io
