// mesh_ops.cpp: whole-mesh transforms (translate, scale, flip, merge) and weld.
// weld's exact path is a flat open-addressing hash on the coordinate bits, prefetched, O(V).
#include "mesh_ops.h"

#include "hash.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

namespace gk {

Mesh translate(Mesh m, V3 d) {
  for (auto& p : m.V) p = p + d;
  return m;
}

Mesh scale(Mesh m, double s) { return scale(std::move(m), V3(s, s, s)); }

Mesh scale(Mesh m, V3 s) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(s[i]) || s[i] == 0)
      throw GeomError("scale: factors must be finite and non-zero, got " + std::to_string(s[i]));
  for (auto& p : m.V) p = V3(p.x * s.x, p.y * s.y, p.z * s.z);
  if (s.x * s.y * s.z < 0) m = flip(std::move(m));
  return m;
}

Mesh flip(Mesh m) {
  for (auto& f : m.F) std::swap(f[1], f[2]);
  return m;
}

Mesh merge(const std::vector<const Mesh*>& parts) {
  size_t nv = 0, nf = 0;
  for (const Mesh* p : parts)
    if (p) nv += p->V.size(), nf += p->F.size();
  if (nv > std::numeric_limits<uint32_t>::max())
    throw GeomError("merge: the result would have " + std::to_string(nv) + " vertices, more than 2^32-1");
  Mesh out;
  out.V.reserve(nv);
  out.F.reserve(nf);
  for (const Mesh* p : parts) {
    if (!p) continue;
    const uint32_t base = static_cast<uint32_t>(out.V.size());
    out.V.insert(out.V.end(), p->V.begin(), p->V.end());
    for (const auto& f : p->F) out.F.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  return out;
}

Mesh merge(const Mesh& a, const Mesh& b) { return merge(std::vector<const Mesh*>{&a, &b}); }

bool indicesValid(const Mesh& m) {
  const size_t n = m.V.size();
  for (const auto& f : m.F)
    if (f[0] >= n || f[1] >= n || f[2] >= n) return false;
  return true;
}

namespace {

inline uint64_t bitsOf(double d) { return std::bit_cast<uint64_t>(d + 0.0); }  // -0 -> +0

inline uint64_t hashPoint(const V3& p) { return hashWords(bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)); }

inline bool samePoint(const V3& a, const V3& b) {
  return bitsOf(a.x) == bitsOf(b.x) && bitsOf(a.y) == bitsOf(b.y) && bitsOf(a.z) == bitsOf(b.z);
}

// rep[i] = the first vertex with exactly i's coordinates.
std::vector<uint32_t> exactRepresentatives(const std::vector<V3>& V) {
  const size_t n = V.size();
  std::vector<uint32_t> rep(n);
  size_t cap = 16;
  while (cap < n + n / 2) cap <<= 1;
  const uint64_t mask = cap - 1;
  constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> table(cap, kEmpty);
  std::vector<uint32_t> slot(n);
  for (size_t i = 0; i < n; ++i) slot[i] = static_cast<uint32_t>(hashPoint(V[i]) & mask);
  constexpr size_t kAhead = 16;
  for (size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) __builtin_prefetch(&table[slot[i + kAhead]]);
    uint64_t s = slot[i];
    for (;;) {
      const uint32_t t = table[s];
      if (t == kEmpty) {
        table[s] = static_cast<uint32_t>(i);
        rep[i] = static_cast<uint32_t>(i);
        break;
      }
      if (samePoint(V[t], V[i])) {
        rep[i] = t;
        break;
      }
      s = (s + 1) & mask;
    }
  }
  return rep;
}

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(hashWords(uint64_t(k.x), uint64_t(k.y), uint64_t(k.z)));
  }
};

// rep[i] = the nearest earlier representative within tol, or i itself (a new representative).
std::vector<uint32_t> toleranceRepresentatives(const std::vector<V3>& V, double tol) {
  const size_t n = V.size();
  std::vector<uint32_t> rep(n);
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> next(n, kNone);  // linked list of representatives per cell
  std::unordered_map<CellKey, uint32_t, CellHash> head;
  head.reserve(n);
  const double inv = 1.0 / tol, tol2 = tol * tol;
  auto cellOf = [&](const V3& p) {
    return CellKey{static_cast<int64_t>(std::floor(p.x * inv)), static_cast<int64_t>(std::floor(p.y * inv)),
                   static_cast<int64_t>(std::floor(p.z * inv))};
  };
  for (size_t i = 0; i < n; ++i) {
    const V3 p = V[i];
    const CellKey c = cellOf(p);
    uint32_t best = kNone;
    double bestD = tol2;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = head.find(CellKey{c.x + dx, c.y + dy, c.z + dz});
          if (it == head.end()) continue;
          for (uint32_t r = it->second; r != kNone; r = next[r]) {
            const V3 d = V[r] - p;
            const double d2 = dot(d, d);
            if (d2 <= bestD && (best == kNone || d2 < bestD || r < best)) {
              best = r;
              bestD = d2;
            }
          }
        }
    if (best != kNone) {
      rep[i] = best;
      continue;
    }
    rep[i] = static_cast<uint32_t>(i);
    auto [it, inserted] = head.try_emplace(c, static_cast<uint32_t>(i));
    if (!inserted) {
      next[i] = it->second;
      it->second = static_cast<uint32_t>(i);
    }
  }
  return rep;
}

}  // namespace

Mesh weld(Mesh m, double tolerance, WeldStats* stats) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) throw GeomError("weld: tolerance must be finite and >= 0");
  if (m.V.size() > std::numeric_limits<uint32_t>::max() - 1)
    throw GeomError("weld: too many vertices (" + std::to_string(m.V.size()) + ")");
  if (!indicesValid(m)) throw GeomError("weld: a triangle refers to a vertex that does not exist");
  const size_t n = m.V.size();

  double maxAbs = 0;
  for (const auto& p : m.V) maxAbs = std::max({maxAbs, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  const bool exact = tolerance == 0 || !std::isfinite(maxAbs) || maxAbs / tolerance > 1e15;
  std::vector<uint32_t> rep = exact ? exactRepresentatives(m.V) : toleranceRepresentatives(m.V, tolerance);

  WeldStats st;
  for (size_t i = 0; i < n; ++i) st.merged += rep[i] != i;

  // Remap triangles, drop those with a repeated corner, mark used representatives.
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> newIndex(n, kUnused);
  size_t kept = 0;
  for (size_t t = 0; t < m.F.size(); ++t) {
    auto f = m.F[t];
    for (auto& i : f) i = rep[i];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++st.degenerate;
      continue;
    }
    for (auto i : f) newIndex[i] = 0;
    m.F[kept++] = f;
  }
  m.F.resize(kept);

  // Compact the vertices in their original order.
  uint32_t next = 0;
  for (size_t i = 0; i < n; ++i) {
    if (newIndex[i] == kUnused) {
      if (rep[i] == i) ++st.unreferenced;
      continue;
    }
    newIndex[i] = next;
    m.V[next++] = m.V[i];
  }
  m.V.resize(next);
  m.V.shrink_to_fit();
  for (auto& f : m.F)
    for (auto& i : f) i = newIndex[i];
  if (stats) *stats = st;
  return m;
}

}  // namespace gk
