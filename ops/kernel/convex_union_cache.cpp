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

// The snapped pieces, bit for bit: all the union reads but the output grid.
std::vector<int64_t> keyOf(const std::vector<UnionPolytope>& rel) {
  std::vector<int64_t> k;
  auto add = [&](V3 v) {
    for (int c = 0; c < 3; c++) k.push_back(int64_t(bitsOf(v[c])));
  };
  for (const UnionPolytope& u : rel) {
    k.push_back(int64_t(u.planes.size()));
    add(u.box.min), add(u.box.max);
    for (const UnionPlane& pl : u.planes) {
      add(pl.n), add(pl.p);
      k.push_back(int64_t(bitsOf(pl.beyond)));
      k.push_back(int64_t(pl.fit.size()) * 2 + pl.open);
      for (const V3& f : pl.fit) add(f);
    }
  }
  return k;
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
  auto onGrid = [&](V3 p, double (*r)(double)) {
    const V3 d = p - o;
    return V3{r(d.x / snap) * snap, r(d.y / snap) * snap, r(d.z / snap) * snap};
  };
  auto near = [](double x) { return std::nearbyint(x); };
  // Boxes: a step out from the nearest (a rounding at a half-step, not at a whole one, where
  // round figures such as a radius fall).
  auto down = [](double x) { return std::nearbyint(x) - 1; };
  auto up = [](double x) { return std::nearbyint(x) + 1; };
  std::vector<UnionPolytope> rel(pieces);
  for (UnionPolytope& u : rel) {
    if (u.planes.empty()) continue;
    u.box = Box{onGrid(u.box.min, down), onGrid(u.box.max, up)};
    for (UnionPlane& pl : u.planes) {
      pl.p = onGrid(pl.p, near);
      for (V3& f : pl.fit) f = onGrid(f, near);
      const double m = std::max({std::fabs(pl.n.x), std::fabs(pl.n.y), std::fabs(pl.n.z)});
      if (m > 0 && std::isfinite(m)) {
        const double st = std::ldexp(1.0, std::ilogb(m) - 40);
        pl.n = V3{std::nearbyint(pl.n.x / st) * st, std::nearbyint(pl.n.y / st) * st, std::nearbyint(pl.n.z / st) * st};
      }
    }
  }
  // The output grid of the pieces where they are (not about o): the moved-back vertices, multiples
  // of it within its 2^52 steps, are doubles.
  base.grid = outputGrid(all0);
  // Moved back by o rounded to the grid: exactly, the vertices being on it too.
  const double g = base.grid;
  const V3 oq{std::nearbyint(o.x / g) * g, std::nearbyint(o.y / g) * g, std::nearbyint(o.z / g) * g};
  Mesh m;
  Loops l;
  ConvexUnionStats st;
  std::vector<int64_t> key;
  uint64_t h = 0;
  if (cache) {
    key = keyOf(rel);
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
  const bool ok = unionTries(rel, base, nullptr, m, st, l);
  appendLoops(m, l, out, loops, &oq);
  if (stats) *stats = st;
  if (cache && cache->entries_.size() < cache->maxEntries_) {
    cache->index_[h].push_back(cache->entries_.size());
    cache->entries_.push_back({std::move(key), std::move(m), std::move(l), ok, st});
  }
  return ok;
}

}  // namespace gk
