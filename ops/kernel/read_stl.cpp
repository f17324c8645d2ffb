// read_stl.cpp: binary and ASCII STL, and the binary STL loader that welds while it reads.
#include "mesh_io_detail.h"

#include "hash.h"

namespace gk::io {

namespace {

Mesh readStlBinary(const Ctx& c, std::string_view data, uint32_t count) {
  if (uint64_t(count) * 3 > std::numeric_limits<uint32_t>::max()) c.fail("binary STL has too many triangles");
  Mesh m;
  m.V.resize(size_t(count) * 3);
  m.F.resize(count);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + 84;
  for (uint32_t t = 0; t < count; ++t, p += 50) {
    float f[9];
    if constexpr (kHostLittle) {
      std::memcpy(f, p + 12, sizeof f);
    } else {
      for (int k = 0; k < 9; ++k) f[k] = loadScalar<float>(p + 12 + 4 * k, true);
    }
    V3* v = &m.V[size_t(t) * 3];
    v[0] = V3(f[0], f[1], f[2]);
    v[1] = V3(f[3], f[4], f[5]);
    v[2] = V3(f[6], f[7], f[8]);
    m.F[t] = {3 * t, 3 * t + 1, 3 * t + 2};
  }
  return m;
}

Mesh readStlAscii(const Ctx& c, std::string_view data) {
  const char *b = data.data(), *p = b, *e = b + data.size();
  Mesh m;
  std::vector<uint32_t> loop;
  bool inFacet = false;
  auto failAt = [&](const char* where, const std::string& why) {
    c.fail("ASCII STL line " + std::to_string(lineOf(b, where)) + ": " + why);
  };
  // 'word' in quotes, appended rather than "'" + ...: GCC 12's -Wrestrict misreads that insert (PR 105329)
  auto quoted = [](std::string_view word) { return std::string("'").append(excerpt(word)).append("'"); };
  auto closeLoop = [&](const char* where) {
    if (loop.empty()) return;
    if (loop.size() < 3) failAt(where, "facet with only " + plural(loop.size(), "vertex", "vertices"));
    addFan(m.F, loop);
    loop.clear();
  };
  for (;;) {
    p = skipSpace(p, e);
    if (p == e) break;
    const char* w = p;
    p = tokenEnd(p, e);
    const std::string_view word(w, static_cast<size_t>(p - w));
    if (ieq(word, "vertex")) {
      if (!inFacet) failAt(w, "'vertex' outside a facet");
      double xyz[3];
      for (double& x : xyz) {
        p = skipBlank(p, e);
        if (!parseReal(p, e, x)) failAt(p, "'vertex' needs three numbers");
      }
      if (m.V.size() >= std::numeric_limits<uint32_t>::max()) failAt(w, "too many vertices");
      loop.push_back(static_cast<uint32_t>(m.V.size()));
      m.V.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (ieq(word, "facet")) {
      if (inFacet) failAt(w, "'facet' inside a facet (missing 'endfacet')");
      inFacet = true;
      const char* q = skipBlank(p, e);
      const char* qe = tokenEnd(q, e);
      if (ieq(std::string_view(q, static_cast<size_t>(qe - q)), "normal")) {  // normals are ignored
        p = qe;
        for (int k = 0; k < 3; ++k) p = tokenEnd(skipBlank(p, e), e);
      }
    } else if (ieq(word, "outer") || ieq(word, "loop")) {
      if (!inFacet) failAt(w, quoted(word) + " outside a facet");
    } else if (ieq(word, "endloop")) {
      closeLoop(w);
    } else if (ieq(word, "endfacet")) {
      closeLoop(w);
      inFacet = false;
    } else if (ieq(word, "solid") || ieq(word, "endsolid")) {
      if (inFacet) failAt(w, quoted(word) + " inside a facet");
      while (p < e && *p != '\n') ++p;  // the solid's name
    } else {
      failAt(w, "unexpected " + quoted(word));
    }
  }
  if (inFacet || !loop.empty()) c.fail("truncated ASCII STL (the file ends inside a facet)");
  return m;
}

bool looksLikeText(std::string_view data) {
  const size_t n = std::min<size_t>(data.size(), 1024);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char ch = static_cast<unsigned char>(data[i]);
    if ((ch < 0x20 && !isSpace(static_cast<char>(ch))) || ch == 0x7f) return false;
  }
  return true;
}

}  // namespace

Mesh readStl(const Ctx& c, std::string_view data) {
  const size_t n = data.size();
  const char* s = skipSpace(data.data(), data.data() + n);
  const bool solid = static_cast<size_t>(data.data() + n - s) >= 5 && ieq(std::string_view(s, 5), "solid");
  const bool text = looksLikeText(data);
  uint32_t count = 0;
  if (n >= 84) {
    count = loadScalar<uint32_t>(reinterpret_cast<const unsigned char*>(data.data()) + 80, !kHostLittle);
    if (84 + 50 * uint64_t(count) == n) return readStlBinary(c, data, count);
  }
  if (text) {
    if (solid) return readStlAscii(c, data);
    c.fail("not an STL file (text that does not start with 'solid')");
  }
  if (n < 84) c.fail("not an STL file (" + std::to_string(n) + " bytes: too short for binary STL, and not ASCII)");
  const uint64_t need = 84 + 50 * uint64_t(count);
  if (n < need)
    c.fail("truncated binary STL (header says " + plural(count, "triangle", "triangles") + ", file holds " +
           std::to_string((n - 84) / 50) + ")");
  c.warn("ignored " + std::to_string(n - need) + " bytes after the last of the binary STL's " + std::to_string(count) +
         " triangles");
  return readStlBinary(c, data, count);
}

namespace {

inline uint64_t hashFloats(const float* p) {
  uint32_t b[3];
  std::memcpy(b, p, sizeof b);
  return hashCombine(hashMix(uint64_t(b[0]) << 32 | b[1]), b[2]);
}

}  // namespace

bool loadBinaryStlWelded(const Ctx& c, FastStlResult& r) {
  const uintmax_t size = checkReadable(c);
  if (size < 84) return false;
  FilePtr f = openForReading(c);
  unsigned char head[84];
  if (std::fread(head, 1, 84, f.get()) != 84) return false;
  const uint32_t count = loadScalar<uint32_t>(head + 80, !kHostLittle);
  if (84 + 50 * uint64_t(count) != size) return false;
  if (uint64_t(count) * 3 > std::numeric_limits<uint32_t>::max()) c.fail("binary STL has too many triangles");
  {
    size_t cap = 1024;
    while (cap < size_t(count)) cap <<= 1;
    // triangles (12 bytes), about count/2 vertices (24 bytes), the weld table (16 bytes a slot)
    checkMemory(c, 24.0 * count + 16.0 * double(cap), "its " + std::to_string(count) + " triangles");
  }

  Mesh& m = r.mesh;
  m.F.reserve(count);
  m.V.reserve(count / 2 + 16);
  // Each slot holds its corner, so a probe touches one cache line (prefetched below).
  struct Slot {
    float k[3];
    uint32_t v;
  };
  constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  size_t cap = 1024;
  while (cap < size_t(count)) cap <<= 1;  // a closed mesh has about count/2 vertices: load <= 1/2
  std::vector<Slot> table(cap, Slot{{0, 0, 0}, kEmpty});
  auto rehash = [&] {
    std::vector<Slot> old(cap * 2, Slot{{0, 0, 0}, kEmpty});
    old.swap(table);
    cap *= 2;
    for (const Slot& o : old) {
      if (o.v == kEmpty) continue;
      size_t s = hashFloats(o.k) & (cap - 1);
      while (table[s].v != kEmpty) s = (s + 1) & (cap - 1);
      table[s] = o;
    }
  };
  auto lookup = [&](const float* k, uint64_t h) -> uint32_t {
    if (m.V.size() + 1 > cap / 2) rehash();
    for (size_t s = h & (cap - 1);; s = (s + 1) & (cap - 1)) {
      Slot& slot = table[s];
      if (slot.v == kEmpty) {
        slot = Slot{{k[0], k[1], k[2]}, static_cast<uint32_t>(m.V.size())};
        m.V.emplace_back(k[0], k[1], k[2]);
        return slot.v;
      }
      if (std::memcmp(slot.k, k, 12) == 0) return slot.v;
    }
  };

  constexpr size_t kChunk = 4096;
  std::vector<unsigned char> buf(kChunk * 50);
  std::vector<float> corner(kChunk * 9);
  std::vector<uint64_t> hash(kChunk * 3);
  for (uint32_t t0 = 0; t0 < count; t0 += static_cast<uint32_t>(kChunk)) {
    const size_t k = std::min<size_t>(kChunk, count - t0);
    if (std::fread(buf.data(), 50, k, f.get()) != k) c.fail("read error (did the file change while it was read?)");
    for (size_t j = 0; j < k; ++j) {
      const unsigned char* rec = buf.data() + 50 * j + 12;
      for (int q = 0; q < 9; ++q) {
        float x = loadScalar<float>(rec + 4 * q, !kHostLittle);
        x += 0.0f;  // -0 -> +0
        checkCoordinate(c, 3 * (size_t(t0) + j) + q / 3, x);
        corner[9 * j + q] = x;
      }
      for (int q = 0; q < 3; ++q) hash[3 * j + q] = hashFloats(&corner[9 * j + 3 * q]);
    }
    for (size_t j = 0; j < k; ++j) {
      if (j + 8 < k)
        for (int q = 0; q < 3; ++q) __builtin_prefetch(&table[hash[3 * (j + 8) + q] & (cap - 1)]);
      const float* a = &corner[9 * j];
      if (std::memcmp(a, a + 3, 12) == 0 || std::memcmp(a + 3, a + 6, 12) == 0 || std::memcmp(a, a + 6, 12) == 0) {
        ++r.dropped;
        continue;
      }
      const uint32_t i0 = lookup(a, hash[3 * j]);
      const uint32_t i1 = lookup(a + 3, hash[3 * j + 1]);
      const uint32_t i2 = lookup(a + 6, hash[3 * j + 2]);
      m.F.push_back({i0, i1, i2});
    }
  }
  return true;
}

}  // namespace gk::io
