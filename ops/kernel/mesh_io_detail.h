// mesh_io_detail.h: what the mesh readers and writers (read_*.cpp, mesh_read.cpp, mesh_write.cpp,
// write_gltf.cpp) share: the context of one load, the bounded file read, byte and text scanning,
// and the entry points each format's file gives the dispatch. Internal to the kernel; the API is
// mesh_io.h.
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>
#include <unistd.h>

#include "fptraps.h"
#include "mesh_io.h"

namespace gk::io {

namespace fs = std::filesystem;

using Tri = std::array<uint32_t, 3>;

inline std::string lowerExtension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// A printable, bounded rendering of some bytes for messages.
inline std::string excerpt(std::string_view s, size_t max = 24) {
  std::string out;
  for (char c : s.substr(0, max))
    out += (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) ? c : '?';
  if (s.size() > max) out += "...";
  return out;
}

// Context of one load: the path for messages, the warnings sink, the opened file and the memory
// the load may take (0: no limit).
struct Ctx {
  const std::string& path;
  std::string* warnings;
  InputFile* in = nullptr;
  size_t maxBytes = 0;
  [[noreturn]] void fail(const std::string& why) const { throw GeomError("cannot read '" + path + "': " + why); }
  void warn(const std::string& w) const {
    if (!warnings) return;
    if (!warnings->empty()) *warnings += '\n';
    *warnings += "'" + path + "': " + w;
  }
};

// Refuses a non-finite coordinate or one beyond kMaxCoordinate; i is the 0-based vertex number.
inline void checkCoordinate(const Ctx& c, size_t i, double x) {
  if (std::isfinite(x) && std::fabs(x) <= kMaxCoordinate) return;
  char buf[64];
  if (!std::isfinite(x)) {
    std::snprintf(buf, sizeof buf, "%g", x);
    c.fail("vertex " + std::to_string(i + 1) + " has a non-finite coordinate (" + buf + ")");
  }
  std::snprintf(buf, sizeof buf, "%g (limit %g)", x, kMaxCoordinate);
  c.fail("coordinates too large: vertex " + std::to_string(i + 1) + " has " + buf);
}

// Refuses a load that would take more than the memory it may (--max-memory), before allocating.
inline void checkMemory(const Ctx& c, double bytes, const std::string& what) {
  if (!c.maxBytes || bytes <= double(c.maxBytes)) return;
  throw MemoryLimitError("cannot read '" + c.path + "': " + what + " would take " +
                         std::to_string(uint64_t(bytes / 1048576)) + " MB, past --max-memory (" +
                         std::to_string(c.maxBytes >> 20) + " MB left)");
}

// Size of the opened regular file (checked when it was opened), or a GeomError when it is empty.
inline uintmax_t checkReadable(const Ctx& c) {
  if (c.in->size == 0) c.fail("empty file");
  return c.in->size;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// A stdio stream over the opened file, from its start.
inline FilePtr openForReading(const Ctx& c) {
  const int fd = ::dup(c.in->fd.get());
  if (fd < 0) c.fail(std::strerror(errno));
  std::FILE* f = ::fdopen(fd, "rb");
  if (!f) {
    ::close(fd);
    c.fail(std::strerror(errno));
  }
  std::rewind(f);
  return FilePtr(f);
}

// The whole file, read with one copy (no zero-filling of the buffer).
struct FileBytes {
  std::unique_ptr<char[]> bytes;
  size_t size = 0;
  std::string_view view() const { return {bytes.get(), size}; }
};

inline FileBytes readWholeFile(const Ctx& c) {
  const uintmax_t size = checkReadable(c);
  if (size > std::numeric_limits<size_t>::max() / 2) c.fail("file too large");
  // The bytes, and a mesh at least as large again (parsed coordinates are wider than the text).
  checkMemory(c, 2.0 * double(size), "the file");
  FileBytes d;
  d.bytes.reset(new char[static_cast<size_t>(size)]);
  if (::lseek(c.in->fd.get(), 0, SEEK_SET) < 0 ||
      !readAll(c.in->fd.get(), d.bytes.get(), static_cast<size_t>(size), d.size))
    c.fail(std::string("read error: ") + std::strerror(errno));
  if (d.size == 0) c.fail("empty file");
  return d;
}

// ---------------------------------------------------------------- little helpers for bytes and text

template <class T>
inline T loadScalar(const unsigned char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (swap) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    std::reverse(b, b + sizeof v);
    std::memcpy(&v, b, sizeof v);
  }
  return v;
}
constexpr bool kHostLittle = std::endian::native == std::endian::little;

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool isSpace(char c) { return isBlank(c) || c == '\n'; }
inline const char* skipBlank(const char* p, const char* e) {
  while (p < e && isBlank(*p)) ++p;
  return p;
}
inline const char* skipSpace(const char* p, const char* e) {
  while (p < e && isSpace(*p)) ++p;
  return p;
}
inline const char* tokenEnd(const char* p, const char* e) {
  while (p < e && !isSpace(*p)) ++p;
  return p;
}

inline size_t lineOf(const char* begin, const char* p) { return 1 + static_cast<size_t>(std::count(begin, p, '\n')); }

// Parses a decimal real at p (leading '+' allowed); advances p. Overflow gives +-inf (refused later),
// underflow gives 0.
inline bool parseReal(const char*& p, const char* e, double& out) {
  const char* q = p;
  if (q < e && *q == '+') ++q;
  auto r = std::from_chars(q, e, out);
  if (r.ec == std::errc::result_out_of_range) {
    char tmp[128];
    const size_t len = std::min<size_t>(static_cast<size_t>(r.ptr - q), sizeof tmp - 1);
    std::memcpy(tmp, q, len);
    tmp[len] = 0;
    FpTrapsOff off;  // the overflow to +-inf is meant: the coordinate check refuses it with a message
    out = std::strtod(tmp, nullptr);
  } else if (r.ec != std::errc()) {
    return false;
  }
  p = r.ptr;
  return true;
}

inline bool parseInt(const char*& p, const char* e, long long& out) {
  const char* q = p;
  if (q < e && *q == '+') ++q;
  auto r = std::from_chars(q, e, out);
  if (r.ec != std::errc()) return false;
  p = r.ptr;
  return true;
}

inline bool ieq(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Fan-triangulates poly (indices already validated or to be validated) into F.
inline void addFan(std::vector<Tri>& F, const std::vector<uint32_t>& poly) {
  for (size_t k = 1; k + 1 < poly.size(); ++k) F.push_back({poly[0], poly[k], poly[k + 1]});
}

inline std::string plural(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// ---------------------------------------------------------------- the formats (read_*.cpp)

Mesh readStl(const Ctx& c, std::string_view data);
Mesh readObj(const Ctx& c, std::string_view data);
Mesh readPly(const Ctx& c, std::string_view data);
Mesh readOff(const Ctx& c, std::string_view data);
Mesh readGltf(const Ctx& c, std::string_view data, bool binary);

// Binary STL straight into a welded mesh: streams the records through a small buffer and merges
// bitwise-equal corners with a growing open-addressing hash, so the soup is never built. Returns
// false (having read only the header) when the file is not a well-sized binary STL.
struct FastStlResult {
  Mesh mesh;
  size_t dropped = 0;  // triangles with two equal corners
};
bool loadBinaryStlWelded(const Ctx& c, FastStlResult& r);

// ---------------------------------------------------------------- writing (mesh_write.cpp, write_gltf.cpp)

[[noreturn]] inline void failWrite(const std::string& path, const std::string& why) {
  throw GeomError("cannot write '" + path + "': " + why);
}

// Refuses a mesh with a bad index or a non-finite coordinate (failWrite).
void checkWritable(const Mesh& m, const std::string& path);
// Writes parts as a .glb (binary) or a self-contained .gltf.
void writeScene(const std::vector<ScenePart>& parts, const std::string& path, bool binary, OutputPlace* place);

}  // namespace gk::io
