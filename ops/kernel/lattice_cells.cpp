// lattice_cells.cpp: lattices that are not whole grid lines: a unit cell tiled over a box, and
// the Gabriel graph of scattered points (a foam). Parameters are documented in lattice.h.
#include "lattice.h"
#include "solidify.h"
#include "hash.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace gk {
namespace {

// A point's key on a grid of step q: points within rounding of each other (the same corner seen
// from two cells) get the same key.
struct Key {
  int64_t x, y, z;
  bool operator==(const Key&) const = default;
};
struct KeyHash {  // the one hash (hash.h); the tables are only looked up, never walked, so no output depends on it
  size_t operator()(const Key& k) const { return size_t(hashWords(uint64_t(k.x), uint64_t(k.y), uint64_t(k.z))); }
};
Key keyOf(V3 p, double q) {
  return {int64_t(std::llround(p.x / q)), int64_t(std::llround(p.y / q)), int64_t(std::llround(p.z / q))};
}

struct PairKey {
  Key a, b;
  bool operator==(const PairKey&) const = default;
};
struct PairHash {
  size_t operator()(const PairKey& k) const { return size_t(hashCombine(KeyHash{}(k.a), KeyHash{}(k.b))); }
};
bool less(const Key& a, const Key& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace

Lines tile(const Lines& cellStruts, V3 lo, int nx, int ny, int nz, double cell) {
  Lines out;
  if (nx <= 0 || ny <= 0 || nz <= 0 || !(cell > 0) || !std::isfinite(cell)) return out;
  // Cell coordinates are exact multiples of 1/q0 for the usual cells (halves, quarters,
  // eighths), so a shared strut rounds to the same key from either cell.
  const double q = cell * 1e-6;
  std::unordered_set<PairKey, PairHash> seen;
  seen.reserve(cellStruts.size() * size_t(nx) * ny * nz);
  out.reserve(cellStruts.size() * size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const V3 o = lo + V3{double(i), double(j), double(k)} * cell;
        for (const Seg& s : cellStruts) {
          Seg t{o + s.a * cell, o + s.b * cell, s.ra, s.rb};
          Key ka = keyOf(t.a, q), kb = keyOf(t.b, q);
          if (ka == kb) continue;
          PairKey pk = less(ka, kb) ? PairKey{ka, kb} : PairKey{kb, ka};
          if (seen.insert(pk).second) out.push_back(t);
        }
      }
  return out;
}

std::vector<std::pair<uint32_t, uint32_t>> gabriel(const std::vector<V3>& pts, double reach) {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  if (pts.size() < 2 || !(reach > 0) || !std::isfinite(reach)) return edges;
  std::unordered_map<Key, std::vector<uint32_t>, KeyHash> grid;
  for (uint32_t i = 0; i < pts.size(); ++i) grid[keyOf(pts[i], reach)].push_back(i);
  auto near = [&](V3 c, double r, auto&& fn) {
    const Key lo = keyOf(c - V3{r, r, r}, reach), hi = keyOf(c + V3{r, r, r}, reach);
    for (int64_t x = lo.x; x <= hi.x; ++x)
      for (int64_t y = lo.y; y <= hi.y; ++y)
        for (int64_t z = lo.z; z <= hi.z; ++z) {
          auto it = grid.find({x, y, z});
          if (it == grid.end()) continue;
          for (uint32_t k : it->second) fn(k);
        }
  };
  for (uint32_t i = 0; i < pts.size(); ++i) {
    near(pts[i], reach, [&](uint32_t j) {
      if (j <= i || norm(pts[j] - pts[i]) > reach) return;
      // The diametral ball of (i, j): centre m, radius r; the edge is Gabriel when no other
      // point lies strictly inside it.
      const V3 m = (pts[i] + pts[j]) * 0.5;
      const double r2 = dot(pts[j] - m, pts[j] - m) * (1 - 1e-12);
      bool empty = true;
      near(m, std::sqrt(r2), [&](uint32_t k) {
        if (empty && k != i && k != j && dot(pts[k] - m, pts[k] - m) < r2) empty = false;
      });
      if (empty) edges.emplace_back(i, j);
    });
  }
  return edges;
}

Lines keepLargest(const Lines& segs, const Box& box, size_t* removedPieces, size_t* removedStruts, double maxWork) {
  std::vector<uint32_t> piece;
  const std::vector<PieceInfo> info = framePieces(segs, box, 0, &piece, maxWork);
  size_t best = 0;
  for (size_t k = 1; k < info.size(); ++k)
    if (info[k].struts > info[best].struts) best = k;
  Lines out;
  out.reserve(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    if (piece[i] == best && !info.empty()) out.push_back(segs[i]);
  size_t rp = 0, rs = 0;
  for (size_t k = 0; k < info.size(); ++k)
    if (k != best) ++rp, rs += info[k].struts;
  if (removedPieces) *removedPieces = rp;
  if (removedStruts) *removedStruts = rs;
  return out;
}

}  // namespace gk
