// convex_union_cache.cpp: convexUnionAt and its cache (see convex_union.h): the union about a
// point in a frame fixed by the point (origin there, a power-of-two unit), so that the same
// configuration about another point gives the same integer planes, the key of the cache.
#include <cmath>
#include <cstring>

#include "convex_union.h"
#include "convex_union_detail.h"

namespace gk {

namespace {

uint64_t bitsOf(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// nearbyint for |x| < 2^51 without a library call (adding and taking 1.5 * 2^52 rounds to an
// integer, to even at a half, as nearbyint does in the default rounding).
double nearest(double x) {
  if (!(std::fabs(x) < 0x1p51)) return std::nearbyint(x);
  return (x + 0x1.8p52) - 0x1.8p52;
}

// The power of two at or below x > 0 (2^ilogb(x)), from its exponent bits where x is normal.
double pow2Below(double x) {
  if (!(x >= 0x1p-1000)) return std::ldexp(1.0, std::ilogb(x));
  const uint64_t b = bitsOf(x) & 0x7FF0000000000000ull;
  double r;
  std::memcpy(&r, &b, sizeof r);
  return r;
}

// The pieces about o, snapped (see convexUnionAt): into rel and/or, bit for bit, into key (all
// the union reads but the output grid; pieces without planes, which it skips, left out).
void snapPieces(const std::vector<UnionPolytope>& pieces, V3 o, double snap, std::vector<UnionPolytope>* rel,
                std::vector<int64_t>* key) {
  auto onGrid = [&](V3 p, int out) {  // out: -1 / +1 a step down / up from the nearest
    const V3 d = p - o;
    return V3{(nearest(d.x / snap) + out) * snap, (nearest(d.y / snap) + out) * snap,
              (nearest(d.z / snap) + out) * snap};
  };
  auto add = [&](V3 v) {
    for (int c = 0; c < 3; c++) key->push_back(int64_t(bitsOf(v[c])));
  };
  if (rel) *rel = pieces;
  for (size_t i = 0; i < pieces.size(); i++) {
    const UnionPolytope& u = pieces[i];
    if (u.planes.empty()) continue;
    // Boxes: a step out from the nearest (a rounding at a half-step, not at a whole one, where
    // round figures such as a radius fall).
    const Box b{onGrid(u.box.min, -1), onGrid(u.box.max, 1)};
    if (rel) (*rel)[i].box = b;
    if (key) key->push_back(int64_t(u.planes.size())), add(b.min), add(b.max);
    for (size_t k = 0; k < u.planes.size(); k++) {
      const UnionPlane& pl = u.planes[k];
      V3 n = pl.n;
      const double m = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
      if (m > 0 && std::isfinite(m)) {
        const double st = pow2Below(m) * 0x1p-40;
        n = V3{nearest(n.x / st) * st, nearest(n.y / st) * st, nearest(n.z / st) * st};
      }
      const V3 p = onGrid(pl.p, 0);
      if (rel) {
        UnionPlane& r = (*rel)[i].planes[k];
        r.n = n, r.p = p;
        for (V3& f : r.fit) f = onGrid(f, 0);
      }
      if (key) {
        add(n), add(p);
        key->push_back(int64_t(bitsOf(pl.beyond)));
        key->push_back(int64_t(pl.fit.size()) * 2 + pl.open);
        for (const V3& f : pl.fit) add(onGrid(f, 0));
      }
    }
  }
}

uint64_t hashOf(const std::vector<int64_t>& k) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (int64_t v : k) h = (h ^ uint64_t(v)) * 0x100000001b3ull, h ^= h >> 29;
  return h;
}

}  // namespace

bool convexUnionAt(V3 o, const std::vector<UnionPolytope>& pieces, Mesh& out, ConvexUnionStats* stats,
                   ConvexUnionCache* cache, std::vector<std::vector<uint32_t>>* loops) {
  using namespace cu;
  if (loops) loops->clear();
  const Box all0 = piecesBox(pieces);
  if (all0.empty()) {
    if (stats) *stats = ConvexUnionStats{};
    return true;
  }
  // The frame: origin at o, a power-of-two unit with the pieces within 2^26 units.
  double reach = 1e-300;
  for (int k = 0; k < 3; k++) reach = std::max({reach, std::fabs(all0.min[k] - o[k]), std::fabs(all0.max[k] - o[k])});
  reach *= 1 + 1e-5;
  if (!std::isfinite(reach)) throw GeomError("convexUnion: the polytopes' extent is not finite");
  Frame base;
  base.unit = std::ldexp(1.0, std::ilogb(reach / kHalf) + 1);
  base.origin = V3{0, 0, 0};
  // The pieces about o, snapped: points to multiples of 1/16 unit (boxes outward), normals to
  // 2^-40 of their largest component. The same struts about another node (a rounding apart)
  // then are the same numbers, but where one falls within that rounding of a half-step.
  const double snap = base.unit / 16;
  // The output grid of the pieces where they are (not about o): the moved-back vertices, multiples
  // of it within its 2^52 steps, are doubles.
  base.grid = outputGrid(all0);
  // Moved back by o rounded to the grid: exactly, the vertices being on it too.
  const double g = base.grid;
  const V3 oq{std::nearbyint(o.x / g) * g, std::nearbyint(o.y / g) * g, std::nearbyint(o.z / g) * g};
  thread_local std::vector<int64_t> key;
  uint64_t h = 0;
  if (cache) {
    key.clear();
    snapPieces(pieces, o, snap, nullptr, &key);
    key.push_back(int64_t(bitsOf(base.grid)));
    h = hashOf(key);
    auto it = cache->index_.find(h);
    if (it != cache->index_.end())
      for (size_t e : it->second) {
        const ConvexUnionCache::Entry& E = cache->entries_[e];
        if (E.key != key) continue;
        cache->hits++;
        appendLoops(E.mesh, E.loops, out, loops, &oq);
        if (stats) *stats = E.stats;
        return E.ok;
      }
    cache->misses++;
  }
  std::vector<UnionPolytope> rel;
  snapPieces(pieces, o, snap, &rel, nullptr);
  Mesh m;
  Loops l;
  ConvexUnionStats st;
  const bool ok = unionTries(rel, base, nullptr, m, st, l);
  appendLoops(m, l, out, loops, &oq);
  if (stats) *stats = st;
  if (cache && cache->entries_.size() < cache->maxEntries_) {
    cache->index_[h].push_back(cache->entries_.size());
    cache->entries_.push_back({key, std::move(m), std::move(l), ok, st});
  }
  return ok;
}

}  // namespace gk
