// read_off.cpp: OFF and its variants (COFF, NOFF, CNOFF, STOFF).
#include "mesh_io_detail.h"

namespace gk::io {

Mesh readOff(const Ctx& c, std::string_view data) {
  const char *b = data.data(), *p = b, *e = b + data.size();
  // Next line with content, '#' comments removed; returns false at the end of the file.
  const char *ls = nullptr, *le = nullptr;
  auto nextLine = [&]() {
    while (p < e) {
      const char* end = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(e - p)));
      if (!end) end = e;
      ls = skipBlank(p, end);
      const char* hash = static_cast<const char*>(std::memchr(ls, '#', static_cast<size_t>(end - ls)));
      le = hash ? hash : end;
      p = end < e ? end + 1 : e;
      if (skipBlank(ls, le) < le) return true;
    }
    return false;
  };
  auto failAt = [&](const char* where, const std::string& why) {
    c.fail("OFF line " + std::to_string(lineOf(b, where)) + ": " + why);
  };
  if (!nextLine()) c.fail("empty OFF file");
  const char* q = ls;
  const char* he = q;
  while (he < le && !isBlank(*he)) ++he;
  const std::string_view head(q, static_cast<size_t>(he - q));
  if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
    const std::string_view prefix = head.substr(0, head.size() - 3);
    if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
      c.fail("4D and nD OFF files are not supported");
    for (char ch : prefix)
      if (ch != 'S' && ch != 'T' && ch != 'C' && ch != 'N') c.fail("not an OFF file (header '" + excerpt(head) + "')");
    q = skipBlank(he, le);
    const char* we = q;
    while (we < le && !isBlank(*we)) ++we;
    if (ieq(std::string_view(q, static_cast<size_t>(we - q)), "BINARY")) c.fail("binary OFF is not supported");
    if (q == le) {
      if (!nextLine()) c.fail("truncated OFF (no vertex and face counts)");
      q = ls;
    }
  } else if (!(std::isdigit(static_cast<unsigned char>(*q)) || *q == '+')) {
    c.fail("not an OFF file (it does not start with 'OFF')");
  }
  long long nv = 0, nf = 0;
  const char* countsLine = q;
  q = skipBlank(q, le);
  if (!parseInt(q, le, nv)) failAt(countsLine, "expected the vertex count");
  q = skipBlank(q, le);
  if (!parseInt(q, le, nf)) failAt(countsLine, "expected the face count");
  if (nv < 0 || nf < 0) failAt(countsLine, "negative count");
  const size_t rest = static_cast<size_t>(e - p);
  if (static_cast<unsigned long long>(nv) > rest / 6 + 1 || static_cast<unsigned long long>(nf) > rest / 2 + 1)
    c.fail("truncated OFF (header says " + plural(static_cast<size_t>(nv), "vertex", "vertices") + " and " +
           plural(static_cast<size_t>(nf), "face", "faces") + ", the file is only " + std::to_string(data.size()) +
           " bytes)");
  Mesh m;
  m.V.reserve(static_cast<size_t>(nv));
  m.F.reserve(static_cast<size_t>(nf));
  for (long long i = 0; i < nv; ++i) {
    if (!nextLine())
      c.fail("truncated OFF (header says " + std::to_string(nv) + " vertices, file holds " + std::to_string(i) + ")");
    double xyz[3];
    q = ls;
    for (double& x : xyz) {
      q = skipBlank(q, le);
      if (!parseReal(q, le, x)) failAt(ls, "a vertex needs three numbers");
    }
    m.V.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  std::vector<uint32_t> poly;
  size_t shortFaces = 0;
  for (long long i = 0; i < nf; ++i) {
    if (!nextLine())
      c.fail("truncated OFF (header says " + std::to_string(nf) + " faces, file holds " + std::to_string(i) + ")");
    q = ls;
    long long n;
    if (!parseInt(q, le, n) || n < 0) failAt(ls, "a face must start with its vertex count");
    poly.clear();
    for (long long j = 0; j < n; ++j) {
      long long idx;
      q = skipBlank(q, le);
      if (!parseInt(q, le, idx)) failAt(ls, "face has fewer indices than its count says");
      if (idx < 0 || idx >= nv)
        failAt(ls, "face index " + std::to_string(idx) + " out of range (" +
                       plural(static_cast<size_t>(nv), "vertex", "vertices") + ")");
      poly.push_back(static_cast<uint32_t>(idx));
    }
    if (poly.size() < 3)
      ++shortFaces;
    else
      addFan(m.F, poly);
  }
  if (shortFaces) c.warn("skipped " + plural(shortFaces, "face", "faces") + " with fewer than 3 vertices");
  return m;
}

}  // namespace gk::io
