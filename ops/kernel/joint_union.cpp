// joint_union.cpp: the union of convex pieces by marching tetrahedra with vertices on the exact
// surface, cut open at discs (see joint_union.h).
#include "joint_union.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gk {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

double pieceValue(const ConvexPiece& p, V3 q) {
  double f = -1e300;
  for (const auto& pl : p.planes) f = std::max(f, pl[0] * q.x + pl[1] * q.y + pl[2] * q.z - pl[3]);
  return f;
}

}  // namespace

double unionField(const std::vector<ConvexPiece>& pieces, V3 p) {
  double f = 1e30;
  for (const ConvexPiece& c : pieces) f = std::min(f, pieceValue(c, p));
  return f;
}

bool unionOfPieces(const std::vector<ConvexPiece>& pieces, const std::vector<UnionCut>& cuts, double h, double maxCells,
                   Mesh& out, UnionResult& res) {
  if (pieces.empty() || !(h > 0)) return false;
  Box bb;
  for (const ConvexPiece& p : pieces) bb.add(p.box.min), bb.add(p.box.max);
  // The origin off the pieces' box by generic fractions of a step: a box corner lies on a
  // piece, and grid points on the surface give vertices a hair apart (degenerate triangles).
  const V3 o = bb.min - V3{2.3183 * h, 2.2718 * h, 2.1414 * h};
  const V3 ext = bb.size();
  const int64_t nx = int64_t(std::ceil(ext.x / h)) + 5, ny = int64_t(std::ceil(ext.y / h)) + 5,
                nz = int64_t(std::ceil(ext.z / h)) + 5;
  if (double(nx) * double(ny) * double(nz) > maxCells) return false;
  res.cells = size_t(nx * ny * nz);
  auto gi = [&](int64_t i, int64_t j, int64_t k) { return uint64_t(i + nx * (j + ny * k)); };
  std::vector<double> F(size_t(nx * ny * nz), 1e30);
  for (const ConvexPiece& p : pieces) {
    const int64_t i0 = std::max<int64_t>(0, int64_t(std::floor((p.box.min.x - o.x) / h)) - 1),
                  i1 = std::min<int64_t>(nx - 1, int64_t(std::ceil((p.box.max.x - o.x) / h)) + 1),
                  j0 = std::max<int64_t>(0, int64_t(std::floor((p.box.min.y - o.y) / h)) - 1),
                  j1 = std::min<int64_t>(ny - 1, int64_t(std::ceil((p.box.max.y - o.y) / h)) + 1),
                  k0 = std::max<int64_t>(0, int64_t(std::floor((p.box.min.z - o.z) / h)) - 1),
                  k1 = std::min<int64_t>(nz - 1, int64_t(std::ceil((p.box.max.z - o.z) / h)) + 1);
    for (int64_t k = k0; k <= k1; ++k)
      for (int64_t j = j0; j <= j1; ++j)
        for (int64_t i = i0; i <= i1; ++i) {
          double& dst = F[gi(i, j, k)];
          dst = std::min(dst, pieceValue(p, o + V3{double(i), double(j), double(k)} * h));
        }
  }
  // No grid value exactly 0: then every surface vertex lies inside a grid edge and the zero set
  // of the interpolant is a 2-manifold.
  const double eps = 1e-7 * h;
  for (double& f : F)
    if (std::fabs(f) < eps) f = f < 0 ? -eps : eps;
  // --- marching tetrahedra: every edge of the six tetrahedra goes from a corner to one whose
  // offset bits are a superset, so neighbouring cubes share edges (and vertices).
  Mesh m;
  std::unordered_map<uint64_t, uint32_t> edgeVert;
  edgeVert.reserve(1 << 12);
  auto corner = [&](uint64_t g0, int c) {
    return g0 + uint64_t((c & 1) + nx * (((c >> 1) & 1) + ny * ((c >> 2) & 1)));
  };
  auto pos = [&](uint64_t g) {
    const int64_t i = int64_t(g % uint64_t(nx)), j = int64_t((g / uint64_t(nx)) % uint64_t(ny)),
                  k = int64_t(g / uint64_t(nx * ny));
    return o + V3{double(i), double(j), double(k)} * h;
  };
  // The vertex on edge a-b: where the edge leaves the union, going from its inside end: each
  // piece meets the edge in one interval (clipped against its planes); the vertex is the end of
  // the run of overlapping intervals that starts at the inside end. Exact, and strictly inside
  // the edge.
  std::vector<std::pair<double, double>> iv;
  auto root = [&](uint64_t a, uint64_t b) {
    V3 pa = pos(a), pb = pos(b);
    const bool flip = !(F[a] < 0);
    if (flip) std::swap(pa, pb);
    Box eb;
    eb.add(pa), eb.add(pb);
    iv.clear();
    const V3 d = pb - pa;
    for (const ConvexPiece& p : pieces) {
      if (p.box.min.x > eb.max.x || p.box.max.x < eb.min.x || p.box.min.y > eb.max.y || p.box.max.y < eb.min.y ||
          p.box.min.z > eb.max.z || p.box.max.z < eb.min.z)
        continue;
      double t0 = 0, t1 = 1;
      for (const auto& pl : p.planes) {
        const double num = pl[3] - (pl[0] * pa.x + pl[1] * pa.y + pl[2] * pa.z);
        const double den = pl[0] * d.x + pl[1] * d.y + pl[2] * d.z;
        if (den == 0) {
          if (num < 0) t1 = -1;
        } else if (den > 0) {
          t1 = std::min(t1, num / den);
        } else {
          t0 = std::max(t0, num / den);
        }
        if (t0 >= t1) break;
      }
      if (t0 < t1) iv.push_back({t0, t1});
    }
    double t = 0;
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& [lo, hi] : iv)
        if (lo <= t && hi > t) t = hi, grew = true;
    }
    t = std::clamp(t, 1e-6, 1 - 1e-6);
    return pa + d * t;
  };
  auto vert = [&](uint64_t g0, int ca, int cb) {  // ca's bits are a subset of cb's
    const uint64_t a = corner(g0, ca), b = corner(g0, cb);
    const uint64_t key = a * 8 + uint64_t(ca ^ cb);
    auto [it, fresh] = edgeVert.try_emplace(key, uint32_t(m.V.size()));
    if (fresh) m.V.push_back(root(a, b));
    return it->second;
  };
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, V3 ref) {
    if (dot(cross(m.V[b] - m.V[a], m.V[c] - m.V[a]), ref) < 0) std::swap(b, c);
    m.F.push_back({a, b, c});
  };
  for (int64_t k = 0; k + 1 < nz; ++k)
    for (int64_t j = 0; j + 1 < ny; ++j)
      for (int64_t i = 0; i + 1 < nx; ++i) {
        const uint64_t g0 = gi(i, j, k);
        int in = 0;
        for (int c = 0; c < 8; ++c) in += F[corner(g0, c)] < 0;
        if (in == 0 || in == 8) continue;
        for (const auto& p : perm) {
          const int tv[4] = {0, 1 << p[0], (1 << p[0]) | (1 << p[1]), 7};
          bool inside[4];
          int ni = 0;
          V3 cin{0, 0, 0}, cout{0, 0, 0};
          for (int q = 0; q < 4; ++q) {
            inside[q] = F[corner(g0, tv[q])] < 0;
            ni += inside[q];
            (inside[q] ? cin : cout) = (inside[q] ? cin : cout) + pos(corner(g0, tv[q]));
          }
          if (ni == 0 || ni == 4) continue;
          const V3 ref = cout / double(4 - ni) - cin / double(ni);
          auto V = [&](int q, int r) { return q < r ? vert(g0, tv[q], tv[r]) : vert(g0, tv[r], tv[q]); };
          if (ni == 1 || ni == 3) {
            int odd = 0;
            for (int q = 0; q < 4; ++q)
              if (inside[q] == (ni == 1)) odd = q;
            int others[3], w = 0;
            for (int q = 0; q < 4; ++q)
              if (q != odd) others[w++] = q;
            emit(V(odd, others[0]), V(odd, others[1]), V(odd, others[2]), ref);
          } else {
            int ins[2], outs[2], a = 0, b = 0;
            for (int q = 0; q < 4; ++q) (inside[q] ? ins[a++] : outs[b++]) = q;
            const uint32_t e0 = V(ins[0], outs[0]), e1 = V(ins[0], outs[1]), e2 = V(ins[1], outs[1]),
                           e3 = V(ins[1], outs[0]);
            emit(e0, e1, e2, ref);
            emit(e0, e2, e3, ref);
          }
        }
      }
  // --- cuts: drop what lies beyond each cut's plane within its radius, splitting the triangles
  // that cross the plane (a new vertex per crossed edge, shared by both its triangles).
  std::vector<int> cutOf(m.V.size(), -1);
  for (size_t c = 0; c < cuts.size(); ++c) {
    const UnionCut& C = cuts[c];
    const size_t nv = m.V.size();
    std::vector<double> ax(nv);
    std::vector<uint8_t> beyond(nv);
    for (size_t v = 0; v < nv; ++v) {
      const V3 q = m.V[v] - C.c;
      double a = dot(q, C.d);
      const double rad = norm(q - C.d * a);
      if (std::fabs(a) < 1e-9 * h) a = -1e-9 * h;  // on the plane: kept
      ax[v] = a;
      beyond[v] = a > 0 && rad < C.R;
    }
    std::unordered_map<uint64_t, uint32_t> split;
    bool bad = false;
    auto cutVert = [&](uint32_t a, uint32_t b) {  // a kept, b beyond
      auto [it, fresh] = split.try_emplace(uint64_t(std::min(a, b)) << 32 | std::max(a, b), uint32_t(m.V.size()));
      if (fresh) {
        if (!(ax[a] < 0)) bad = true;
        const double t = ax[a] / (ax[a] - ax[b]);
        m.V.push_back(m.V[a] + (m.V[b] - m.V[a]) * t);
        cutOf.push_back(int(c));
      }
      return it->second;
    };
    std::vector<std::array<uint32_t, 3>> nf;
    nf.reserve(m.F.size());
    for (const auto& t : m.F) {
      const int nb = beyond[t[0]] + beyond[t[1]] + beyond[t[2]];
      if (nb == 0) {
        nf.push_back(t);
      } else if (nb == 1) {
        int r = 0;
        while (!beyond[t[r]]) ++r;
        const uint32_t B = t[r], K1 = t[(r + 1) % 3], K2 = t[(r + 2) % 3];
        const uint32_t p = cutVert(K1, B), q = cutVert(K2, B);
        nf.push_back({K1, K2, q});
        nf.push_back({K1, q, p});
      } else if (nb == 2) {
        int r = 0;
        while (beyond[t[r]]) ++r;
        const uint32_t K = t[r], B1 = t[(r + 1) % 3], B2 = t[(r + 2) % 3];
        nf.push_back({K, cutVert(K, B1), cutVert(K, B2)});
      }
    }
    if (bad) return false;
    m.F.swap(nf);
  }
  // --- the boundary: one simple loop a cut, made of that cut's vertices only
  std::unordered_map<uint64_t, uint32_t> next;  // boundary half-edge a -> b, keyed by a
  {
    std::unordered_map<uint64_t, uint8_t> edges;
    edges.reserve(m.F.size() * 3);
    for (const auto& t : m.F)
      for (int e = 0; e < 3; ++e)
        if (!edges.try_emplace(uint64_t(t[e]) << 32 | t[(e + 1) % 3], 1).second) return false;
    for (const auto& t : m.F)
      for (int e = 0; e < 3; ++e) {
        const uint32_t a = t[e], b = t[(e + 1) % 3];
        if (edges.count(uint64_t(b) << 32 | a)) continue;
        if (cutOf[a] < 0 || cutOf[a] != cutOf[b]) return false;
        if (!next.try_emplace(a, b).second) return false;
      }
  }
  std::vector<std::vector<uint32_t>> lp(cuts.size());
  for (const auto& [a0, b0] : next) {
    std::vector<uint32_t>& L = lp[size_t(cutOf[a0])];
    if (!L.empty()) continue;
    uint32_t a = uint32_t(a0);
    do {
      L.push_back(a);
      auto it = next.find(a);
      if (it == next.end() || L.size() > next.size()) return false;
      a = it->second;
    } while (a != a0);
  }
  size_t onLoops = 0;
  for (const auto& L : lp) {
    if (L.size() < 3) return false;
    onLoops += L.size();
  }
  if (onLoops != next.size()) return false;  // a cut with two loops
  // --- islands: the grid can sample a thin sliver of the union apart from the rest (a closed
  // shell of a few triangles); only the shells that carry a cut (or, with no cuts, the
  // largest) are kept.
  {
    std::vector<uint32_t> up(m.V.size());
    for (uint32_t v = 0; v < up.size(); ++v) up[v] = v;
    auto findv = [&](uint32_t x) {
      while (up[x] != x) x = up[x] = up[up[x]];
      return x;
    };
    for (const auto& t : m.F) {
      up[findv(t[1])] = findv(t[0]);
      up[findv(t[2])] = findv(t[0]);
    }
    std::vector<uint8_t> keep(m.V.size(), 0);
    if (cuts.empty()) {
      std::vector<uint32_t> count(m.V.size(), 0);
      uint32_t best = kNone;
      for (const auto& t : m.F) {
        const uint32_t r = findv(t[0]);
        if (best == kNone || ++count[r] > count[best]) best = r;
      }
      if (best != kNone) keep[best] = 1;
    } else {
      for (const auto& L : lp) keep[findv(L[0])] = 1;
    }
    std::vector<std::array<uint32_t, 3>> kf;
    kf.reserve(m.F.size());
    for (const auto& t : m.F)
      if (keep[findv(t[0])]) kf.push_back(t);
    m.F.swap(kf);
  }
  // --- append, without the vertices no triangle uses any more
  std::vector<uint32_t> remap(m.V.size(), kNone);
  const uint32_t base = uint32_t(out.V.size());
  uint32_t used = 0;
  for (const auto& t : m.F)
    for (uint32_t v : t)
      if (remap[v] == kNone) remap[v] = base + used++;
  out.V.resize(base + used);
  for (size_t v = 0; v < m.V.size(); ++v)
    if (remap[v] != kNone) out.V[remap[v]] = m.V[v];
  for (const auto& t : m.F) out.F.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  res.loops.assign(cuts.size(), {});
  for (size_t c = 0; c < cuts.size(); ++c)
    for (uint32_t v : lp[c]) res.loops[c].push_back(remap[v]);
  return true;
}

}  // namespace gk
