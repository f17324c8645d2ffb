// solidify_exact.cpp: solidify's exact union mode (see solidify_exact.h).
#include "solidify_exact.h"

#include <string>

#include "convex_union.h"
#include "mesh_check.h"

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
    stats->pieces = analyze(m).components;
  }
  return m;
}

}  // namespace gk
