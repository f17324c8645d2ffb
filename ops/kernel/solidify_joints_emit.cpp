// solidify_joints_emit.cpp: the exact joints' run (SolidifyJoints::exact): offsets and clusters
// (solidify_joints.cpp), then each cluster's exact union with its rings open, caps, sleeves.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "solidify_impl.h"

namespace gk::solidify_detail {

namespace {

// Closed shells of m holding no loop vertex and enclosing negative volume: cavities of the
// union (the union is cut open at its rings, so it leaves them; filled here: dropped).
void dropCavities(Mesh& m, const std::vector<std::vector<uint32_t>>& loops) {
  std::vector<uint32_t> comp(m.V.size());
  std::iota(comp.begin(), comp.end(), 0u);
  auto find = [&](uint32_t x) {
    while (comp[x] != x) x = comp[x] = comp[comp[x]];
    return x;
  };
  for (const auto& f : m.F)
    for (int k = 1; k < 3; ++k) {
      const uint32_t a = find(f[0]), b = find(f[k]);
      if (a != b) comp[std::max(a, b)] = std::min(a, b);
    }
  std::vector<double> vol(m.V.size(), 0);
  size_t roots = 0;
  for (uint32_t v = 0; v < m.V.size(); ++v) roots += find(v) == v;
  if (roots <= 1) return;
  for (const auto& f : m.F) vol[find(f[0])] += dot(m.V[f[0]], cross(m.V[f[1]], m.V[f[2]]));
  for (const auto& l : loops)
    for (uint32_t v : l) vol[find(v)] = 1;  // open: kept
  size_t w = 0;
  for (const auto& f : m.F)
    if (!(vol[find(f[0])] < 0)) m.F[w++] = f;
  m.F.resize(w);
}

}  // namespace

// The exact union of cluster root's pieces (each strut inside it whole, each strut leaving it
// from its node to its ring, the ring's face left open; clipped by the flush plane where cut),
// appended to out; ringAt/ringLen/ringCorner get each ring's loop (from corner 0 of the strut's
// polygon at the ring towards corner 1, and where each corner is in it). Returns false when the union was not a closed
// manifold but for its ring loops, or a ring's loop was not its n corners (those rings then get their own caps).
bool Solidifier::emitExact(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me,
                           ConvexUnionCache& cache) {
  std::vector<UnionPolytope> pieces;
  std::vector<uint32_t> openEnd;
  bool anyFlat = false;
  for (size_t q = mb; q < me; ++q) {
    const uint32_t v = members[q];
    for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
      const uint32_t end = g.adj[x], i = end >> 1;
      const StrutGeo& s = sg[i];
      const auto& gs = g.struts[i];
      UnionPolytope U;
      bool flat = false;
      if (find(otherNode(end)) == root) {
        if (end & 1) continue;  // whole, once
        U = frustumPolytope(g.nodes[gs.a], g.nodes[gs.b], s.ra, s.rb, n, s.u, s.v);
        flat = cut[2 * i] || cut[2 * i + 1];
        openEnd.push_back(kNone);
        const auto dups = dupOf.equal_range(i);
        for (auto it = dups.first; it != dups.second; ++it) {  // its duplicates
          pieces.push_back(
              frustumPolytope(g.nodes[gs.a], g.nodes[gs.b], it->second.first, it->second.second, n, s.u, s.v));
          openEnd.push_back(kNone);
          for (uint32_t e = 0; e < 2 && !pieces.back().planes.empty(); ++e) pieces.back().planes[e].beyond = 0;
          if (pieces.back().planes.empty())
            pieces.pop_back(), openEnd.pop_back();
          else if (flat && hasPlane && sigma != 0)
            pieces.back().planes.push_back({pn * -sigma, g.nodes[v] - pn * h(g.nodes[v]), 0, {}, false});
        }
      } else {
        const double x0 = ringX[end];
        if ((end & 1) == 0) {
          U = frustumPolytope(g.nodes[gs.a], s.a + s.d * x0, s.ra, s.radiusAt(x0), n, s.u, s.v);
          if (!U.planes.empty()) U.planes[1].open = true, U.planes[1].beyond = 0;
        } else {
          U = frustumPolytope(s.a + s.d * (s.L - x0), g.nodes[gs.b], s.radiusAt(s.L - x0), s.rb, n, s.u, s.v);
          if (!U.planes.empty()) U.planes[0].open = true, U.planes[0].beyond = 0;
        }
        flat = cut[end];
        openEnd.push_back(end);
      }
      if (U.planes.empty()) {
        openEnd.pop_back();
        continue;
      }
      if (flat && hasPlane && sigma != 0) {
        anyFlat = true;
        const V3 o = g.nodes[v];
        U.planes.push_back({pn * -sigma, o - pn * h(o), 0, {}, false});
      }
      // A cap at a node passes through it (frustumPolytope's lie 3e-8 past their ends, which
      // where struts meet leaves strips that thin on the union, collapsed by an STL's floats);
      // the node is kept inside by a small cube about it (below). Not on a strut tapering
      // faster than 1 in 1 (a side nearly on the cap, which the shift keeps within 1e-6 r).
      const bool gentle = std::fabs(s.rb - s.ra) <= s.L;
      for (uint32_t e = 0; e < 2; ++e) {
        const bool here = find(otherNode(end)) == root || (end & 1) == e;
        if (here && !U.planes[e].open && gentle) U.planes[e].beyond = 0;
      }
      pieces.push_back(std::move(U));
    }
  }
  // Each node's cube, half a side 1e-3 of its thinnest strut end: inside the union where the
  // struts leave the node on all sides, else it keeps the node strictly inside (the caps
  // through it would leave it on the boundary): a bump of 1e-3 r on a dangling end's cap.
  for (size_t q = mb; q < me; ++q) {
    const uint32_t v = members[q];
    if (g.valence(v) < 1) continue;
    double r = kHuge;
    for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
      const StrutGeo& s = sg[g.adj[x] >> 1];
      r = std::min(r, (g.adj[x] & 1) ? s.rb : s.ra);
    }
    const double hc = 1e-3 * r;
    UnionPolytope C;
    const V3 o = g.nodes[v];
    for (int k = 0; k < 3; ++k)
      for (double sgn : {-1.0, 1.0}) {
        V3 nrm{0, 0, 0};
        nrm[k] = sgn;
        C.planes.push_back({nrm, o + nrm * hc, 0, {}, false});
      }
    if (hasPlane && sigma != 0 && std::fabs(h(o)) < 2 * hc) {  // a node on the flush plane: cut there
      C.planes.push_back({pn * -sigma, o - pn * h(o), 0, {}, false});
      anyFlat = true;
    }
    C.box.add(o - V3{hc, hc, hc});
    C.box.add(o + V3{hc, hc, hc});
    pieces.push_back(std::move(C));
    openEnd.push_back(kNone);
  }
  Mesh m;
  ConvexUnionStats cs;
  std::vector<std::vector<uint32_t>> loops;
  const size_t hits = cache.hits;
  st.work += 2000.0 * double(pieces.size());
  poll();
  bool ok = convexUnionAt(g.nodes[root], pieces, m, &cs, &cache, &loops);
  dropCavities(m, loops);
  if (anyFlat) {
    bool junction = false;
    for (size_t q = mb; q < me; ++q) junction = junction || g.valence(members[q]) >= 2;
    st.flushNodes += junction;
  }
  if (anyFlat) {  // vertices on the flush plane exactly on it (the union rounds them ~1e-8 off)
    double rmin = kHuge;
    for (uint32_t end : openEnd)
      if (end != kNone) rmin = std::min(rmin, sg[end >> 1].R);
    if (rmin == kHuge) rmin = sg[g.adj[g.adjStart[root]] >> 1].R;
    // The union's rounding (~1e-9 of its extent); vertices farther off are not on the plane.
    const double snapTol = 1e-9 * (norm(g.nodes[root]) + 16 * rmin);
    for (V3& p : m.V)
      if (std::fabs(h(p)) < snapTol) p = p - pn * h(p);
  }
  st.jointUnions++;
  st.jointCacheHits += cache.hits - hits;
  st.unionTriangles += m.F.size();
  const uint32_t base = uint32_t(out.V.size());
  // Each ring's loop: the one holding its n corners, in their order (with the vertices the
  // union put on its edges between them).
  std::vector<uint8_t> taken(loops.size(), 0);
  std::vector<uint32_t> cpos(static_cast<size_t>(n));
  for (uint32_t end : openEnd) {
    if (end == kNone) continue;
    const StrutGeo& s = sg[end >> 1];
    const double xa = (end & 1) ? s.L - ringX[end] : ringX[end];
    const double tol = 1e-3 * s.R;  // corners are over 0.09 R apart; the union moves them by ~1e-8 of its extent
    bool found = false;
    for (size_t l = 0; l < loops.size() && !found; ++l) {
      const auto& lp = loops[l];
      const size_t len = lp.size();
      if (taken[l] || len < size_t(n)) continue;
      bool all = true;
      for (int k = 0; k < n && all; ++k) {
        const V3 p = ringPoint(s, xa, k);
        cpos[size_t(k)] = kNone;
        for (size_t w = 0; w < len; ++w)
          if (norm(m.V[lp[w]] - p) <= tol) cpos[size_t(k)] = uint32_t(w);
        all = cpos[size_t(k)] != kNone;
      }
      if (!all) continue;
      // The walk from corner 0 that meets corner 1 first, which must meet them all in order.
      const size_t fwd = (cpos[1] + len - cpos[0]) % len, bwd = (cpos[0] + len - cpos[1]) % len;
      const int dir = fwd <= bwd ? 1 : -1;
      const uint32_t start = uint32_t(ringPool.size());
      int k = 0;
      for (size_t w = 0; w < len && all; ++w) {
        const size_t pos = (cpos[0] + len + size_t(dir) * w) % len;
        if (k < n && pos == cpos[size_t(k)]) ringCorner[size_t(end) * n + size_t(k)] = uint16_t(w), ++k;
        ringPool.push_back(base + lp[pos]);
      }
      if (k != n) {
        ringPool.resize(start);
        continue;
      }
      ringAt[end] = start;
      ringLen[end] = uint32_t(len);
      taken[l] = 1;
      found = true;
    }
    ok = ok && found;
  }
  for (uint8_t t : taken) ok = ok && t;
  out.V.insert(out.V.end(), m.V.begin(), m.V.end());
  for (const auto& f : m.F) out.F.push_back({f[0] + base, f[1] + base, f[2] + base});
  if (wantBounds && !m.V.empty()) {
    V3 c = g.nodes[root];
    if (me - mb > 1) {
      Box b;
      for (const V3& p : m.V) b.add(p);
      c = (b.min + b.max) * 0.5;
    }
    double r2 = 0;
    for (const V3& p : m.V) r2 = std::max(r2, dot(p - c, p - c));
    st.nodeBounds.push_back(
        {c, std::sqrt(r2) * (1 + 1e-9) + 1e-12 * (std::fabs(c.x) + std::fabs(c.y) + std::fabs(c.z))});
  }
  return ok;
}

// Struts the graph dropped as duplicates (another strut joins the same two nodes, as where
// collinear segments overlap) may be thicker than the one kept: found as the gaps in their
// segments' pieces, each kept in dupOf with the kept strut (its radii there), whose nodes are
// then one cluster (the duplicates whole in its union) and whose clearance radius covers them.
void Solidifier::findDuplicates(const Lines& segs, std::vector<uint8_t>& dirty) {
  dupOf.clear();
  if (g.duplicates == 0) return;
  const uint32_t NS = uint32_t(g.struts.size());
  std::vector<uint32_t> bySeg(NS);
  std::iota(bySeg.begin(), bySeg.end(), 0u);
  std::sort(bySeg.begin(), bySeg.end(), [&](uint32_t x, uint32_t y) {
    const auto &a = g.struts[x], &b = g.struts[y];
    return a.seg != b.seg ? a.seg < b.seg : a.t0 < b.t0;
  });
  std::unordered_map<uint64_t, uint32_t> byPair;
  for (uint32_t i = 0; i < NS; ++i) {
    const uint32_t a = std::min(g.struts[i].a, g.struts[i].b), b = std::max(g.struts[i].a, g.struts[i].b);
    byPair.emplace(uint64_t(a) << 32 | b, i);
  }
  auto nodeNear = [&](V3 p) {
    uint32_t best = kNone;
    double bd = kHuge;
    for (uint32_t v = 0; v < g.nodes.size(); ++v)
      if (norm(g.nodes[v] - p) < bd) bd = norm(g.nodes[v] - p), best = v;
    return bd <= 2 * g.tolerance ? best : kNone;
  };
  for (uint32_t seg = 0, q = 0; seg < segs.size(); ++seg) {
    double t = 0;
    uint32_t prevNode = kNone;
    const Seg& in = segs[seg];
    // A gap [ta, tb] of segment seg: the nodes on it there, in order, each two a dropped strut.
    auto gap = [&](double ta, double tb, uint32_t na, uint32_t nb) {
      if (na == kNone) na = nodeNear(in.a + (in.b - in.a) * ta);
      if (nb == kNone) nb = nodeNear(in.a + (in.b - in.a) * tb);
      if (na == kNone || nb == kNone || na == nb) return;
      const V3 d = in.b - in.a;
      const double l2 = dot(d, d);
      std::vector<std::pair<double, uint32_t>> on{{ta, na}, {tb, nb}};
      for (uint32_t v = 0; v < g.nodes.size(); ++v) {
        if (v == na || v == nb) continue;
        const double t = dot(g.nodes[v] - in.a, d) / l2;
        if (t > ta && t < tb && norm(in.a + d * t - g.nodes[v]) <= 2 * g.tolerance) on.push_back({t, v});
      }
      std::sort(on.begin(), on.end());
      const double ra = in.ra > 0 ? in.ra : opt.radius, rb = in.rb > 0 ? in.rb : opt.radius;
      for (size_t w = 0; w + 1 < on.size(); ++w) {
        const uint32_t x = on[w].second, y = on[w + 1].second;
        auto it = byPair.find(uint64_t(std::min(x, y)) << 32 | std::max(x, y));
        if (it == byPair.end()) continue;
        const uint32_t k = it->second;
        double r0 = ra + (rb - ra) * on[w].first, r1 = ra + (rb - ra) * on[w + 1].first;
        if (g.struts[k].a != x) std::swap(r0, r1);
        dupOf.emplace(k, std::make_pair(r0, r1));
        sg[k].R = std::max({sg[k].R, r0, r1});
        join(g.struts[k].a, g.struts[k].b, dirty);
      }
    };
    for (; q < NS && g.struts[bySeg[q]].seg == seg; ++q) {
      const auto& s = g.struts[bySeg[q]];
      if (s.t0 > t + 1e-12) gap(t, s.t0, prevNode, s.a);
      t = s.t1;
      prevNode = s.b;
    }
    if (t < 1 - 1e-12) gap(t, 1, prevNode, kNone);
  }
}

void Solidifier::runExact(const Lines& segs) {
  const uint32_t NN = uint32_t(g.nodes.size()), NS = uint32_t(g.struts.size());
  parent.resize(NN);
  std::iota(parent.begin(), parent.end(), 0u);
  csize.assign(NN, 1);
  jsize.resize(NN);
  for (uint32_t v = 0; v < NN; ++v) jsize[v] = g.valence(v) >= 2;
  std::vector<uint8_t> dirty(NN, 0);
  findDuplicates(segs, dirty);
  // --- ring offsets: past the flush plane's crossing, then clear of every strut they meet
  ringX.assign(2 * size_t(NS), 0);
  std::vector<V3> scratch;
  for (uint32_t end = 0; end < 2 * NS; ++end) {
    const StrutGeo& s = sg[end >> 1];
    if (g.valence(nodeOf(end)) >= 2) ringX[end] = 0.1 * s.R;
    if (cut[end]) {
      scratch.clear();
      ringX[end] = std::max(ringX[end], std::min(kHuge, clippedNodePoints(end, scratch) + opt.ringMargin * s.R));
    }
  }
  endJoined.assign(NN, 0);
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  strutPairs(pairs);
  for (size_t p = 0; p < pairs.size(); ++p) {
    if ((p & 4095) == 0) poll();
    pairNeeds(pairs[p].first, pairs[p].second, dirty);
  }
  // --- struts with no room for a sleeve: their nodes one cluster
  for (uint32_t i = 0; i < NS; ++i)
    if (ringX[2 * i] + ringX[2 * i + 1] + 0.02 * sg[i].R >= sg[i].L) join(g.struts[i].a, g.struts[i].b, dirty);
  std::vector<uint32_t> members(NN), mstart(NN + 1, 0);
  for (uint32_t v = 0; v < NN; ++v) ++mstart[find(v) + 1];
  for (uint32_t v = 0; v < NN; ++v) mstart[v + 1] += mstart[v];
  {
    std::vector<uint32_t> at(mstart.begin(), mstart.end() - 1);
    for (uint32_t v = 0; v < NN; ++v) members[at[find(v)]++] = v;
  }
  // --- emit: unions, then caps and sleeves
  ringPool.clear();
  ringAt.assign(2 * size_t(NS), kNone);
  ringLen.assign(2 * size_t(NS), 0);
  ringCorner.assign(2 * size_t(NS) * size_t(n), 0);
  out.V.reserve(size_t(NS) * 3 * n);
  out.F.reserve(size_t(NS) * 5 * n);
  ConvexUnionCache cache;
  auto capEnd = [&](uint32_t end) {
    const uint32_t v = nodeOf(end);
    return g.valence(v) == 1 && csize[find(v)] == 1 && !cut[end];
  };
  for (uint32_t r = 0; r < NN; ++r) {
    if (find(r) != r) continue;
    const size_t sz = mstart[r + 1] - mstart[r];
    if (sz == 1 && (g.valence(r) == 0 || capEnd(g.adj[g.adjStart[r]]))) continue;
    if (sz > 1) st.mergedNodes += sz, ++st.unionClusters;
    if (!emitExact(r, members, mstart[r], mstart[r + 1], cache)) ++st.fallbackNodes;
  }
  for (uint32_t i = 0; i < NS; ++i) {
    if (find(g.struts[i].a) == find(g.struts[i].b)) continue;
    const StrutGeo& s = sg[i];
    for (uint32_t e = 0; e < 2; ++e) {
      const uint32_t end = 2 * i + e;
      if (ringAt[end] != kNone) continue;
      // A cap: the strut's polygon at its dangling end (or, where a union missed its ring, at
      // the ring), closed flat.
      const double xa = capEnd(end) ? (e ? s.L : 0.0) : (e ? s.L - ringX[end] : ringX[end]);
      const uint32_t b0 = uint32_t(out.V.size());
      ringAt[end] = uint32_t(ringPool.size());
      ringLen[end] = uint32_t(n);
      for (int k = 0; k < n; ++k) {
        out.V.push_back(ringPoint(s, xa, k));
        ringPool.push_back(b0 + uint32_t(k));
        ringCorner[size_t(end) * n + size_t(k)] = uint16_t(k);
      }
      for (uint32_t k = 1; k + 1 < uint32_t(n); ++k) {
        if (e)
          out.F.push_back({b0, b0 + k, b0 + k + 1});
        else
          out.F.push_back({b0, b0 + k + 1, b0 + k});
      }
    }
    // Side k of the sleeve: the ladder between the two rings' edges k (parallel, each with the
    // vertices its union put on it), advancing along whichever is behind.
    for (uint32_t k = 0; k < uint32_t(n); ++k) {
      auto chain = [&](uint32_t end, std::vector<uint32_t>& c) {
        c.clear();
        const uint32_t len = ringLen[end], w0 = ringCorner[size_t(end) * n + k];
        const uint32_t w1 = k + 1 < uint32_t(n) ? ringCorner[size_t(end) * n + k + 1] : len;
        for (uint32_t w = w0; w <= w1; ++w) c.push_back(ringPool[ringAt[end] + w % len]);
      };
      chain(2 * i, chA);
      chain(2 * i + 1, chB);
      const V3 ea = out.V[chA.back()] - out.V[chA[0]], eb = out.V[chB.back()] - out.V[chB[0]];
      const double la = dot(ea, ea), lb = dot(eb, eb);
      auto ta = [&](size_t q) { return q + 1 == chA.size() ? 1.0 : dot(out.V[chA[q]] - out.V[chA[0]], ea) / la; };
      auto tb = [&](size_t q) { return q + 1 == chB.size() ? 1.0 : dot(out.V[chB[q]] - out.V[chB[0]], eb) / lb; };
      size_t p = 0, q = 0;
      while (p + 1 < chA.size() || q + 1 < chB.size()) {
        if (q + 1 >= chB.size() || (p + 1 < chA.size() && ta(p + 1) <= tb(q + 1))) {
          out.F.push_back({chA[p], chA[p + 1], chB[q]});
          ++p;
        } else {
          out.F.push_back({chA[p], chB[q + 1], chB[q]});
          ++q;
        }
      }
    }
  }
  for (uint32_t i = 0; i < NS; ++i) {
    const uint32_t A = find(g.struts[i].a), B = find(g.struts[i].b);
    if (A != B) parent[std::max(A, B)] = std::min(A, B);
  }
  for (uint32_t v = 0; v < NN; ++v) st.pieces += g.valence(v) > 0 && find(v) == v;
  for (uint32_t v = 0; v < NN; ++v) st.joinedEnds += endJoined[v];
  st.struts = NS;
  st.crossings = g.crossings;
  st.tolerance = g.tolerance;
}

}  // namespace gk::solidify_detail
