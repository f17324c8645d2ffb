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
  // 4 float32 steps at the box's largest coordinate: vertices kept that far from their edge's
  // ends stay apart in a float32 STL wherever the scan lies (a scan 1.6 m from the origin has
  // steps of 1.2e-4 mm, more than 2e-4 of a 0.19 mm grid step).
  const double far = std::max({std::fabs(bb.min.x), std::fabs(bb.min.y), std::fabs(bb.min.z), std::fabs(bb.max.x),
                               std::fabs(bb.max.y), std::fabs(bb.max.z), 1.0});
  const double apart = 4 * std::ldexp(1.0, std::ilogb(far) - 23);
  const int64_t nx = int64_t(std::ceil(ext.x / h)) + 5, ny = int64_t(std::ceil(ext.y / h)) + 5,
                nz = int64_t(std::ceil(ext.z / h)) + 5;
  // The grid is walked in blocks of kBlock cubes a side, each with the pieces whose box meets
  // it: only blocks some piece reaches are evaluated, so time and memory follow the pieces, not
  // the box around them (a lattice's box is mostly empty between its struts).
  constexpr int64_t kBlock = 16, kPts = kBlock + 1;
  const int64_t bx = (nx - 2) / kBlock + 1, by = (ny - 2) / kBlock + 1, bz = (nz - 2) / kBlock + 1;
  struct Range {
    int64_t lo[3], hi[3];
  };
  std::vector<Range> pr(pieces.size());
  std::unordered_map<uint64_t, std::vector<uint32_t>> blocks;
  const int64_t n3[3] = {nx, ny, nz}, b3[3] = {bx, by, bz};
  for (size_t q = 0; q < pieces.size(); ++q) {
    const ConvexPiece& p = pieces[q];
    Range& r = pr[q];
    for (int k = 0; k < 3; ++k) {
      r.lo[k] = std::max<int64_t>(0, int64_t(std::floor((p.box.min[k] - o[k]) / h)) - 1);
      r.hi[k] = std::min<int64_t>(n3[k] - 1, int64_t(std::ceil((p.box.max[k] - o[k]) / h)) + 1);
    }
    int64_t c0[3], c1[3];
    for (int k = 0; k < 3; ++k)
      c0[k] = std::max<int64_t>(0, (r.lo[k] - 1) / kBlock), c1[k] = std::min<int64_t>(b3[k] - 1, r.hi[k] / kBlock);
    for (int64_t z = c0[2]; z <= c1[2]; ++z)
      for (int64_t y = c0[1]; y <= c1[1]; ++y)
        for (int64_t x = c0[0]; x <= c1[0]; ++x) blocks[uint64_t(x + bx * (y + by * z))].push_back(uint32_t(q));
  }
  if (double(blocks.size()) * double(kPts * kPts * kPts) > maxCells) return false;
  // Each cut's cylinder in the blocks its box meets (it only takes away, so it makes no block).
  std::unordered_map<uint64_t, std::vector<uint32_t>> blockCuts;
  for (size_t c = 0; c < cuts.size(); ++c) {
    const UnionCut& C = cuts[c];
    int64_t c0[3], c1[3];
    for (int k = 0; k < 3; ++k) {
      const double e = C.R * std::sqrt(std::max(0.0, 1 - C.d[k] * C.d[k])) + h;
      const double lo = std::min(C.c[k], C.c[k] + C.d[k] * C.len) - e,
                   hi = std::max(C.c[k], C.c[k] + C.d[k] * C.len) + e;
      c0[k] = std::max<int64_t>(0, (int64_t(std::floor((lo - o[k]) / h)) - 1) / kBlock);
      c1[k] = std::min<int64_t>(b3[k] - 1, std::max<int64_t>(0, int64_t(std::ceil((hi - o[k]) / h)) + 1) / kBlock);
    }
    for (int64_t z = c0[2]; z <= c1[2]; ++z)
      for (int64_t y = c0[1]; y <= c1[1]; ++y)
        for (int64_t x = c0[0]; x <= c1[0]; ++x) {
          const uint64_t key = uint64_t(x + bx * (y + by * z));
          if (blocks.count(key)) blockCuts[key].push_back(uint32_t(c));
        }
  }
  const std::vector<uint32_t> noCuts;
  const std::vector<uint32_t>* hereCuts = &noCuts;
  // Where segment pa + D t (t in [0, 1]) lies in cut C's cylinder: (lo, hi), empty when lo >= hi.
  auto cutSpan = [&](const UnionCut& C, V3 pa, V3 D, double& lo, double& hi) {
    const V3 w = pa - C.c;
    const double a0 = dot(w, C.d), ad = dot(D, C.d);
    const V3 q0 = w - C.d * a0, qd = D - C.d * ad;
    lo = 0, hi = 1;
    if (ad == 0) {
      if (!(a0 > 0 && a0 < C.len)) hi = -1;
    } else {
      double u0 = -a0 / ad, u1 = (C.len - a0) / ad;
      if (u0 > u1) std::swap(u0, u1);
      lo = std::max(lo, u0), hi = std::min(hi, u1);
    }
    if (lo >= hi) return;
    const double A = dot(qd, qd), B = 2 * dot(q0, qd), Cc = dot(q0, q0) - C.R * C.R;
    if (A <= 0) {
      if (!(Cc < 0)) hi = -1;
      return;
    }
    const double disc = B * B - 4 * A * Cc;
    if (!(disc > 0)) {
      hi = -1;
      return;
    }
    const double sq = std::sqrt(disc);
    lo = std::max(lo, (-B - sq) / (2 * A)), hi = std::min(hi, (-B + sq) / (2 * A));
  };
  auto inCut = [&](V3 p) {
    for (uint32_t c : *hereCuts) {
      const UnionCut& C = cuts[c];
      const V3 w = p - C.c;
      const double a = dot(w, C.d);
      if (!(a > 0 && a < C.len)) continue;
      const V3 q = w - C.d * a;
      if (dot(q, q) < C.R * C.R) return true;
    }
    return false;
  };
  int lastCut = -1;        // the cut whose cylinder root()'s last vertex lies on, or -1
  std::vector<int> cutOf;  // per vertex
  res.cells = blocks.size() * size_t(kPts * kPts * kPts);
  std::vector<uint64_t> order;
  order.reserve(blocks.size());
  for (const auto& kv : blocks) order.push_back(kv.first);
  std::sort(order.begin(), order.end());
  auto gi = [&](int64_t i, int64_t j, int64_t k) { return uint64_t(i + nx * (j + ny * k)); };
  std::vector<double> F(size_t(kPts * kPts * kPts));
  const double eps = 1e-7 * h;
  Mesh m;
  std::unordered_map<uint64_t, uint32_t> edgeVert;
  edgeVert.reserve(1 << 12);
  std::vector<std::pair<double, double>> iv;
  const std::vector<uint32_t>* here = nullptr;
  int64_t B0[3] = {0, 0, 0};
  auto local = [&](int64_t i, int64_t j, int64_t k) {
    return size_t((i - B0[0]) + kPts * ((j - B0[1]) + kPts * (k - B0[2])));
  };
  // The vertex on edge a-b: where the edge leaves the union, going from its inside end: each
  // piece meets the edge in one interval (clipped against its planes); the vertex is the end of
  // the run of overlapping intervals that starts at the inside end. Exact, and strictly inside
  // the edge. (The block's pieces hold every piece whose box meets the edge.)
  auto root = [&](V3 pa, V3 pb, bool aInside) {
    if (!aInside) std::swap(pa, pb);
    Box eb;
    eb.add(pa), eb.add(pb);
    iv.clear();
    const V3 d = pb - pa;
    for (uint32_t q : *here) {
      const ConvexPiece& p = pieces[q];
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
    // The solid leaves the edge earlier where the edge enters a cut's cylinder.
    lastCut = -1;
    for (uint32_t c : *hereCuts) {
      double lo, hi;
      cutSpan(cuts[c], pa, d, lo, hi);
      if (lo < hi && hi > 0 && lo < t) t = std::max(lo, 0.0), lastCut = int(c);
    }
    // Kept 2e-4 of a step, and apart, from the edge's ends: vertices near a grid point on the
    // surface stay apart in a float32 STL (1e-6 of a step, 2e-7 mm at 0.19 mm steps, collapsed
    // there into degenerate facets); the vertex moves along its own edge only, so the mesh stays
    // embedded.
    const double keep = std::min(std::max(2e-4, apart / norm(d)), 0.05);
    t = std::clamp(t, keep, 1 - keep);
    return pa + d * t;
  };
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, V3 ref) {
    if (dot(cross(m.V[b] - m.V[a], m.V[c] - m.V[a]), ref) < 0) std::swap(b, c);
    m.F.push_back({a, b, c});
  };
  for (uint64_t key : order) {
    here = &blocks[key];
    {
      auto it = blockCuts.find(key);
      hereCuts = it == blockCuts.end() ? &noCuts : &it->second;
    }
    const int64_t bi = int64_t(key % uint64_t(bx)), bj = int64_t((key / uint64_t(bx)) % uint64_t(by)),
                  bk = int64_t(key / uint64_t(bx * by));
    B0[0] = bi * kBlock, B0[1] = bj * kBlock, B0[2] = bk * kBlock;
    int64_t E[3];  // the block's last grid point, inclusive
    for (int k = 0; k < 3; ++k) E[k] = std::min(B0[k] + kBlock, n3[k] - 1);
    std::fill(F.begin(), F.end(), 1e30);
    for (uint32_t q : *here) {
      const Range& r = pr[q];
      for (int64_t k = std::max(r.lo[2], B0[2]); k <= std::min(r.hi[2], E[2]); ++k)
        for (int64_t j = std::max(r.lo[1], B0[1]); j <= std::min(r.hi[1], E[1]); ++j)
          for (int64_t i = std::max(r.lo[0], B0[0]); i <= std::min(r.hi[0], E[0]); ++i) {
            double& dst = F[local(i, j, k)];
            dst = std::min(dst, pieceValue(pieces[q], o + V3{double(i), double(j), double(k)} * h));
          }
    }
    // Points in a cut's cylinder are outside.
    if (!hereCuts->empty())
      for (int64_t k = B0[2]; k <= E[2]; ++k)
        for (int64_t j = B0[1]; j <= E[1]; ++j)
          for (int64_t i = B0[0]; i <= E[0]; ++i) {
            double& f = F[local(i, j, k)];
            if (f < 0 && inCut(o + V3{double(i), double(j), double(k)} * h)) f = 1;
          }
    // No grid value exactly 0: then every surface vertex lies inside a grid edge and the zero
    // set of the interpolant is a 2-manifold.
    for (double& f : F)
      if (std::fabs(f) < eps) f = f < 0 ? -eps : eps;
    // --- marching tetrahedra: every edge of the six tetrahedra goes from a corner to one whose
    // offset bits are a superset, so neighbouring cubes (and blocks) share edges and vertices.
    for (int64_t k = B0[2]; k < E[2]; ++k)
      for (int64_t j = B0[1]; j < E[1]; ++j)
        for (int64_t i = B0[0]; i < E[0]; ++i) {
          auto cf = [&](int c) { return F[local(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))]; };
          auto cpos = [&](int c) {
            return o + V3{double(i + (c & 1)), double(j + ((c >> 1) & 1)), double(k + ((c >> 2) & 1))} * h;
          };
          int in = 0;
          for (int c = 0; c < 8; ++c) in += cf(c) < 0;
          if (in == 0 || in == 8) continue;
          const uint64_t g0 = gi(i, j, k);
          auto vert = [&](int ca, int cb) {  // ca's bits are a subset of cb's
            const uint64_t a = g0 + uint64_t((ca & 1) + nx * (((ca >> 1) & 1) + ny * ((ca >> 2) & 1)));
            const uint64_t key2 = a * 8 + uint64_t(ca ^ cb);
            auto [it, fresh] = edgeVert.try_emplace(key2, uint32_t(m.V.size()));
            if (fresh) m.V.push_back(root(cpos(ca), cpos(cb), cf(ca) < 0)), cutOf.push_back(lastCut);
            return it->second;
          };
          for (const auto& p : perm) {
            const int tv[4] = {0, 1 << p[0], (1 << p[0]) | (1 << p[1]), 7};
            bool inside[4];
            int ni = 0;
            V3 cin{0, 0, 0}, cout{0, 0, 0};
            for (int q = 0; q < 4; ++q) {
              inside[q] = cf(tv[q]) < 0;
              ni += inside[q];
              (inside[q] ? cin : cout) = (inside[q] ? cin : cout) + cpos(tv[q]);
            }
            if (ni == 0 || ni == 4) continue;
            const V3 ref = cout / double(4 - ni) - cin / double(ni);
            auto V = [&](int q, int r) { return q < r ? vert(tv[q], tv[r]) : vert(tv[r], tv[q]); };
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
  }
  // --- cuts: each cut's face (the triangles whose corners all lie on its cylinder) removed,
  // which leaves one loop a cut on its plane, clockwise about its d.
  {
    std::vector<std::array<uint32_t, 3>> kept;
    kept.reserve(m.F.size());
    for (const auto& t : m.F) {
      const int c = cutOf[t[0]];
      if (c < 0 || c != cutOf[t[1]] || c != cutOf[t[2]]) kept.push_back(t);
    }
    m.F.swap(kept);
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
        if (!next.try_emplace(a, b).second) return false;  // the loop touches itself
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

// Ear clipping of the polygon outer (counter-clockwise) with the hole (clockwise) inside it,
// joined by a bridge from the hole's vertex farthest from the origin to the nearest outer vertex
// it sees. Corners are numbered outer first, then the hole.
bool triangulateAnnulus(const std::vector<std::array<double, 2>>& outer, const std::vector<std::array<double, 2>>& hole,
                        std::vector<std::array<uint32_t, 3>>& tris) {
  const size_t n = outer.size(), m = hole.size();
  if (n < 3 || m < 3) return false;
  std::vector<std::array<double, 2>> P(outer);
  P.insert(P.end(), hole.begin(), hole.end());
  auto cross = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (P[b][0] - P[a][0]) * (P[c][1] - P[a][1]) - (P[b][1] - P[a][1]) * (P[c][0] - P[a][0]);
  };
  // Counter-clockwise and not a sliver (mesh_check's zero area within rounding, with margin).
  auto fat = [&](uint32_t a, uint32_t b, uint32_t c) {
    auto d2 = [&](uint32_t p, uint32_t q) {
      return (P[p][0] - P[q][0]) * (P[p][0] - P[q][0]) + (P[p][1] - P[q][1]) * (P[p][1] - P[q][1]);
    };
    return cross(a, b, c) > 1e-9 * std::max({d2(a, b), d2(b, c), d2(c, a)});
  };
  // Proper crossing of segments a-b and c-d (sharing no corner).
  auto crosses = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    if (a == c || a == d || b == c || b == d) return false;
    const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
    return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0);
  };
  size_t hi = 0;
  for (size_t i = 1; i < m; ++i)
    if (std::hypot(hole[i][0], hole[i][1]) > std::hypot(hole[hi][0], hole[hi][1])) hi = i;
  const uint32_t h0 = uint32_t(n + hi);
  std::vector<uint32_t> byDist(n);
  for (uint32_t j = 0; j < n; ++j) byDist[j] = j;
  std::sort(byDist.begin(), byDist.end(), [&](uint32_t a, uint32_t b) {
    return std::hypot(P[a][0] - P[h0][0], P[a][1] - P[h0][1]) < std::hypot(P[b][0] - P[h0][0], P[b][1] - P[h0][1]);
  });
  uint32_t o0 = kNone;
  for (uint32_t j : byDist) {
    bool seen = true;
    for (uint32_t k = 0; k < n && seen; ++k) seen = !crosses(h0, j, k, uint32_t((k + 1) % n));
    for (uint32_t k = 0; k < m && seen; ++k) seen = !crosses(h0, j, uint32_t(n + k), uint32_t(n + (k + 1) % m));
    if (seen) {
      o0 = j;
      break;
    }
  }
  if (o0 == kNone) return false;
  std::vector<uint32_t> poly;
  for (uint32_t j = 0; j <= o0; ++j) poly.push_back(j);
  for (size_t k = 0; k <= m; ++k) poly.push_back(uint32_t(n + (hi + k) % m));
  for (uint32_t j = o0; j < n; ++j) poly.push_back(j);
  tris.clear();
  while (poly.size() > 3) {
    const size_t N = poly.size();
    bool cut = false;
    for (size_t i = 0; i < N && !cut; ++i) {
      const uint32_t a = poly[(i + N - 1) % N], b = poly[i], c = poly[(i + 1) % N];
      if (!fat(a, b, c)) continue;
      bool empty = true;
      for (size_t k = 0; k < N && empty; ++k) {
        const uint32_t q = poly[k];
        if (q == a || q == b || q == c) continue;
        empty = !(cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0);
      }
      if (!empty) continue;
      tris.push_back({a, b, c});
      poly.erase(poly.begin() + std::ptrdiff_t(i));
      cut = true;
    }
    if (!cut) return false;
  }
  if (!fat(poly[0], poly[1], poly[2])) return false;
  tris.push_back({poly[0], poly[1], poly[2]});
  return tris.size() == n + m;
}

}  // namespace gk
