// solidify_nodes.cpp: ring offsets (exact circle bounds), node hulls on a snapped grid with
// their ring faces removed, the cache of identical nodes, flat caps.
#include <cstring>
#include <numeric>

#include "solidify_impl.h"

namespace gk::solidify_detail {

namespace {

// The n corners of strut s's polygon at axial position x, each exactly as ringPoint gives it
// (its centre and radius found once).
void polygonAt(const StrutGeo& s, double x, const double* cs, const double* sn, int n, V3* dst) {
  const V3 c = s.a + s.d * x;
  const double r = s.radiusAt(x);
  for (int k = 0; k < n; ++k) dst[k] = c + (s.u * cs[k] + s.v * sn[k]) * r;
}

// std::llround(x) for |x| < 2^62, inline (x - trunc(x) is exact).
int64_t llroundInline(double x) {
  const int64_t t = int64_t(x);
  const double f = x - double(t);
  return t + int64_t(f >= 0.5) - int64_t(f <= -0.5);
}

}  // namespace

// The offset ring i needs so that every other part of its cluster is behind its plane by the
// margin: the farthest reach along d_i of the other rings and of all node polygons, plus the
// margin. A circle (c, a, R) reaches dot(c, e) + R sqrt(1 - (e.a)^2) along a unit e.
double Solidifier::need(size_t i) const {
  const RingSrc& ri = rings[i];
  const double m = opt.ringMargin * ri.R;
  double best = ri.offMin;
  auto reach = [&](V3 c, V3 a, double R) {
    const double ea = dot(ri.d, a);
    return dot(c - ri.node, ri.d) + R * std::sqrt(std::max(0.0, 1 - ea * ea));
  };
  for (size_t j = 0; j < rings.size(); ++j) {
    if (j == i) continue;
    const RingSrc& rj = rings[j];
    best = std::max(best, reach(rj.node + rj.d * rj.off, rj.d, rj.R) + m);
  }
  for (const CircleSrc& c : circles) best = std::max(best, reach(c.c, c.a, c.R) + m);
  for (const V3& p : cutPts) best = std::max(best, dot(p - ri.node, ri.d) + m);
  return std::min(best, kHuge);
}

// Ring offsets for the gathered cluster: pairwise bounds for rings at one node, then raised
// until every ring's bound holds. Returns false if that did not settle.
bool Solidifier::offsets() {
  const size_t k = rings.size();
  for (size_t i = 0; i < k; ++i) rings[i].off = rings[i].offMin;
  for (size_t i = 0; i < k; ++i) {
    poll(double(i) * double(k));
    for (size_t j = i + 1; j < k; ++j) {
      const RingSrc &a = rings[i], &b = rings[j];
      if (a.node.x != b.node.x || a.node.y != b.node.y || a.node.z != b.node.z) continue;
      const double c = dot(a.d, b.d);
      const double R = std::max(a.R, b.R), m = opt.ringMargin * R;
      const double O = c < 1 - 1e-15 ? (R * std::sqrt(std::max(0.0, 1 - c * c)) + m) / (1 - c) : kHuge;
      rings[i].off = std::max(rings[i].off, O);
      rings[j].off = std::max(rings[j].off, O);
    }
  }
  const double perSweep = double(k) * double(k + circles.size() + cutPts.size());
  st.work += double(k) * double(k);
  for (int sweep = 0; sweep < 400; ++sweep) {
    poll(perSweep);
    st.work += perSweep;
    bool ok = true;
    for (size_t i = 0; i < k; ++i) {
      const double nd = need(i);
      if (nd > rings[i].off) {
        rings[i].off = std::min(kHuge, nd + 0.05 * opt.ringMargin * rings[i].R);
        ok = false;
      }
    }
    if (ok) return true;
    if (sweep == 100) {  // slow: jump to the largest offset everywhere, then continue
      double mx = 0;
      for (auto& r : rings) mx = std::max(mx, r.off);
      for (auto& r : rings) r.off = mx;
    }
  }
  return false;
}

// Collects a cluster's rings (its external strut ends) and the node polygons of all its strut
// ends (external and internal): the hull contains every strut from its node to its ring.
void Solidifier::gather(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me) {
  rings.clear();
  circles.clear();
  cutEnds.clear();
  cutPts.clear();
  // Returns the farthest plane crossing along the strut (0 when not cut).
  auto addNodePolygon = [&](uint32_t end) {
    const StrutGeo& s = sg[end >> 1];
    if (!cut[end]) {
      circles.push_back({end, (end & 1) ? s.a + s.d * s.L : s.a, s.d, (end & 1) ? s.rb : s.ra});
      return 0.0;
    }
    cutEnds.push_back(end);
    return clippedNodePoints(end, cutPts);
  };
  for (size_t q = mb; q < me; ++q) {
    const uint32_t v = members[q];
    for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
      const uint32_t end = g.adj[x];
      const StrutGeo& s = sg[end >> 1];
      if (detached[end >> 1]) continue;
      if (alone && find(otherNode(end)) == aloneRoot) {  // within the union: its polygon only
        addNodePolygon(end);
      } else if (alone || find(otherNode(end)) != root) {
        // The ring must lie beyond where the plane cuts the strut.
        const double far = addNodePolygon(end);
        const double offMin = std::max(0.25 * s.R, far + opt.ringMargin * s.R);
        rings.push_back({end, g.nodes[v], (end & 1) ? -s.d : s.d, s.R, 0, std::min(offMin, kHuge)});
      } else if ((end & 1) == 0) {  // internal: both its node polygons, once
        addNodePolygon(end);
        addNodePolygon(end + 1);
      }
    }
  }
}

// A ring with its own flat cap (a dangling end, or a fallback end). Returns its first vertex.
uint32_t Solidifier::emitRing(uint32_t end) {
  const uint32_t base = uint32_t(out.V.size());
  for (int k = 0; k < n; ++k) out.V.push_back(endPoint(end, k));
  for (uint32_t k = 1; k + 1 < uint32_t(n); ++k) {
    if (end & 1)
      out.F.push_back({base, base + k, base + k + 1});  // outward +d at b
    else
      out.F.push_back({base, base + k + 1, base + k});  // outward -d at a
  }
  return base;
}

void Solidifier::emitCap(uint32_t end) { ringBase[end] = emitRing(end); }

// Puts a single-node cluster's rings (and their node circles, one per ring) in a canonical
// order and builds its cache key. Returns its cache entry, or kNone (key left empty when the
// cluster cannot be cached: several nodes, plane cuts, or a strut whose radius varies).
uint32_t Solidifier::canonical(size_t members) {
  key.clear();
  const size_t k = rings.size();
  if (members != 1 || !cutEnds.empty() || !cutPts.empty() || circles.size() != k) return kNone;
  desc.resize(k);
  for (size_t i = 0; i < k; ++i) {
    const StrutGeo& s = sg[rings[i].end >> 1];
    if (s.ra != s.rb) {
      key.clear();
      return kNone;
    }
    const V3 d = rings[i].d;
    int64_t rbits;
    std::memcpy(&rbits, &s.R, sizeof rbits);
    desc[i] = {llroundInline(d.x * 1048576.0), llroundInline(d.y * 1048576.0), llroundInline(d.z * 1048576.0),
               int64_t(rings[i].end & 1), rbits};
  }
  perm.resize(k);
  std::iota(perm.begin(), perm.end(), 0u);
  // Lexicographic, as desc[x] < desc[y] (written out: the synthesized comparison was slower).
  std::sort(perm.begin(), perm.end(), [&](uint32_t x, uint32_t y) {
    const auto &a = desc[x], &b = desc[y];
    for (int q = 0; q < 5; ++q)
      if (a[q] != b[q]) return a[q] < b[q];
    return false;
  });
  ringTmp.assign(rings.begin(), rings.end());
  circleTmp.assign(circles.begin(), circles.end());
  uint64_t hsh = 0x9E3779B97F4A7C15ull ^ k;
  key.resize(5 * k);
  for (size_t i = 0; i < k; ++i) {
    rings[i] = ringTmp[perm[i]];
    circles[i] = circleTmp[perm[i]];
    for (int q = 0; q < 5; ++q) {
      const int64_t v = desc[perm[i]][q];
      key[5 * i + q] = v;
      hsh = (hsh ^ uint64_t(v)) * 0x100000001B3ull;
      hsh ^= hsh >> 29;
    }
  }
  keyHash = hsh;
  return cache.find(key, keyHash);
}

// Ring offsets of a cluster, from the cache when an identical node was seen; stored in off[].
void Solidifier::clusterOffsets(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me,
                                uint8_t& failed) {
  gather(root, members, mb, me);
  uint32_t e = canonical(me - mb);
  if (e != kNone) {
    for (size_t i = 0; i < rings.size(); ++i) rings[i].off = cache.entries[e].off[i];
    failed = 0;
  } else {
    failed = !offsets();
    if (!key.empty() && !failed) {
      e = cache.insert(key, keyHash);
      if (e != kNone)
        for (const RingSrc& r : rings) cache.entries[e].off.push_back(r.off);
    }
  }
  for (const RingSrc& r : rings) off[r.end] = r.off;
  // A node alone: its entry and canonical ring order, so that its emission needs neither
  // gather nor canonical again (those were a tenth of the carved frame's time).
  if (me - mb == 1) {
    const uint32_t v = members[mb];
    if (memoEntry.size() != g.nodes.size()) {
      memoEntry.assign(g.nodes.size(), kNone);
      memoEnds.assign(g.adj.size(), kNone);
    }
    memoEntry[v] = e;
    if (e != kNone) {
      const uint32_t b = g.adjStart[v], valence = g.adjStart[v + 1] - b;
      for (uint32_t i = 0; i < valence; ++i) memoEnds[b + i] = i < rings.size() ? rings[i].end : kNone;
    }
  }
}

// The rings and node circles of node v alone in canonical order, as gather and canonical give
// them, from what clusterOffsets kept (memoEntry, memoEnds); false when it kept nothing or its
// strut ends changed since (then gather and canonical run as usual).
bool Solidifier::memoRings(uint32_t v, uint32_t& entry) {
  if (memoEntry.empty() || memoEntry[v] == kNone) return false;
  const uint32_t b = g.adjStart[v], valence = g.adjStart[v + 1] - b;
  uint32_t live = 0, k = 0;
  for (uint32_t x = b; x < b + valence; ++x) live += !detached[g.adj[x] >> 1];
  while (k < valence && memoEnds[b + k] != kNone) {
    if (detached[memoEnds[b + k] >> 1] || cut[memoEnds[b + k]]) return false;
    ++k;
  }
  if (k != live) return false;  // the same ends: the kept ones are distinct ends of v
  rings.clear();
  circles.clear();
  cutEnds.clear();
  cutPts.clear();
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t end = memoEnds[b + i];
    const StrutGeo& s = sg[end >> 1];
    circles.push_back({end, (end & 1) ? s.a + s.d * s.L : s.a, s.d, (end & 1) ? s.rb : s.ra});
    const double offMin = std::max(0.25 * s.R, opt.ringMargin * s.R);  // not cut: as gather
    rings.push_back({end, g.nodes[v], (end & 1) ? -s.d : s.d, s.R, 0, std::min(offMin, kHuge)});
  }
  entry = memoEntry[v];
  return true;
}

// The hull of ipts, and which rings came out as faces: a ring is a face when exactly n - 2
// triangles have only its corners and every polygon edge appears once among them, in the
// direction of an outward face (+d at a strut's a end, -d at its b end). `kept` gets the other
// triangles (and those of bad rings, so the hull stays closed). False if the hull is flat.
bool Solidifier::hullRings(std::vector<uint8_t>& bad) {
  ++st.hulls;
  poll(8.0 * double(ipts.size()));
  st.work += 8.0 * double(ipts.size());
  if (!convexHull(ipts.data(), ipts.size(), hws, tris)) return false;
  const size_t R = rings.size();
  const uint32_t un = uint32_t(n);
  const size_t nRingPts = R * un;
  std::vector<uint64_t>& fwd = scratchMask;
  fwd.assign(R, 0);
  std::vector<uint32_t>& cnt = scratchCount;
  cnt.assign(R, 0);
  bad.assign(R, 0);
  auto ringOf = [&](const std::array<uint32_t, 3>& t) {
    if (t[0] >= nRingPts || t[1] >= nRingPts || t[2] >= nRingPts) return kNone;
    const uint32_t ri = t[0] / un;
    return (t[1] / un == ri && t[2] / un == ri) ? ri : kNone;
  };
  for (const auto& t : tris) {
    const uint32_t ri = ringOf(t);
    if (ri == kNone) continue;
    ++cnt[ri];
    const bool atB = rings[ri].end & 1;
    for (int e = 0; e < 3; ++e) {
      const uint32_t p = t[e] % un, q = t[(e + 1) % 3] % un;
      const uint32_t ef = atB ? q : p, et = atB ? p : q;  // as if at a: edges k -> k+1
      if (et == (ef + 1) % un) {
        const uint64_t bit = uint64_t(1) << ef;
        if (fwd[ri] & bit) bad[ri] = 1;
        fwd[ri] |= bit;
      } else if (ef == (et + 1) % un) {
        bad[ri] = 1;  // a polygon edge the wrong way round
      }
    }
  }
  const uint64_t full = un == 64 ? ~uint64_t(0) : ((uint64_t(1) << un) - 1);
  for (size_t i = 0; i < R; ++i)
    if (cnt[i] != un - 2 || fwd[i] != full) bad[i] = 1;
  kept.clear();
  for (const auto& t : tris) {
    const uint32_t ri = ringOf(t);
    if (ri == kNone || bad[ri]) kept.push_back(t);
  }
  return true;
}

// Hull input point i of the gathered cluster: ring points (n per ring), then node polygons.
V3 Solidifier::localPoint(size_t i) {
  const size_t un = size_t(n), nr = rings.size() * un, nc = circles.size() * un;
  if (i < nr) return endPoint(rings[i / un].end, int(i % un));
  if (i < nr + nc) return nodePoint(circles[(i - nr) / un].end, int((i - nr) % un));
  return cutPts[i - nr - nc];
}

// Emits a cluster's hull with its ring faces removed (recording where each ring's vertices
// are). Returns false when some ring did not come out as a face (that strut end gets its own
// cap), or the hull was flat.
bool Solidifier::emitCluster(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me) {
  uint32_t entry = kNone;
  if (me - mb != 1 || !memoRings(root, entry)) {
    gather(root, members, mb, me);
    entry = canonical(me - mb);
  }
  for (RingSrc& r : rings) r.off = off[r.end];  // settled already
  const uint32_t un = uint32_t(n);
  const size_t R = rings.size();
  const size_t np = (R + circles.size()) * un + cutPts.size();
  if (!cutEnds.empty()) ++st.flushNodes;
  // The grid's origin: the root node, or its projection onto the flush plane when the hull
  // has corners on it, so those stay exactly on an axis-aligned plane.
  const V3 o = cutPts.empty() ? g.nodes[root] : g.nodes[root] - pn * h(g.nodes[root]);
  // Half away from zero, without a branch (x - 0.5 and x + (-0.5) are the same number).
  auto rnd = [](double x) { return int64_t(x + std::copysign(0.5, x)); };
  // endX of a ring's end: a ring of a hull is never a cap (run emits those), so its offset.
  auto ringX = [&](const RingSrc& r) { return (r.end & 1) ? sg[r.end >> 1].L - r.off : r.off; };
  auto snap = [&](V3 p, double inv) {
    const V3 q = (p - o) * inv;
    return IP3{rnd(q.x), rnd(q.y), rnd(q.z)};
  };
  ipts.resize(np);
  std::vector<uint8_t>& bad = scratchBad;
  NodeCache::Entry* ce = entry != kNone ? &cache.entries[entry] : nullptr;
  const std::vector<std::array<uint32_t, 3>>* use = &kept;
  double res = 0;
  // --- a node seen before: the same surface if the points it uses snap to the same grid
  // points (the others are not in the output at all).
  bool hit = false;
  if (ce && ce->hasHull) {
    res = ce->res;
    const double inv = 1 / res;
    hit = true;
    auto same = [&](uint32_t i, size_t j) {
      const IP3 &a = ipts[i], &b = ce->usedPts[j];
      return a.x == b.x && a.y == b.y && a.z == b.z;
    };
    // Every ring point is used, so the first R n used points are the ring points in order.
    pts.resize(un);
    for (size_t r = 0; r < R && hit; ++r) {
      polygonAt(sg[rings[r].end >> 1], ringX(rings[r]), cs.data(), sn.data(), n, pts.data());
      for (uint32_t k = 0; k < un && hit; ++k) {
        const uint32_t i = uint32_t(r) * un + k;
        ipts[i] = snap(pts[k], inv);
        hit = same(i, i);
      }
    }
    for (size_t j = R * un; j < ce->used.size() && hit; ++j) {
      const uint32_t i = ce->used[j];
      ipts[i] = snap(localPoint(i), inv);
      hit = same(i, j);
    }
  }
  if (hit) {
    ++st.hullsReused;
    use = &ce->kept;
    bad.assign(ce->bad.begin(), ce->bad.end());
  } else {
    // --- snap every point to the hull's integer grid: origin at the root node, a power-of-two
    // step giving 2^23..2^24 steps over the extent (so identical nodes snap identically).
    pts.resize(np);
    for (size_t r = 0; r < R; ++r)
      polygonAt(sg[rings[r].end >> 1], ringX(rings[r]), cs.data(), sn.data(), n, &pts[r * un]);
    for (size_t c = 0; c < circles.size(); ++c) {
      const uint32_t end = circles[c].end;
      const StrutGeo& s = sg[end >> 1];
      polygonAt(s, (end & 1) ? s.L : 0.0, cs.data(), sn.data(), n, &pts[(R + c) * un]);
    }
    std::copy(cutPts.begin(), cutPts.end(), pts.begin() + (R + circles.size()) * un);
    double E = 0;
    for (size_t i = 0; i < np; ++i)
      E = std::max({E, std::fabs(pts[i].x - o.x), std::fabs(pts[i].y - o.y), std::fabs(pts[i].z - o.z)});
    res = E > 0 ? std::ldexp(1.0, std::ilogb(E) + 1 - 24) : 1;
    for (size_t i = 0; i < np; ++i) ipts[i] = snap(pts[i], 1 / res);
    if (!hullRings(bad)) return false;  // flat: nothing to hull; every strut end gets its own cap
    if (ce && !ce->hasHull) {
      ce->hasHull = true;
      ce->res = res;
      ce->kept = kept;
      ce->bad = bad;
      std::vector<uint8_t>& usedMark = scratchUsed;
      usedMark.assign(np, 0);
      for (uint32_t i = 0; i < R * un; ++i) usedMark[i] = 1;
      for (const auto& t : kept) usedMark[t[0]] = usedMark[t[1]] = usedMark[t[2]] = 1;
      for (uint32_t i = 0; i < np; ++i)
        if (usedMark[i]) ce->used.push_back(i), ce->usedPts.push_back(ipts[i]);
    }
  }
  bool anyBad = false;
  for (size_t i = 0; i < R; ++i) anyBad |= bad[i] != 0;
  const size_t firstV = out.V.size();
  // --- emit: good rings' vertices first, consecutively, then the other corners on demand.
  auto snapped = [&](size_t i) { return o + V3(double(ipts[i].x), double(ipts[i].y), double(ipts[i].z)) * res; };
  localToGlobal.assign(np, kNone);
  for (size_t i = 0; i < R; ++i) {
    if (bad[i]) continue;
    ringBase[rings[i].end] = uint32_t(out.V.size());
    for (uint32_t k = 0; k < un; ++k) {
      localToGlobal[i * un + k] = uint32_t(out.V.size());
      out.V.push_back(snapped(i * un + k));
    }
  }
  auto global = [&](uint32_t i) {
    uint32_t& gi = localToGlobal[i];
    if (gi == kNone) {
      gi = uint32_t(out.V.size());
      out.V.push_back(snapped(i));
    }
    return gi;
  };
  for (const auto& t : *use) {
    // Three scalars, not an array filled by index: storing its elements one by one and copying
    // it whole stalled store-to-load forwarding (a fifth of this function's time).
    const uint32_t a = global(t[0]), b = global(t[1]), c = global(t[2]);
    out.F.push_back({a, b, c});
  }
  if (wantBounds && out.V.size() > firstV) {
    // The hull's ball: about the node (the merged hull's box centre), through its farthest
    // vertex, enlarged by a relative 1e-9 (the vertices are the hull's snapped corners).
    V3 c = g.nodes[root];
    if (me - mb > 1) {
      Box b;
      for (size_t i = firstV; i < out.V.size(); ++i) b.add(out.V[i]);
      c = (b.min + b.max) * 0.5;
    }
    double r2 = 0;
    for (size_t i = firstV; i < out.V.size(); ++i) {
      const V3 q = out.V[i] - c;
      r2 = std::max(r2, dot(q, q));
    }
    const double r = std::sqrt(r2);
    st.nodeBounds.push_back({c, r * (1 + 1e-9) + 1e-12 * (std::fabs(c.x) + std::fabs(c.y) + std::fabs(c.z))});
  }
  return !anyBad;
}

}  // namespace gk::solidify_detail
