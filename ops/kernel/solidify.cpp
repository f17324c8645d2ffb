// solidify.cpp: a frame's graph as strut geometry, its clusters (nodes joined across struts too
// short for two rings), the emission of node hulls, unions and sleeves; loose-piece removal.
#include "solidify.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "solidify_impl.h"
#include "solidify_exact.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gk {

using namespace solidify_detail;

namespace {

// Asks the kernel to back a large output buffer with huge pages: the mesh of a big frame is
// tens of MB, and first touching it page by page costs more than building it.
template <class T>
void adviseHugePages(std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const size_t bytes = v.capacity() * sizeof(T);
  if (bytes < (size_t(8) << 20)) return;
  const uintptr_t huge = uintptr_t(2) << 20;
  const uintptr_t b = (uintptr_t(v.data()) + huge - 1) & ~(huge - 1), e = (uintptr_t(v.data()) + bytes) & ~(huge - 1);
  if (e > b) (void)madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

}  // namespace

void Solidifier::run(const Lines& segs) {
  const uint32_t NN = uint32_t(g.nodes.size()), NS = uint32_t(g.struts.size());
  n = opt.sides;
  cs.resize(n);
  sn.resize(n);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    cs[k] = std::cos(a);
    sn[k] = std::sin(a);
  }
  hasPlane = opt.flushPlane != nullptr;
  if (hasPlane) {
    const double nl = norm(opt.flushPlane->normal);
    if (!(nl > 0) || !std::isfinite(nl)) throw GeomError("solidify: the flush plane's normal must be non-zero");
    pn = opt.flushPlane->normal / nl;
    p0 = opt.flushPlane->point;
    sinFlush = std::sin(std::clamp(opt.minFlushAngle, 0.1, 89.0) * std::numbers::pi / 180);
  }

  // --- strut geometry and radii
  sg.clear();
  sg.reserve(NS);  // filled in order, not zeroed first (6 MB at 100k struts)
  for (uint32_t i = 0; i < NS; ++i) {
    const auto& s = g.struts[i];
    const Seg& in = segs[s.seg];
    const double ra = in.ra > 0 ? in.ra : opt.radius, rb = in.rb > 0 ? in.rb : opt.radius;
    if (!(ra > 0) || !(rb > 0) || !std::isfinite(ra) || !std::isfinite(rb))
      throw GeomError("solidify: strut radius must be positive (segment " + std::to_string(s.seg) + ")");
    sg.push_back(strutGeo(g.nodes[s.a], g.nodes[s.b], ra + (rb - ra) * s.t0, ra + (rb - ra) * s.t1));
  }
  off.assign(2 * size_t(NS), 0);
  cut.assign(2 * size_t(NS), 0);
  for (uint32_t v = 0; v < NN; ++v) {
    const size_t val = g.valence(v);
    if (val >= 2) ++st.nodes;
    if (val == 1) ++st.ends;
  }
  if (hasPlane) {
    // The kept side is the side the frame is on; strut ends whose polygon crosses the plane
    // are clipped to it.
    double side = 0;
    for (uint32_t i = 0; i < NS; ++i) side += h(sg[i].a) + h(sg[i].a + sg[i].d * sg[i].L);
    sigma = side > 0 ? 1 : (side < 0 ? -1 : 0);
    if (sigma != 0)
      for (uint32_t i = 0; i < NS; ++i) {
        const StrutGeo& s = sg[i];
        if (!flushable(s) || sigma * h(s.a + s.d * (0.5 * s.L)) <= 0) continue;
        for (uint32_t e = 0; e < 2; ++e) {
          // A polygon whose centre is farther than its radius on the kept side is not cut.
          if (sigma * h(e ? s.a + s.d * s.L : s.a) > 1.000001 * (e ? s.rb : s.ra)) continue;
          double lowest = kHuge;
          for (int k = 0; k < n; ++k) lowest = std::min(lowest, sigma * h(nodePoint(2 * i + e, k)));
          if (lowest >= -g.tolerance) continue;
          cut[2 * i + e] = 1;
          if (g.valence(e ? g.struts[i].b : g.struts[i].a) == 1) ++st.flushEnds;
        }
      }
  }

  if (opt.joints == SolidifyJoints::exact) return runExact(segs);

  // --- clusters: start with one per node, join dangling ends that touch other struts, then
  // the offsets of every cluster; merge across too-short struts below.
  parent.resize(NN);
  csize.assign(NN, 1);
  jsize.resize(NN);
  for (uint32_t v = 0; v < NN; ++v) jsize[v] = g.valence(v) >= 2;
  detached.assign(NS, 0);
  for (uint32_t v = 0; v < NN; ++v) parent[v] = v;
  std::vector<uint32_t> members(NN), mstart(NN + 1), single(1);
  std::vector<uint8_t> dirty(NN, 0), failed(NN, 0);
  joinTouchingEnds(dirty);
  auto groupMembers = [&]() {
    std::fill(mstart.begin(), mstart.end(), 0);
    for (uint32_t v = 0; v < NN; ++v) ++mstart[find(v) + 1];
    for (uint32_t v = 0; v < NN; ++v) mstart[v + 1] += mstart[v];
    std::vector<uint32_t> at(mstart.begin(), mstart.end() - 1);
    for (uint32_t v = 0; v < NN; ++v) members[at[find(v)]++] = v;
  };
  groupMembers();
  for (uint32_t r = 0; r < NN; ++r) {
    if (find(r) != r) continue;
    if (csize[r] > 1) {
      dirty[r] = 0;
      clusterOffsets(r, members, mstart[r], mstart[r + 1], failed[r]);
    } else if (g.valence(r) >= 2 || (g.valence(r) == 1 && cut[g.adj[g.adjStart[r]]])) {
      single[0] = r;
      clusterOffsets(r, single, 0, 1, failed[r]);
    }
  }
  // Nodes joined across a strut too short for two rings make a cluster. While a cluster stays
  // within kMaxJunctions junctions it is one hull, its rings clearing all of it, as before (so
  // a frame where that serves comes out as before, at its speed). A join that would pass that
  // makes the cluster the union of its pieces instead (solidify_union.cpp), whose rings only
  // clear the pieces near their own strut: so a union grows only where its struts are short or
  // its pieces come near a strut, never by its own size (one hull over the cluster needed rings
  // clearing the whole cluster, which made more struts too short: at 4 mm cells, radius 0.75,
  // one hull of 2500 nodes on Nefertiti). With opt.hullClusters off every cluster is a union.
  // A union whose offsets do not settle (struts overlapping along their length) is one hull as
  // before (hullOnly), bounded by kMaxJunctions junctions; past that a too-short strut is
  // detached: its own closed prism, overlapping the hulls at its ends.
  // Where a hull would pass kMaxJunctions, the nodes of the two clusters are marked (uzone) and
  // the clusters are made again from the start: marked nodes join as unions only (joining a
  // union to a hull first would let it swallow the hull, rings and all, and grow across the
  // frame: 53 mm on the Nefertiti test).
  const std::vector<uint32_t> parent0 = parent, csize0 = csize, jsize0 = jsize;
  const std::vector<double> off0 = off;
  const std::vector<uint8_t> failed0 = failed, dirty0 = dirty;
  const SolidifyStats st0 = st;
  std::vector<uint8_t> uzone(NN, !opt.hullClusters), uz(NN);
  offBase.assign(2 * size_t(NS), 0);
  // Offsets of the clusters changed since the last call: unions where they settle.
  auto settle = [&]() {
    for (uint32_t r = 0; r < NN; ++r) {
      if (!dirty[r] || find(r) != r) continue;
      dirty[r] = 0;
      if (unionRoot[r] && unionOffsets(r, members, mstart[r], mstart[r + 1])) {
        failed[r] = 0;
        continue;
      }
      if (unionRoot[r]) unionRoot[r] = 0, hullOnly[r] = 1;
      clusterOffsets(r, members, mstart[r], mstart[r + 1], failed[r]);
    }
  };
  for (int pass = 0;; ++pass) {
    unionRoot.assign(NN, 0);
    hullOnly.assign(NN, 0);
    if (pass > 0) {
      parent = parent0, csize = csize0, jsize = jsize0, off = off0, failed = failed0, dirty = dirty0;
      st = st0;
      std::fill(detached.begin(), detached.end(), 0);
      groupMembers();
    }
    for (uint32_t v = 0; v < NN; ++v) uz[v] = 0;
    for (uint32_t v = 0; v < NN; ++v) uz[find(v)] |= uzone[v];
    bool any = false;
    for (uint32_t r = 0; r < NN; ++r)  // ends joined to a marked node they touch: unions too
      if (find(r) == r && csize[r] > 1 && uz[r]) unionRoot[r] = dirty[r] = 1, any = true;
    if (any) settle();
    bool again = false;
    for (int round = 0; round < 100000; ++round) {
      bool merged = false;
      for (uint32_t i = 0; i < NS; ++i) {
        if (detached[i]) continue;
        const uint32_t A = find(g.struts[i].a), B = find(g.struts[i].b);
        if (A == B) continue;
        if (endX(2 * i + 1) - endX(2 * i) >= 0.05 * sg[i].R) continue;  // room for a sleeve
        const bool over = jsize[A] + jsize[B] > kMaxJunctions;
        const bool hull = hullOnly[A] || hullOnly[B];
        if (hull && over) {
          detached[i] = 1;
          dirty[A] = dirty[B] = 1;
          ++st.detachedStruts;
        } else if (!hull && (uz[A] != 1 || uz[B] != 1) && (over || uz[A] || uz[B])) {
          // A hull past kMaxJunctions, or a hull meeting a marked cluster: marked, made again.
          if (uz[A] != 1) uz[A] = 2;
          if (uz[B] != 1) uz[B] = 2;
          again = true;
        } else if (again) {
          continue;
        } else {
          const bool uni = !hull && (uz[A] == 1 || uz[B] == 1);
          join(A, B, dirty);
          unionRoot[find(A)] = uni;
          hullOnly[find(A)] = hull;
          uz[find(A)] = uz[A] | uz[B];
        }
        merged = true;
      }
      if (!merged || again) break;
      groupMembers();
      settle();
    }
    if (!again) break;
    for (uint32_t v = 0; v < NN; ++v)
      if (uz[find(v)] == 2 || pass + 2 >= kMaxZonePasses) uzone[v] = 1;
  }
  groupMembers();

  // --- emit: cluster hulls and caps, then the sleeves
  ringBase.assign(2 * size_t(NS), kNone);
  out.V.reserve(size_t(NS) * 3 * n);
  out.F.reserve(size_t(NS) * 5 * n);
  adviseHugePages(out.V);
  adviseHugePages(out.F);
  for (uint32_t r = 0; r < NN; ++r) {
    if (find(r) != r || mstart[r + 1] == mstart[r]) continue;
    const size_t sz = mstart[r + 1] - mstart[r];
    if (sz == 1 && g.valence(r) == 0) continue;
    if (st.detachedStruts) {  // a cluster left with no strut (all detached) has no hull
      bool live = false;
      for (size_t q = mstart[r]; q < mstart[r + 1] && !live; ++q)
        for (uint32_t x = g.adjStart[members[q]]; x < g.adjStart[members[q] + 1] && !live; ++x)
          live = !detached[g.adj[x] >> 1];
      if (!live) continue;
    }
    if (sz == 1 && g.valence(r) == 1 && isCap(g.adj[g.adjStart[r]])) {
      emitCap(g.adj[g.adjStart[r]]);
      continue;
    }
    if (sz > 1) st.mergedNodes += sz;
    if (unionRoot[r] && emitUnion(r, members, mstart[r], mstart[r + 1])) continue;
    // A union past what one hull may join does not collapse into one (its bound would take the
    // clearance of the whole lattice): refused, with what to change.
    if (unionRoot[r] && sz > kMaxJunctions + 1) {
      Box b;
      for (size_t q = mstart[r]; q < mstart[r + 1]; ++q) b.add(g.nodes[members[q]]);
      const V3 e = b.size();
      char msg[400];
      std::snprintf(msg, sizeof msg,
                    "solidify: %zu nodes joined by struts too short for a sleeve (a cluster of %.0f x %.0f x %.0f) "
                    "could not be meshed as one union (no grid within its limit gave one clean loop at each ring); "
                    "use a larger cell or a smaller strut radius",
                    sz, e.x, e.y, e.z);
      throw GeomError(msg);
    }
    const bool clean = emitCluster(r, members, mstart[r], mstart[r + 1]);
    if (failed[r] || !clean) ++st.fallbackNodes;
  }
  for (uint32_t i = 0; i < NS; ++i) {
    if (find(g.struts[i].a) == find(g.struts[i].b)) continue;
    uint32_t A = ringBase[2 * i], B = ringBase[2 * i + 1];
    if (detached[i]) {  // the strut's own prism, node to node, capped at both ends
      const StrutGeo& s = sg[i];
      A = uint32_t(out.V.size());
      B = A + uint32_t(n);
      for (int k = 0; k < n; ++k) out.V.push_back(ringPoint(s, 0, k));
      for (int k = 0; k < n; ++k) out.V.push_back(ringPoint(s, s.L, k));
      for (uint32_t k = 1; k + 1 < uint32_t(n); ++k) {
        out.F.push_back({A, A + k + 1, A + k});
        out.F.push_back({B, B + k, B + k + 1});
      }
    }
    if (A == kNone) A = emitRing(2 * i);  // a fallback end: its own cap
    if (B == kNone) B = emitRing(2 * i + 1);
    for (uint32_t k = 0; k < uint32_t(n); ++k) {
      const uint32_t k1 = (k + 1) % uint32_t(n);
      out.F.push_back({A + k, A + k1, B + k1});
      out.F.push_back({A + k, B + k1, B + k});
    }
  }
  // Pieces: connected through struts and through shared hulls (joined ends join pieces).
  for (uint32_t i = 0; i < NS; ++i) {
    const uint32_t A = find(g.struts[i].a), B = find(g.struts[i].b);
    if (A != B) parent[std::max(A, B)] = std::min(A, B);
  }
  for (uint32_t v = 0; v < NN; ++v) st.pieces += g.valence(v) > 0 && find(v) == v;
  st.struts = NS;
  st.crossings = g.crossings;
  st.tolerance = g.tolerance;
}

// Dangling ends that touch another strut: a strut ending (after carving or eroding) just short
// of a node, or next to another strut, would overlap it with its cap. An end closer to another
// strut's axis than the sum of their radii is hulled together with that strut's nearer node
// (with every such strut's, so ends around one eroded node all join one hull).
// Candidates come from a grid of nodes with cells about a strut long; struts longer than two
// cells are only found near their end nodes. Contacts too far from any node to join are
// counted in st.clashes.
void Solidifier::joinTouchingEnds(std::vector<uint8_t>& dirty) {
  const uint32_t NN = uint32_t(g.nodes.size()), NS = uint32_t(g.struts.size());
  size_t dangling = 0;
  for (uint32_t v = 0; v < NN; ++v) dangling += g.valence(v) == 1;
  if (dangling == 0 || NS < 2) return;
  std::vector<double> lens(NS);
  double Rmax = 0;
  for (uint32_t i = 0; i < NS; ++i) lens[i] = sg[i].L, Rmax = std::max(Rmax, sg[i].R);
  std::nth_element(lens.begin(), lens.begin() + NS * 9 / 10, lens.end());
  const double c = std::max(lens[NS * 9 / 10], 4 * Rmax);
  // Nodes sorted by cell, in two grids: cells about a strut long (c), to find contacts far
  // along a strut, and cells of 4 Rmax, which hold every node an end can join (the joined node
  // lies within 2 (RE + R) <= 4 Rmax of the end). An end whose coarse neighbourhood holds more
  // than kDenseNodes nodes searches the fine one: the same joins, but contacts far from any
  // node there are not counted as clashes. Without it a block of long parallel struts was
  // quadratic: 20 000 struts of 75 mm, 7.4 s in this loop alone.
  constexpr size_t kDenseNodes = 2048;
  Box bb;
  for (const V3& p : g.nodes) bb.add(p);
  auto key = [](int64_t x, int64_t y, int64_t z) { return uint64_t(x) | (uint64_t(y) << 21) | (uint64_t(z) << 42); };
  // Per node, in the grid's order: its position, its reach (no strut of it comes closer to a
  // point than that point's distance from the node less the reach: the longest L + R of its
  // struts) and its valence, so most nodes are passed over without touching their struts.
  struct NodeAt {
    V3 p;
    double reach;
    uint32_t deg;
  };
  struct Grid {
    double c;
    std::vector<std::pair<uint64_t, uint32_t>> cells;
    std::vector<NodeAt> at;
    int64_t dims[3] = {0, 0, 0};  // with start: cells per axis (coordinates 0 .. dims - 1)
    std::vector<uint32_t> start;  // when the box has few cells: first entry of each, in key order
  };
  std::vector<double> reach(NN, 0);
  for (uint32_t i = 0; i < NS; ++i) {
    const double r = sg[i].L + sg[i].R;
    reach[g.struts[i].a] = std::max(reach[g.struts[i].a], r);
    reach[g.struts[i].b] = std::max(reach[g.struts[i].b], r);
  }
  auto cellOf = [&](const Grid& G, V3 p, int k) { return floorInt((p[k] - bb.min[k]) / G.c) + 1; };
  auto makeGrid = [&](double cell) {
    Grid G{cell, std::vector<std::pair<uint64_t, uint32_t>>(NN), std::vector<NodeAt>(NN)};
    for (uint32_t v = 0; v < NN; ++v)
      G.cells[v] = {key(cellOf(G, g.nodes[v], 0), cellOf(G, g.nodes[v], 1), cellOf(G, g.nodes[v], 2)), v};
    sortByKey(G.cells);
    for (uint32_t i = 0; i < NN; ++i) {
      const uint32_t v = G.cells[i].second;
      G.at[i] = {g.nodes[v], reach[v], uint32_t(g.valence(v))};
    }
    // Cell coordinates run from 1 to floor(extent / c) + 1, and a neighbour one further.
    double cells = 1;
    for (int k = 0; k < 3; ++k) {
      G.dims[k] = floorInt((bb.max[k] - bb.min[k]) / cell) + 3;
      cells *= double(G.dims[k]);
    }
    if (G.dims[0] < (int64_t(1) << 21) && G.dims[1] < (int64_t(1) << 21) && cells <= 4.0 * NN + 65536) {
      G.start.assign(size_t(cells) + 1, 0);
      for (const auto& kv : G.cells) {
        const uint64_t x = kv.first & 0x1FFFFF, y = (kv.first >> 21) & 0x1FFFFF, z = kv.first >> 42;
        ++G.start[x + uint64_t(G.dims[0]) * (y + uint64_t(G.dims[1]) * z) + 1];
      }
      for (size_t i = 1; i < G.start.size(); ++i) G.start[i] += G.start[i - 1];
    }
    return G;
  };
  // The first entry of G at or after cell (x, y, z) in key order.
  auto firstAt = [&](const Grid& G, int64_t x, int64_t y, int64_t z) {
    if (!G.start.empty()) return size_t(G.start[size_t(x + G.dims[0] * (y + G.dims[1] * z))]);
    return size_t(std::lower_bound(G.cells.begin(), G.cells.end(), std::make_pair(key(x, y, z), uint32_t(0))) -
                  G.cells.begin());
  };
  const Grid coarse = makeGrid(c);
  Grid fine;
  const double cf = 4 * Rmax * (1 + 1e-9);
  // No end can be dense when 27 of the fullest cell hold no more than kDenseNodes: then the
  // check is skipped (it cost 54 binary searches an end, the carved bench's base 150 -> 159 ms).
  size_t fullest = 0;
  for (size_t i = 0, j; i < coarse.cells.size(); i = j) {
    for (j = i + 1; j < coarse.cells.size() && coarse.cells[j].first == coarse.cells[i].first;) ++j;
    fullest = std::max(fullest, j - i);
  }
  const bool twoGrids = cf < c && 27 * fullest > kDenseNodes;
  if (twoGrids) fine = makeGrid(cf);
  std::vector<uint32_t> seen(NS, kNone);
  for (uint32_t e = 0; e < NN; ++e) {
    if ((e & 1023) == 0) poll();
    if (g.valence(e) != 1) continue;
    const uint32_t own = g.adj[g.adjStart[e]] >> 1;
    const V3 E = g.nodes[e];
    const double RE = (g.adj[g.adjStart[e]] & 1) ? sg[own].rb : sg[own].ra;
    bool joined = false, far = false;
    const Grid* G = &coarse;
    if (twoGrids) {
      size_t around = 0;
      const int64_t cx = cellOf(coarse, E, 0), cy = cellOf(coarse, E, 1), cz = cellOf(coarse, E, 2);
      for (int64_t z = cz - 1; z <= cz + 1; ++z)
        for (int64_t y = cy - 1; y <= cy + 1; ++y)
          for (int64_t x = cx - 1; x <= cx + 1; ++x) {
            auto r =
                std::lower_bound(coarse.cells.begin(), coarse.cells.end(), std::make_pair(key(x, y, z), uint32_t(0)));
            auto q = std::lower_bound(r, coarse.cells.end(), std::make_pair(key(x, y, z) + 1, uint32_t(0)));
            around += size_t(q - r);
          }
      st.work += 54;
      if (around > kDenseNodes) G = &fine;
    }
    const int64_t cx = cellOf(*G, E, 0), cy = cellOf(*G, E, 1), cz = cellOf(*G, E, 2);
    // The cells x - 1 .. x + 1 of a row have consecutive keys: one search a row.
    for (int64_t z = cz - 1; z <= cz + 1; ++z)
      for (int64_t y = cy - 1; y <= cy + 1; ++y) {
        const uint64_t k1 = key(cx + 1, y, z);
        const size_t i0 = firstAt(*G, cx - 1, y, z);
        for (size_t i = i0; i < G->cells.size() && G->cells[i].first <= k1; ++i) {
          const NodeAt& na = G->at[i];
          st.work += 2 + na.deg;
          // No strut of this node comes within RE + R of E (a relative 1e-9 to spare).
          const V3 dv = na.p - E;
          const double lim = (RE + na.reach) * (1 + 1e-9);
          if (dot(dv, dv) > lim * lim) continue;
          const uint32_t v = G->cells[i].second;
          for (uint32_t q = g.adjStart[v]; q < g.adjStart[v + 1]; ++q) {
            const uint32_t si = g.adj[q] >> 1;
            if (si == own || seen[si] == e) continue;
            seen[si] = e;
            const StrutGeo& s = sg[si];
            const double t = std::clamp(dot(E - s.a, s.d), 0.0, s.L);
            const V3 w = s.a + s.d * t - E;
            const double dmax = (RE + s.R) * (1 + 1e-9);  // radiusAt(t) <= R: most stop here
            if (dot(w, w) > dmax * dmax) continue;
            const double dist = norm(w);
            if (dist >= RE + s.radiusAt(t)) continue;
            // The nearer end node of s: joined if the contact is within reach of it.
            const uint32_t Y = t < 0.5 * s.L ? g.struts[si].a : g.struts[si].b;
            const double dy = norm(g.nodes[Y] - E);
            if (dy > 2 * (RE + s.R)) {
              far = true;
              continue;
            }
            // Chains of touching ends would join one hull across the frame (Nefertiti at 24
            // cells, 2 mm struts: 2318 nodes, and the offsets never finished): past
            // kMaxJunctions (or kMaxClusterNodes) the contact is left as a clash (overlapping caps).
            if (jsize[find(e)] + jsize[find(Y)] > kMaxJunctions ||
                (find(e) != find(Y) && csize[find(e)] + csize[find(Y)] > kMaxClusterNodes)) {
              far = true;
              continue;
            }
            join(e, Y, dirty);
            joined = true;
          }
        }
      }
    if (joined)
      ++st.joinedEnds;
    else if (far)
      ++st.clashes;
  }
}

Mesh solidify(const Lines& segs, const SolidifyOptions& opt, SolidifyStats* stats) {
  if (opt.sides < 3 || opt.sides > 64)
    throw GeomError("solidify: sides must be between 3 and 64, got " + std::to_string(opt.sides));
  if (opt.exactUnion) return solidifyExactUnion(segs, opt, stats);
  double pairs = 0;
  const LatticeGraph g = buildLatticeGraph(segs, opt.nodeTolerance, opt.maxWork, &pairs);
  SolidifyOptions o = opt;  // the graph's work counts against the limit too
  if (o.maxWork > 0) o.maxWork = std::max(1.0, o.maxWork - pairs);
  Solidifier S(g, o);
  S.wantBounds = stats != nullptr;
  S.run(segs);
  if (S.out.V.size() >= size_t(0xFFFFFFFFu)) throw GeomError("solidify: too many vertices for one mesh");
  if (stats) *stats = std::move(S.st);
  return std::move(S.out);
}

std::vector<PieceInfo> framePieces(const Lines& segs, const Box& box, double tol, std::vector<uint32_t>* pieceOfSegment,
                                   double maxWork) {
  const LatticeGraph g = buildLatticeGraph(segs, tol, maxWork);
  std::vector<uint32_t> comp;
  const size_t count = graphComponents(g, comp);
  std::vector<PieceInfo> info(count);
  std::vector<uint32_t> segPiece(segs.size(), kNone);
  for (const auto& s : g.struts) {
    PieceInfo& p = info[comp[s.a]];
    ++p.struts;
    p.bounds.add(g.nodes[s.a]);
    p.bounds.add(g.nodes[s.b]);
    if (segPiece[s.seg] == kNone) {
      segPiece[s.seg] = comp[s.a];
      ++p.segments;
    }
  }
  const double t = g.tolerance;
  auto onFace = [&](V3 p) {
    for (int k = 0; k < 3; ++k)
      if (p[k] < box.min[k] - t || p[k] > box.max[k] + t) return false;
    for (int k = 0; k < 3; ++k)
      if (std::fabs(p[k] - box.min[k]) <= t || std::fabs(p[k] - box.max[k]) <= t) return true;
    return false;
  };
  if (!box.empty())
    for (size_t i = 0; i < segs.size(); ++i)
      if (segPiece[i] != kNone && (onFace(segs[i].a) || onFace(segs[i].b))) info[segPiece[i]].touchesBox = true;
  if (pieceOfSegment) pieceOfSegment->swap(segPiece);
  return info;
}

Lines keepConnected(const Lines& segs, const Box& box, double tol, size_t* removedPieces, size_t* removedStruts,
                    double maxWork) {
  std::vector<uint32_t> piece;
  const std::vector<PieceInfo> info = framePieces(segs, box, tol, &piece, maxWork);
  Lines out;
  out.reserve(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    if (piece[i] != kNone && info[piece[i]].touchesBox) out.push_back(segs[i]);
  size_t rp = 0, rs = 0;
  for (const PieceInfo& p : info)
    if (!p.touchesBox) ++rp, rs += p.struts;
  if (removedPieces) *removedPieces = rp;
  if (removedStruts) *removedStruts = rs;
  return out;
}

}  // namespace gk
