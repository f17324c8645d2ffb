// lattice_graph.cpp: node finding for frames: candidate segment pairs from a uniform grid (one
// owner cell per contact), crossings split, end points merged by a hash grid, struts and CSR.
#include "lattice_graph.h"
#include "hash.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gk {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

bool finite3(V3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// A point where a segment must be split: parameter t along segment seg, at point pt.
struct Split {
  uint32_t seg, pt;
  double t;
};

// One contact found in a grid cell: its point and the (at most two) interior splits it causes.
struct Contact {
  V3 m;
  uint32_t seg[2];
  double t[2];
  int n;
  uint32_t cluster;
};

// The uniform grid used for candidate pairs: cells of size h from origin o, dims nd.
struct Grid {
  V3 o;
  double h;
  int64_t nd[3];
  uint32_t cellOf(V3 p) const {
    int64_t c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::clamp<int64_t>(floorInt((p[k] - o[k]) / h), 0, nd[k] - 1);
    return uint32_t(c[0] + nd[0] * (c[1] + nd[1] * c[2]));
  }
  int64_t coord(double x, int k) const { return std::clamp<int64_t>(floorInt((x - o[k]) / h), 0, nd[k] - 1); }
};

// Sorts 64-bit keys by their upper 32 bits, stably (LSD radix, 11-bit digits, as many passes
// as the largest key needs: two up to 2^22 cells; a digit's counts fit in L1).
void sortByHigh32(std::vector<uint64_t>& v) {
  uint64_t top = 0;
  for (uint64_t x : v) top = std::max(top, x >> 32);
  std::vector<uint64_t> tmp(v.size());
  std::vector<uint32_t> count(2049);
  for (int shift = 32; shift < 64 && (shift == 32 || (top >> (shift - 32)) != 0); shift += 11) {
    std::fill(count.begin(), count.end(), 0);
    for (uint64_t x : v) ++count[((x >> shift) & 0x7FF) + 1];
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    for (uint64_t x : v) tmp[count[(x >> shift) & 0x7FF]++] = x;
    v.swap(tmp);
  }
}

}  // namespace

void sortByKey(std::vector<std::pair<uint64_t, uint32_t>>& v) {
  uint64_t top = 0;
  for (const auto& x : v) top |= x.first;
  std::vector<std::pair<uint64_t, uint32_t>> tmp(v.size());
  std::vector<uint32_t> count(2049);
  for (int shift = 0; shift < 64 && (shift == 0 || (top >> shift) != 0); shift += 11) {
    std::fill(count.begin(), count.end(), 0);
    for (const auto& x : v) ++count[((x.first >> shift) & 0x7FF) + 1];
    for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    for (const auto& x : v) tmp[count[(x.first >> shift) & 0x7FF]++] = x;
    v.swap(tmp);
  }
}

namespace {

// Merges points closer than tol into nodes, with a hash of cells of size cs >= 2 tol: a point
// looks in its own cell and in the neighbours it is within tol of (at most 8 cells).
class PointMerger {
 public:
  PointMerger(const Box& box, double tol, size_t expected) : tol_(tol), lo_(box.min) {
    const V3 s = box.size();
    const double ext = std::max({s.x, s.y, s.z, 0.0});
    cs_ = std::max(2 * tol, ext / double((1 << 21) - 8));
    size_t cap = 16;
    while (cap < 2 * expected + 16) cap <<= 1;
    keys_.assign(cap, kEmpty);
    heads_.assign(cap, kNone);
    mask_ = cap - 1;
  }
  // The node of p: an existing node within tol, or a new one at p.
  uint32_t add(V3 p, std::vector<V3>& nodes) {
    int64_t c[3], lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const double f = (p[k] - lo_[k]) / cs_ + 2;
      c[k] = floorInt(f);
      const double fr = (f - double(c[k])) * cs_;
      lo[k] = fr < tol_ ? c[k] - 1 : c[k];
      hi[k] = cs_ - fr < tol_ ? c[k] + 1 : c[k];
    }
    const double t2 = tol_ * tol_;
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x) {
          const size_t slot = find(key(x, y, z));
          if (keys_[slot] == kEmpty) continue;
          for (uint32_t r = heads_[slot]; r != kNone; r = next_[r]) {
            const V3 d = nodes[r] - p;
            if (dot(d, d) <= t2) return r;
          }
        }
    const uint32_t id = uint32_t(nodes.size());
    nodes.push_back(p);
    const uint64_t k = key(c[0], c[1], c[2]);
    const size_t slot = find(k);
    if (keys_[slot] == kEmpty) {
      keys_[slot] = k;
      ++used_;
    }
    next_.push_back(heads_[slot]);
    heads_[slot] = id;
    if (2 * used_ > keys_.size()) grow(nodes);
    return id;
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t(0);
  static uint64_t key(int64_t x, int64_t y, int64_t z) {
    return uint64_t(x & 0x1FFFFF) | (uint64_t(y & 0x1FFFFF) << 21) | (uint64_t(z & 0x1FFFFF) << 42);
  }
  size_t find(uint64_t k) const {
    // Mixed (hash.h), then the low bits: bits 17 up of k * kHashSpread ignored the key's z
    // (bits 42 up), so every column of cells probed one run, a fifth of node finding's time.
    size_t i = size_t(hashMix(k)) & mask_;
    while (keys_[i] != kEmpty && keys_[i] != k) i = (i + 1) & mask_;
    return i;
  }
  void grow(const std::vector<V3>& nodes) {
    std::vector<uint64_t> oldKeys;
    oldKeys.swap(keys_);
    keys_.assign(oldKeys.size() * 2, kEmpty);
    heads_.assign(keys_.size(), kNone);
    mask_ = keys_.size() - 1;
    used_ = 0;
    // Re-insert every node into its cell (chains rebuilt in id order).
    for (uint32_t id = 0; id < nodes.size(); ++id) {
      int64_t c[3];
      for (int k = 0; k < 3; ++k) c[k] = floorInt((nodes[id][k] - lo_[k]) / cs_ + 2);
      const uint64_t k = key(c[0], c[1], c[2]);
      const size_t slot = find(k);
      if (keys_[slot] == kEmpty) keys_[slot] = k, ++used_;
      next_[id] = heads_[slot];
      heads_[slot] = id;
    }
  }
  double tol_, cs_;
  V3 lo_;
  std::vector<uint64_t> keys_;
  std::vector<uint32_t> heads_, next_;
  size_t mask_ = 0, used_ = 0;
};

// The grid for candidate pairs: about one segment per cell for lattices.
Grid makeGrid(const Box& box, double totalLen, size_t nSegs, double tol) {
  Grid g;
  const V3 s = box.size();
  double h = totalLen / double(std::max<size_t>(nSegs, 1));  // mean length to start
  for (int it = 0; it < 4; ++it) {
    const double W = std::max(s.x, h) * std::max(s.y, h) * std::max(s.z, h);
    h = std::sqrt(W / totalLen);
  }
  h = std::max(h, 8 * tol);
  // Bound the incidences (about 2 x length / h) and the cell count (indices are 32-bit).
  const double maxInc = 16.0 * double(nSegs) + 4e6;
  if (2 * totalLen / h > maxInc) h = 2 * totalLen / maxInc;
  for (;;) {
    double cells = 1;
    for (int k = 0; k < 3; ++k) cells *= std::floor((s[k] + 2 * tol) / h) + 3;
    if (cells < 4e9) break;
    h *= 1.5;
  }
  g.h = h;
  const V3 frac{0.6180339887, 0.4142135624, 0.7320508076};  // keeps regular lattices off cell walls
  for (int k = 0; k < 3; ++k) {
    g.o[k] = box.min[k] - h * frac[k];
    g.nd[k] = int64_t(std::floor((box.max[k] + tol - g.o[k]) / h)) + 2;
  }
  return g;
}

}  // namespace

LatticeGraph buildLatticeGraph(const Lines& segs, double tolerance, double maxWork, double* pairsTestedOut) {
  LatticeGraph G;
  Box box;
  for (const Seg& s : segs)
    if (finite3(s.a) && finite3(s.b)) box.add(s.a), box.add(s.b);
  const double diag = box.empty() ? 0.0 : norm(box.size());
  const double tol = tolerance > 0 ? tolerance : (diag > 0 ? 1e-6 * diag : 1e-12);
  G.tolerance = tol;

  // --- the segments kept, by local index
  std::vector<uint32_t> keep;
  keep.reserve(segs.size());
  double totalLen = 0;
  for (uint32_t i = 0; i < segs.size(); ++i) {
    const Seg& s = segs[i];
    if (!finite3(s.a) || !finite3(s.b)) continue;
    const double L = norm(s.b - s.a);
    if (!(L > tol)) continue;
    keep.push_back(i);
    totalLen += L;
  }
  G.droppedSegments = segs.size() - keep.size();
  const uint32_t N = uint32_t(keep.size());
  G.adjStart.assign(1, 0);
  if (N == 0) return G;
  std::vector<V3> P(N), D(N);
  std::vector<double> len(N), len2(N);
  for (uint32_t i = 0; i < N; ++i) {
    P[i] = segs[keep[i]].a;
    D[i] = segs[keep[i]].b - P[i];
    len2[i] = dot(D[i], D[i]);
    len[i] = std::sqrt(len2[i]);
  }

  // --- candidate pairs: (cell, segment) incidences, slab by slab along each segment's
  // dominant axis; each slab piece covers the cells its bounding box (grown by tol) meets.
  const Grid grid = makeGrid(box, totalLen, N, tol);
  std::vector<uint64_t> inc;
  inc.reserve(size_t(2.5 * totalLen / grid.h) + 2 * N);
  for (uint32_t i = 0; i < N; ++i) {
    const V3 a = P[i], d = D[i];
    int k = 0;
    if (std::fabs(d.y) > std::fabs(d[k])) k = 1;
    if (std::fabs(d.z) > std::fabs(d[k])) k = 2;
    const int j1 = (k + 1) % 3, j2 = (k + 2) % 3;
    const double mn = std::min(a[k], a[k] + d[k]), mx = std::max(a[k], a[k] + d[k]);
    const int64_t s0 = grid.coord(mn - tol, k), s1 = grid.coord(mx + tol, k);
    for (int64_t s = s0; s <= s1; ++s) {
      const double lo = grid.o[k] + double(s) * grid.h - tol, hi = lo + grid.h + 2 * tol;
      double tA = (lo - a[k]) / d[k], tB = (hi - a[k]) / d[k];
      if (tA > tB) std::swap(tA, tB);
      tA = std::max(tA, 0.0);
      tB = std::min(tB, 1.0);
      if (tA > tB) continue;
      const V3 pA = a + d * tA, pB = a + d * tB;
      const int64_t a1 = grid.coord(std::min(pA[j1], pB[j1]) - tol, j1),
                    b1 = grid.coord(std::max(pA[j1], pB[j1]) + tol, j1);
      const int64_t a2 = grid.coord(std::min(pA[j2], pB[j2]) - tol, j2),
                    b2 = grid.coord(std::max(pA[j2], pB[j2]) + tol, j2);
      for (int64_t c2 = a2; c2 <= b2; ++c2)
        for (int64_t c1 = a1; c1 <= b1; ++c1) {
          int64_t c[3];
          c[k] = s, c[j1] = c1, c[j2] = c2;
          const uint64_t cell = uint64_t(c[0] + grid.nd[0] * (c[1] + grid.nd[1] * c[2]));
          inc.push_back((cell << 32) | i);
        }
    }
  }
  sortByHigh32(inc);

  // --- contacts, cell by cell. A contact is accepted only in the cell that holds its point,
  // so each is found once; contacts of one cell within tol of each other are one point.
  std::vector<Split> splits;
  std::vector<V3> crossPts;
  std::vector<Contact> contacts;
  std::vector<uint32_t> splitPt(N, kNone);
  const double tol2 = tol * tol;
  auto interior = [&](uint32_t i, double t) { return t * len[i] > tol && (1 - t) * len[i] > tol; };
  double pairsTested = 0;
  for (size_t r0 = 0; r0 < inc.size();) {
    const uint32_t cell = uint32_t(inc[r0] >> 32);
    size_t r1 = r0 + 1;
    while (r1 < inc.size() && uint32_t(inc[r1] >> 32) == cell) ++r1;
    if (r1 - r0 < 2) {
      r0 = r1;
      continue;
    }
    contacts.clear();
    for (size_t x = r0; x < r1; ++x) {
      pairsTested += double(r1 - x);
      if (maxWork > 0 && pairsTested > maxWork) throw WorkLimitError("solidify: over its work limit");
      const uint32_t i = uint32_t(inc[x]);
      for (size_t y = x + 1; y < r1; ++y) {
        const uint32_t j = uint32_t(inc[y]);  // i < j: incidences are sorted by segment in a cell
        const V3 r = P[i] - P[j];
        const double a = len2[i], e = len2[j], f = dot(D[j], r);
        const double c = dot(D[i], r), b = dot(D[i], D[j]);
        const double denom = a * e - b * b;
        if (denom > 1e-12 * a * e) {
          double s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
          double t = (b * s + f) / e;
          if (t < 0)
            t = 0, s = std::clamp(-c / a, 0.0, 1.0);
          else if (t > 1)
            t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
          const V3 pi = P[i] + D[i] * s, pj = P[j] + D[j] * t;
          const V3 dd = pi - pj;
          if (dot(dd, dd) > tol2) continue;
          const bool ii = interior(i, s), ij = interior(j, t);
          if (!ii && !ij) continue;  // end meets end: merged as points
          const V3 m = (pi + pj) * 0.5;
          if (grid.cellOf(m) != cell) continue;
          Contact ct{m, {i, j}, {s, t}, 0, kNone};
          if (!ii)
            ct.seg[0] = j, ct.t[0] = t, ct.n = 1;
          else
            ct.n = ij ? 2 : 1;
          contacts.push_back(ct);
        } else {
          // Parallel: each end of one that lies within tol of the other's interior splits it.
          for (int w = 0; w < 2; ++w) {
            const uint32_t on = w ? j : i, other = w ? i : j;  // split `on` at ends of `other`
            const double aa = dot(D[on], D[on]);
            for (int end = 0; end < 2; ++end) {
              const V3 x = P[other] + D[other] * double(end);
              const double t = dot(x - P[on], D[on]) / aa;
              if (!interior(on, t)) continue;
              const V3 q = P[on] + D[on] * t, dq = q - x;
              if (dot(dq, dq) > tol2 || grid.cellOf(x) != cell) continue;
              contacts.push_back({x, {on, on}, {t, t}, 1, kNone});
            }
          }
        }
      }
    }
    // Cluster this cell's contacts and emit one point and one split per segment per cluster
    // (splitPt: the cluster a segment's last split is in).
    for (size_t q = 0; q < contacts.size(); ++q) {
      if (contacts[q].cluster != kNone) continue;
      const uint32_t pt = uint32_t(crossPts.size());
      crossPts.push_back(contacts[q].m);
      for (size_t w = q; w < contacts.size(); ++w) {
        Contact& cw = contacts[w];
        if (cw.cluster != kNone) continue;
        const V3 dm = cw.m - contacts[q].m;
        if (w != q && dot(dm, dm) > tol2) continue;
        cw.cluster = pt;
        for (int z = 0; z < cw.n; ++z) {
          if (splitPt[cw.seg[z]] == pt) continue;
          splitPt[cw.seg[z]] = pt;
          splits.push_back({cw.seg[z], pt, cw.t[z]});
        }
      }
    }
    r0 = r1;
  }
  if (pairsTestedOut) *pairsTestedOut = pairsTested;
  std::vector<uint64_t>().swap(inc);

  // --- nodes: end points first (so nodes sit exactly on input ends), then contact points.
  PointMerger merger(box, tol, 2 * size_t(N) + crossPts.size());
  G.nodes.reserve(2 * size_t(N));
  std::vector<uint32_t> endNode(2 * size_t(N)), crossNode(crossPts.size());
  for (uint32_t i = 0; i < N; ++i) {
    endNode[2 * i] = merger.add(P[i], G.nodes);
    endNode[2 * i + 1] = merger.add(P[i] + D[i], G.nodes);
  }
  const size_t endNodes = G.nodes.size();
  for (size_t c = 0; c < crossPts.size(); ++c) crossNode[c] = merger.add(crossPts[c], G.nodes);
  G.crossings = G.nodes.size() - endNodes;

  // --- struts: each segment's splits in order; consecutive distinct nodes make a strut.
  std::vector<uint32_t> first(N + 1, 0);
  for (const Split& s : splits) ++first[s.seg + 1];
  for (uint32_t i = 0; i < N; ++i) first[i + 1] += first[i];
  std::vector<Split> bySeg(splits.size());
  {
    std::vector<uint32_t> at(first.begin(), first.end() - 1);
    for (const Split& s : splits) bySeg[at[s.seg]++] = s;
  }
  std::vector<Split>().swap(splits);
  G.struts.reserve(N + bySeg.size());
  for (uint32_t i = 0; i < N; ++i) {
    auto b = bySeg.begin() + first[i], e = bySeg.begin() + first[i + 1];
    std::sort(b, e, [](const Split& x, const Split& y) { return x.t < y.t; });
    uint32_t prev = endNode[2 * i];
    double tprev = 0;
    auto step = [&](uint32_t node, double t) {
      if (node == prev) return;
      G.struts.push_back({prev, node, keep[i], tprev, t});
      prev = node;
      tprev = t;
    };
    for (auto it = b; it != e; ++it) step(crossNode[it->pt], it->t);
    step(endNode[2 * i + 1], 1.0);
  }

  // --- nodes in Morton order of their position and struts by their first node, so that what
  // is near in space is near in memory (a node's struts come from lines far apart in input).
  const uint32_t NN = uint32_t(G.nodes.size());
  {
    const V3 sz = box.size();
    const double ext = std::max({sz.x, sz.y, sz.z, 1e-300});
    auto spread = [](uint64_t x) {  // 21 bits -> every third bit
      x &= 0x1FFFFF;
      x = (x | x << 32) & 0x1F00000000FFFFull;
      x = (x | x << 16) & 0x1F0000FF0000FFull;
      x = (x | x << 8) & 0x100F00F00F00F00Full;
      x = (x | x << 4) & 0x10C30C30C30C30C3ull;
      x = (x | x << 2) & 0x1249249249249249ull;
      return x;
    };
    std::vector<std::pair<uint64_t, uint32_t>> order(NN);
    for (uint32_t v = 0; v < NN; ++v) {
      uint64_t code = 0;
      for (int k = 0; k < 3; ++k) {
        const double f = std::clamp((G.nodes[v][k] - box.min[k]) / ext, 0.0, 1.0);
        code |= spread(uint64_t(f * 2097151.0)) << k;
      }
      order[v] = {code, v};
    }
    sortByKey(order);
    std::vector<uint32_t> rename(NN);
    std::vector<V3> sorted(NN);
    for (uint32_t i = 0; i < NN; ++i) rename[order[i].second] = i, sorted[i] = G.nodes[order[i].second];
    G.nodes.swap(sorted);
    for (auto& st : G.struts) st.a = rename[st.a], st.b = rename[st.b];
    std::vector<uint32_t> cnt(NN + 1, 0);
    for (const auto& st : G.struts) ++cnt[std::min(st.a, st.b) + 1];
    for (uint32_t v = 0; v < NN; ++v) cnt[v + 1] += cnt[v];
    std::vector<LatticeGraph::Strut> bynode(G.struts.size());
    for (const auto& st : G.struts) bynode[cnt[std::min(st.a, st.b)]++] = st;
    G.struts.swap(bynode);
  }

  // --- adjacency (CSR), dropping struts that repeat a node pair
  auto buildCSR = [&]() {
    G.adjStart.assign(NN + 1, 0);
    for (const auto& s : G.struts) ++G.adjStart[s.a + 1], ++G.adjStart[s.b + 1];
    for (uint32_t v = 0; v < NN; ++v) G.adjStart[v + 1] += G.adjStart[v];
    G.adj.resize(G.adjStart[NN]);
    std::vector<uint32_t> at(G.adjStart.begin(), G.adjStart.end() - 1);
    for (uint32_t s = 0; s < G.struts.size(); ++s) {
      G.adj[at[G.struts[s].a]++] = 2 * s;
      G.adj[at[G.struts[s].b]++] = 2 * s + 1;
    }
  };
  buildCSR();
  // A node's strut ends are in strut order, so of the struts to one other node the first is
  // kept and the later ones are dead (seenAt[other]: the last node that reached it, plus one).
  std::vector<uint8_t> dead;
  std::vector<uint32_t> seenAt(NN, 0);
  for (uint32_t v = 0; v < NN; ++v) {
    for (uint32_t x = G.adjStart[v]; x < G.adjStart[v + 1]; ++x) {
      const auto& sx = G.struts[G.adj[x] >> 1];
      const uint32_t ox = (G.adj[x] & 1) ? sx.a : sx.b;
      if (seenAt[ox] != v + 1) {
        seenAt[ox] = v + 1;
        continue;
      }
      if (dead.empty()) dead.assign(G.struts.size(), 0);
      dead[G.adj[x] >> 1] = 1;
    }
  }
  if (!dead.empty()) {
    size_t w = 0;
    for (size_t s = 0; s < G.struts.size(); ++s)
      if (!dead[s]) G.struts[w++] = G.struts[s];
    G.duplicates = G.struts.size() - w;
    G.struts.resize(w);
    buildCSR();
  }
  return G;
}

size_t graphComponents(const LatticeGraph& g, std::vector<uint32_t>& comp) {
  const uint32_t n = uint32_t(g.nodes.size());
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& s : g.struts) {
    uint32_t a = find(s.a), b = find(s.b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  comp.assign(n, kNone);
  size_t count = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (g.valence(v) == 0) continue;  // a node without struts belongs to no piece
    const uint32_t r = find(v);
    if (comp[r] == kNone) comp[r] = uint32_t(count++);
    comp[v] = comp[r];
  }
  return count;
}

}  // namespace gk
