// solidify_exact.cpp: solidify's exact union mode (see solidify_exact.h).
#include "solidify_exact.h"

#include <numeric>
#include <string>

#include "convex_union.h"

namespace gk {

Mesh solidifyExactUnion(const Lines& segs, const SolidifyOptions& opt, SolidifyStats* stats) {
  std::vector<UnionPolytope> pieces;
  pieces.reserve(segs.size());
  for (const Seg& s : segs) {
    const double ra = s.ra > 0 ? s.ra : opt.radius, rb = s.rb > 0 ? s.rb : opt.radius;
    if (!(ra > 0) || !(rb > 0)) throw GeomError("solidify: a strut end radius is <= 0 (set radius)");
    UnionPolytope u = frustumPolytope(s.a, s.b, ra, rb, opt.sides);
    if (!u.planes.empty()) pieces.push_back(std::move(u));
  }
  Mesh m;
  ConvexUnionStats cs;
  convexUnion(pieces, m, &cs);
  if (stats) {
    *stats = SolidifyStats{};
    stats->struts = pieces.size();
    stats->unionTriangles = m.F.size();
    stats->exactContacts = cs.nonManifoldEdges + cs.nonManifoldVertices;
    // Shells: triangles joined through shared vertices.
    std::vector<uint32_t> up(m.V.size());
    std::iota(up.begin(), up.end(), 0u);
    auto find = [&](uint32_t a) {
      while (up[a] != a) a = up[a] = up[up[a]];
      return a;
    };
    for (const auto& f : m.F) up[find(f[1])] = find(f[0]), up[find(f[2])] = find(f[0]);
    std::vector<char> root(m.V.size(), 0);
    for (const auto& f : m.F) root[find(f[0])] = 1;
    for (char r : root) stats->pieces += size_t(r);
  }
  return m;
}

}  // namespace gk
