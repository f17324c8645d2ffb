// read_obj.cpp: Wavefront OBJ (v and f statements).
#include "mesh_io_detail.h"

namespace gk::io {

Mesh readObj(const Ctx& c, std::string_view data) {
  const char *b = data.data(), *p = b, *e = b + data.size();
  Mesh m;
  {
    // Counting the 'v' and 'f' lines first (a memchr pass) sizes the arrays once: growing them
    // by doubling copied and page-faulted ~2x their final size, which cost more than the pass.
    size_t nv = 0, nf = 0;
    for (const char* q = b; q < e;) {
      const char* le = static_cast<const char*>(std::memchr(q, '\n', static_cast<size_t>(e - q)));
      if (!le) le = e;
      if (le - q >= 2 && q[1] == ' ') nv += q[0] == 'v', nf += q[0] == 'f';
      q = le + 1;
    }
    m.V.reserve(std::min<size_t>(nv, std::numeric_limits<uint32_t>::max()));
    m.F.reserve(std::min<size_t>(nf, std::numeric_limits<uint32_t>::max()));
  }
  std::vector<uint32_t> poly;
  size_t shortFaces = 0;
  uint64_t maxIndex = 0;  // largest absolute (1-based) index, checked at the end
  const char* maxIndexAt = nullptr;
  auto failAt = [&](const char* where, const std::string& why) {
    c.fail("OBJ line " + std::to_string(lineOf(b, where)) + ": " + why);
  };
  while (p < e) {
    const char* le = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(e - p)));
    if (!le) le = e;
    const char* q = skipBlank(p, le);
    const char* line = q;
    p = le + (le < e ? 1 : 0);
    if (q == le || *q == '#') continue;
    const char* ke = q;
    while (ke < le && !isBlank(*ke)) ++ke;
    const std::string_view key(q, static_cast<size_t>(ke - q));
    q = ke;
    if (key == "v") {
      double xyz[3];
      for (double& x : xyz) {
        q = skipBlank(q, le);
        if (!parseReal(q, le, x)) failAt(line, "'v' needs three numbers");
      }
      if (m.V.size() >= std::numeric_limits<uint32_t>::max()) failAt(line, "too many vertices");
      m.V.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (key == "f") {
      poly.clear();
      for (;;) {
        q = skipBlank(q, le);
        if (q == le || *q == '#') break;
        const char* tok = q;
        long long idx;
        if (!parseInt(q, le, idx))
          failAt(line, "bad face index '" + excerpt(std::string_view(tok, tokenEnd(tok, le) - tok)) + "'");
        if (q < le && !isBlank(*q) && *q != '/')
          failAt(line, "bad face index '" + excerpt(std::string_view(tok, tokenEnd(tok, le) - tok)) + "'");
        while (q < le && !isBlank(*q)) ++q;  // the /vt/vn part
        if (idx == 0) failAt(line, "face index 0 (OBJ indices start at 1)");
        if (idx > 0) {
          if (uint64_t(idx) > std::numeric_limits<uint32_t>::max())
            failAt(line, "face index " + std::to_string(idx) + " is too large");
          if (uint64_t(idx) > maxIndex) {
            maxIndex = uint64_t(idx);
            maxIndexAt = line;
          }
          poly.push_back(static_cast<uint32_t>(idx - 1));
        } else {
          if (-idx > static_cast<long long>(m.V.size()))
            failAt(line, "relative face index " + std::to_string(idx) + " but only " +
                             plural(m.V.size(), "vertex is", "vertices are") + " defined so far");
          poly.push_back(static_cast<uint32_t>(static_cast<long long>(m.V.size()) + idx));
        }
      }
      if (poly.size() < 3)
        ++shortFaces;
      else
        addFan(m.F, poly);
    }
    // vt, vn, vp, g, o, s, usemtl, mtllib, l, p, ...: not geometry we need
  }
  if (maxIndex > m.V.size())
    failAt(maxIndexAt, "face refers to vertex " + std::to_string(maxIndex) + " but the file has only " +
                           plural(m.V.size(), "vertex", "vertices"));
  if (shortFaces) c.warn("skipped " + plural(shortFaces, "face", "faces") + " with fewer than 3 vertices");
  return m;
}

}  // namespace gk::io
