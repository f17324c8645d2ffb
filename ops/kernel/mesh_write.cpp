// mesh_write.cpp: writing a mesh as STL, OBJ, PLY or OFF (glTF in write_gltf.cpp, 3MF in
// write_3mf.cpp), always through an AtomicFile.
#include "mesh_io_detail.h"

#include "atomic_file.h"
#include "mesh_ops.h"
#include "write_3mf.h"

namespace gk {
namespace io {

void checkWritable(const Mesh& m, const std::string& path) {
  if (!indicesValid(m)) failWrite(path, "the mesh has a triangle that refers to a missing vertex");
  for (const auto& p : m.V)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      failWrite(path, "the mesh has a non-finite coordinate");
}

namespace {

// Buffered text output with shortest round-trip numbers.
class TextOut {
 public:
  explicit TextOut(AtomicFile& f) : f_(f) { buf_.reserve(kChunk + 256); }
  ~TextOut() = default;
  void put(std::string_view s) {
    buf_ += s;
    maybeFlush();
  }
  void put(char ch) { buf_ += ch; }
  void num(double d) {
    char t[32];
    auto r = std::to_chars(t, t + sizeof t, d);
    buf_.append(t, r.ptr);
  }
  void num(uint64_t n) {
    char t[24];
    auto r = std::to_chars(t, t + sizeof t, n);
    buf_.append(t, r.ptr);
  }
  // Three numbers apart by spaces, then the line's end (a vertex's or a face's numbers).
  template <class N>
  void triple(N a, N b, N c) {
    num(a);
    put(' ');
    num(b);
    put(' ');
    num(c);
    endLine();
  }
  void endLine() {
    buf_ += '\n';
    maybeFlush();
  }
  void flush() {
    f_.write(buf_);
    buf_.clear();
  }

 private:
  static constexpr size_t kChunk = 1 << 20;
  void maybeFlush() {
    if (buf_.size() >= kChunk) flush();
  }
  AtomicFile& f_;
  std::string buf_;
};

V3 facetNormal(const V3& a, const V3& b, const V3& c) {
  const V3 n = cross(b - a, c - a);
  const double len = norm(n);
  if (!(len > 0) || !std::isfinite(len)) return {0, 0, 1};
  return n / len;
}

void writeStl(const Mesh& m, AtomicFile& f) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by gmlrun");
  f.write(header, sizeof header);
  const uint32_t n = static_cast<uint32_t>(m.F.size());
  unsigned char cnt[4];
  std::memcpy(cnt, &n, 4);
  if constexpr (!kHostLittle) std::reverse(cnt, cnt + 4);
  f.write(cnt, 4);
  std::vector<unsigned char> buf;
  constexpr size_t kBatch = 1 << 14;
  buf.reserve(kBatch * 50);
  for (size_t t = 0; t < m.F.size(); ++t) {
    const auto& tri = m.F[t];
    const V3 a = m.V[tri[0]], b = m.V[tri[1]], c = m.V[tri[2]];
    const V3 nn = facetNormal(a, b, c);
    float rec[12] = {float(nn.x), float(nn.y), float(nn.z), float(a.x), float(a.y), float(a.z),
                     float(b.x),  float(b.y),  float(b.z),  float(c.x), float(c.y), float(c.z)};
    unsigned char r[50] = {};
    std::memcpy(r, rec, 48);
    if constexpr (!kHostLittle)
      for (int k = 0; k < 12; ++k) std::reverse(r + 4 * k, r + 4 * k + 4);
    buf.insert(buf.end(), r, r + 50);
    if (buf.size() >= kBatch * 50) {
      f.write(buf.data(), buf.size());
      buf.clear();
    }
  }
  f.write(buf.data(), buf.size());
}

// OBJ and OFF: a header line with the two counts, then a line a vertex and a line a triangle.
struct TextFormat {
  const char *head, *between, *tail;  // around the vertex and triangle counts
  const char *vertex, *face;          // the start of a vertex's and of a triangle's line
  uint64_t firstIndex;                // what the first vertex is called
};

void writeText(const Mesh& m, AtomicFile& f, const TextFormat& fmt) {
  TextOut o(f);
  o.put(fmt.head);
  o.num(uint64_t(m.V.size()));
  o.put(fmt.between);
  o.num(uint64_t(m.F.size()));
  o.put(fmt.tail);
  o.endLine();
  for (const auto& p : m.V) {
    o.put(fmt.vertex);
    o.triple(p.x, p.y, p.z);
  }
  const uint64_t i0 = fmt.firstIndex;
  for (const auto& t : m.F) {
    o.put(fmt.face);
    o.triple(uint64_t(t[0]) + i0, uint64_t(t[1]) + i0, uint64_t(t[2]) + i0);
  }
  o.flush();
}

void writeObj(const Mesh& m, AtomicFile& f) {
  writeText(m, f, {"# written by gmlrun: ", " vertices, ", " triangles", "v ", "f ", 1});
}

void writeOff(const Mesh& m, AtomicFile& f) { writeText(m, f, {"OFF\n", " ", " 0", "", "3 ", 0}); }

void writePly(const Mesh& m, AtomicFile& f) {
  std::string h = "ply\nformat binary_little_endian 1.0\ncomment written by gmlrun\nelement vertex " +
                  std::to_string(m.V.size()) + "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(m.F.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  f.write(h);
  std::vector<unsigned char> buf;
  constexpr size_t kBatch = 1 << 20;
  buf.reserve(kBatch + 64);
  auto put32 = [&](const void* p) {
    unsigned char b[4];
    std::memcpy(b, p, 4);
    if constexpr (!kHostLittle) std::reverse(b, b + 4);
    buf.insert(buf.end(), b, b + 4);
  };
  auto flushIfFull = [&] {
    if (buf.size() >= kBatch) {
      f.write(buf.data(), buf.size());
      buf.clear();
    }
  };
  for (const auto& p : m.V) {
    const float xyz[3] = {float(p.x), float(p.y), float(p.z)};
    for (const float& x : xyz) put32(&x);
    flushIfFull();
  }
  for (const auto& t : m.F) {
    buf.push_back(3);
    for (uint32_t i : t) {
      const int32_t s = static_cast<int32_t>(i);
      put32(&s);
    }
    flushIfFull();
  }
  f.write(buf.data(), buf.size());
}

std::string writeExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  const auto& exts = meshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    failWrite(path, (ext.empty() ? std::string("no file extension") : "unknown extension '" + excerpt(ext) + "'") +
                        " (supported: " + meshExtensionList() + ", 3mf)");
  return ext;
}

}  // namespace
}  // namespace io

using namespace io;

void saveMesh(const Mesh& m, const std::string& path, OutputPlace* place) {
  if (lowerExtension(path) == ".3mf") {
    checkWritable(m, path);
    save3mf({ScenePart{fs::path(path).stem().string(), &m, {0.8f, 0.8f, 0.8f, 1.0f}}}, path, place);
    return;
  }
  const std::string ext = writeExtension(path);
  checkWritable(m, path);
  if (ext == ".gltf" || ext == ".glb") {
    const ScenePart part{fs::path(path).stem().string(), &m, {0.8f, 0.8f, 0.8f, 1.0f}};
    writeScene({part}, path, ext == ".glb", place);
    return;
  }
  if (ext == ".stl" && m.F.size() > std::numeric_limits<uint32_t>::max()) failWrite(path, "too many triangles for STL");
  AtomicFile f(path, place);
  try {
    if (ext == ".stl")
      writeStl(m, f);
    else if (ext == ".obj")
      writeObj(m, f);
    else if (ext == ".ply")
      writePly(m, f);
    else
      writeOff(m, f);
  } catch (const GeomError&) {
    throw;
  } catch (const std::exception& ex) {
    failWrite(path, ex.what());
  }
  f.commit();
}

}  // namespace gk
