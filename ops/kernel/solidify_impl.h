// solidify_impl.h: solidify's working state (Solidifier), shared by its files: solidify.cpp
// (the graph, clusters and the run), solidify_nodes.cpp (ring offsets, node hulls, caps) and
// solidify_union.cpp (clusters joined by the union of their pieces).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "convex_union.h"
#include "hull3.h"
#include "joint_union.h"
#include "lattice_graph.h"
#include "solidify.h"

namespace gk::solidify_detail {
constexpr uint32_t kNone = 0xFFFFFFFFu;
constexpr double kHuge = 1e30;
// Junctions (valence >= 2) a merged hull may hold; see Solidifier::run and joinTouchingEnds.
constexpr uint32_t kMaxJunctions = 8;
// Times solidify makes the clusters, marking more nodes as unions each time (see
// Solidifier::run); the last time every node is marked. Each pass grows the marks by about a
// layer of hulls: the 10 mm frames with 1.5 mm struts settle within 8 passes, the mug at 4 mm
// cells within 13. Marking every node turns every merged hull of the half into a union, far
// from where hulls failed too: a pin's pad, whose flat face on the parting plane the union's
// grid then leaves too small for its socket (at 3 passes the amphora lost its pins so).
constexpr int kMaxZonePasses = 16;
// Nodes a hull may gather by joining touching ends (joinTouchingEnds). Dangling ends do not
// count as junctions, so without this a block of parallel struts closer than their radii
// joined end to end into one hull: 1100 struts took 5.3 s in the offsets (quadratic in the
// rings, up to 400 sweeps), 4100 took 59 s.
constexpr uint32_t kMaxClusterNodes = 16;

// A strut's geometry: from node a along unit d for length L, radius ra at a and rb at b, and
// the polygon frame (u, v, d) right-handed, built as prism() builds it.
struct StrutGeo {
  V3 a, d, u, v;
  double L, ra, rb, R;  // R = max(ra, rb): the radius every clearance test uses
  double radiusAt(double x) const { return ra + (rb - ra) * (x / L); }
};

inline StrutGeo strutGeo(V3 a, V3 b, double ra, double rb) {
  StrutGeo s;
  s.a = a;
  V3 d = b - a;
  s.L = norm(d);
  s.d = d / s.L;
  perpendicularFrame(s.d, s.u, s.v);
  s.ra = ra;
  s.rb = rb;
  s.R = std::max(ra, rb);
  return s;
}

// A ring that must become a face of its cluster's hull: strut end `end` (2 * strut + e) at
// node position `node`, pointing away from the node along `d`, at offset `off` from it.
struct RingSrc {
  uint32_t end;
  V3 node, d;
  double R, off, offMin;
};
// A fixed circle inside a hull (an internal strut's end polygon): centre, axis, radius.
struct CircleSrc {
  uint32_t end;
  V3 c, a;
  double R;
};

// Nodes with the same strut layout (directions to 2^-20, ends, radii) share their ring offsets
// (safe: a ring keeps a clearance of the margin, far more than such a change of direction
// moves anything), and, when their snapped hull input is identical too, their hull: an exact
// reuse, since the hull is a function of that input.
struct NodeCache {
  struct Entry {
    std::vector<int64_t> key;  // per ring, in canonical order: direction (quantized), end, radius
    std::vector<double> off;   // ring offsets, canonical order
    bool hasHull = false;
    double res = 0;                             // grid step of the snapped points
    std::vector<uint32_t> used;                 // hull input points the surface uses: rings, then others
    std::vector<IP3> usedPts;                   // their snapped coordinates
    std::vector<std::array<uint32_t, 3>> kept;  // hull triangles that stay (ring faces removed)
    std::vector<uint8_t> bad;                   // rings that did not come out as faces
  };
  static constexpr size_t kMaxEntries = 4096;
  std::vector<Entry> entries;
  std::vector<uint32_t> chain;                  // next entry with the same hash bucket
  std::unordered_map<uint64_t, uint32_t> head;  // hash -> first entry
  uint32_t find(const std::vector<int64_t>& key, uint64_t h) const {
    auto it = head.find(h);
    for (uint32_t i = it == head.end() ? kNone : it->second; i != kNone; i = chain[i])
      if (entries[i].key == key) return i;
    return kNone;
  }
  uint32_t insert(const std::vector<int64_t>& key, uint64_t h) {
    if (entries.size() >= kMaxEntries) return kNone;
    const uint32_t id = uint32_t(entries.size());
    entries.emplace_back();
    entries.back().key = key;
    auto [it, fresh] = head.try_emplace(h, id);
    chain.push_back(fresh ? kNone : it->second);
    it->second = id;
    return id;
  }
};

struct Solidifier {
  const LatticeGraph& g;
  const SolidifyOptions& opt;
  SolidifyStats st;
  int n = 0;
  std::vector<double> cs, sn;      // cos, sin of the ring angles
  std::vector<StrutGeo> sg;        // per strut
  std::vector<double> off;         // per strut end: ring offset from its node
  std::vector<uint8_t> cut;        // per strut end: its polygon at the node crosses the flush
                                   // plane, so the hull uses the strut clipped to the kept side
  std::vector<uint32_t> csize;     // per cluster root: number of nodes
  std::vector<uint32_t> jsize;     // per cluster root: number of junctions (valence >= 2)
  std::vector<uint8_t> detached;   // per strut: its own closed prism, in no cluster (see run)
  std::vector<uint32_t> parent;    // clusters: union-find over nodes
  std::vector<uint32_t> ringBase;  // per strut end: first of its ring's n vertices in the mesh
  std::vector<uint8_t> unionRoot;  // per cluster root: joined by the union of its pieces
                                   // (solidify_union.cpp), not by one hull
  std::vector<uint8_t> hullOnly;   // per cluster root: the union's offsets did not settle, so
                                   // the cluster is one hull as before (bounded, may detach)
  std::vector<double> offBase;     // per strut end: its node's own ring offset (the node alone)
  bool hasPlane = false;
  bool wantBounds = false;  // fill st.nodeBounds
  bool alone = false;       // gather(): one node of union cluster aloneRoot, its struts
  uint32_t aloneRoot = 0;   // out of the cluster outgoing (baseOffsets)
  V3 pn, p0;                // flush plane: unit normal, point
  double sigma = 0;         // the frame's side of it: sigma * h >= 0 is kept
  double sinFlush = 0;
  Mesh out;

  // Scratch for one cluster (kept between clusters: no allocation per node).
  std::vector<RingSrc> rings;
  std::vector<CircleSrc> circles;  // node polygons that are circles (perpendicular)
  std::vector<uint32_t> cutEnds;   // strut ends whose node polygon is clipped by the plane
  std::vector<V3> cutPts;          // their clipped corners
  std::vector<V3> pts;
  std::vector<IP3> ipts;
  std::vector<uint32_t> localToGlobal;
  std::vector<std::array<uint32_t, 3>> tris;
  HullWorkspace hws;
  std::vector<uint64_t> scratchMask;
  std::vector<uint32_t> scratchCount;
  std::vector<uint8_t> scratchBad, scratchUsed;
  std::vector<std::array<uint32_t, 3>> kept;
  std::vector<int64_t> key;
  std::vector<uint32_t> perm;
  std::vector<RingSrc> ringTmp;
  std::vector<CircleSrc> circleTmp;
  NodeCache cache;
  std::vector<uint32_t> memoEntry;  // per node: its cache entry when clusterOffsets last saw it
                                    // alone and cacheable, else kNone (see emitCluster)
  std::vector<uint32_t> memoEnds;   // per node, from adjStart: its ring ends in canonical order
  std::vector<std::array<int64_t, 5>> desc;
  uint64_t keyHash = 0;

  Solidifier(const LatticeGraph& g_, const SolidifyOptions& o) : g(g_), opt(o) {}

  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  uint32_t otherNode(uint32_t end) const {
    const auto& s = g.struts[end >> 1];
    return (end & 1) ? s.a : s.b;
  }
  uint32_t nodeOf(uint32_t end) const {
    const auto& s = g.struts[end >> 1];
    return (end & 1) ? s.b : s.a;
  }
  double h(V3 p) const { return dot(p - p0, pn); }

  V3 ringPoint(const StrutGeo& s, double x, int k) const {
    return s.a + s.d * x + (s.u * cs[k] + s.v * sn[k]) * s.radiusAt(x);
  }
  // True when strut s can be cut by the plane: steep enough, and its radius changes slowly
  // enough that every generator line crosses the plane like the axis does.
  bool flushable(const StrutGeo& s) const {
    const double dn = dot(s.d, pn);
    if (std::fabs(dn) < sinFlush) return false;
    const double slope = std::fabs(s.rb - s.ra) / s.L;
    return slope < 0.5 * std::fabs(dn);
  }
  // A cap end: a dangling end alone in its cluster and clear of the plane: its ring is its
  // node polygon, closed by a flat cap.
  bool isCap(uint32_t end) {
    const uint32_t v = nodeOf(end);
    return g.valence(v) == 1 && csize[find(v)] == 1 && !cut[end] && !detached[end >> 1];
  }
  // Axial position (from the strut's a) of the ring at strut end `end`.
  double endX(uint32_t end) {
    const StrutGeo& s = sg[end >> 1];
    if (isCap(end)) return (end & 1) ? s.L : 0.0;
    return (end & 1) ? s.L - off[end] : off[end];
  }
  // Vertex k of strut end `end`'s ring (which a sleeve joins).
  V3 endPoint(uint32_t end, int k) { return ringPoint(sg[end >> 1], endX(end), k); }
  // Vertex k of the strut's polygon at its node.
  V3 nodePoint(uint32_t end, int k) const {
    const StrutGeo& s = sg[end >> 1];
    return ringPoint(s, (end & 1) ? s.L : 0.0, k);
  }
  // Point of generator k of strut end `end` at axial distance x from its node.
  V3 genPoint(uint32_t end, double x, int k) const {
    const StrutGeo& s = sg[end >> 1];
    return ringPoint(s, (end & 1) ? s.L - x : x, k);
  }
  // The corners near its node of strut end `end` clipped to the kept side of the plane (the
  // exact clip of its prism, so nothing reaches past the strut): the polygon's kept corners,
  // where its edges cross the plane, and where the other generators cross into the kept side
  // (within the strut). Appends them to out; returns the largest such crossing distance from
  // the node (kHuge if some generator never reaches the kept side within the strut).
  double clippedNodePoints(uint32_t end, std::vector<V3>& out) const {
    const StrutGeo& s = sg[end >> 1];
    const double tol = g.tolerance;
    double far = 0;
    auto onPlane = [&](V3 p) { return p - pn * h(p); };
    double h0prev = 0, h0first = 0;
    V3 pprev;
    for (int k = 0; k <= n; ++k) {
      const int kk = k % n;
      const V3 p = genPoint(end, 0, kk);
      const double h0 = k < n ? sigma * h(p) : h0first;
      if (k < n) {
        if (h0 >= -tol) {
          out.push_back(std::fabs(h0) <= tol ? onPlane(p) : p);
        } else {
          const double hL = sigma * h(genPoint(end, s.L, kk));
          if (hL > tol) {
            const double x = s.L * (-h0) / (hL - h0);
            out.push_back(onPlane(genPoint(end, x, kk)));
            far = std::max(far, x);
          } else {
            far = kHuge;
          }
        }
      }
      if (k > 0 && (h0 >= -tol) != (h0prev >= -tol) && std::fabs(h0 - h0prev) > 0) {
        const double t = h0prev / (h0prev - h0);
        out.push_back(onPlane(pprev + (p - pprev) * t));
      }
      if (k == 0) h0first = h0;
      h0prev = h0;
      pprev = p;
    }
    return far;
  }

  void run(const Lines& segs);
  void gather(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me);
  bool offsets();
  double need(size_t i) const;
  bool emitCluster(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me);
  uint32_t canonical(size_t members);
  void join(uint32_t a, uint32_t b, std::vector<uint8_t>& dirty) {
    a = find(a), b = find(b);
    if (a == b) return;
    parent[std::max(a, b)] = std::min(a, b);
    csize[std::min(a, b)] += csize[std::max(a, b)];
    jsize[std::min(a, b)] += jsize[std::max(a, b)];
    dirty[std::min(a, b)] = 1;
  }
  void joinTouchingEnds(std::vector<uint8_t>& dirty);
  void clusterOffsets(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me, uint8_t& failed);
  bool hullRings(std::vector<uint8_t>& bad);
  // Stops the work once it passes opt.maxWork (extra: work about to be done).
  void poll(double extra = 0) const {
    if (opt.maxWork > 0 && st.work + extra > opt.maxWork) throw WorkLimitError("solidify: over its work limit");
  }
  V3 localPoint(size_t i);
  bool memoRings(uint32_t v, uint32_t& entry);
  void emitCap(uint32_t end);
  uint32_t emitRing(uint32_t end);

  // --- exact joints (solidify_joints.cpp, SolidifyJoints::exact)
  std::vector<double> ringX;         // per strut end: its ring's distance from its node
  std::vector<uint32_t> ringPool;    // the rings' loops, vertex indices into out
  std::vector<uint32_t> ringAt;      // per strut end: its loop's start in ringPool
  std::vector<uint32_t> ringLen;     // per strut end: its loop's length
  std::vector<uint16_t> ringCorner;  // per strut end, n each: where corner k is in its loop
  std::vector<uint32_t> chA, chB;    // scratch: one side's chains
  std::vector<uint8_t> endJoined;    // per node: a dangling end joined to a cluster it touches
  std::unordered_multimap<uint32_t, std::pair<double, double>> dupOf;  // kept strut -> dropped radii
  void runExact(const Lines& segs);
  void findDuplicates(const Lines& segs, std::vector<uint8_t>& dirty);
  void strutPairs(std::vector<std::pair<uint32_t, uint32_t>>& pairs);
  void pairNeeds(uint32_t i, uint32_t j, std::vector<uint8_t>& dirty);
  bool emitExact(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me, ConvexUnionCache& cache);

  // --- clusters joined by the union of their pieces (solidify_union.cpp)
  struct UPiece {  // a piece's capsule (segment a-b, radius R) and the circles it is the hull of
    V3 a, b;
    double R;
    uint32_t c0, c1;  // range in uCircles
    int ring;         // the outgoing ring whose stub this is, or -1
  };
  std::vector<CircleSrc> uCircles;
  std::vector<UPiece> uPieces;
  std::vector<uint32_t> uRings;  // outgoing strut ends of the cluster
  std::vector<ConvexPiece> uConvex;
  std::vector<uint32_t> uCand, uCandStart;  // per ring, the pieces that may come near it
  std::vector<Box> uBoxes;
  void unionCandidates();
  std::vector<UnionCut> uCuts;
  void baseOffsets(uint32_t v, uint32_t root);
  void unionGather(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me);
  bool nearAxis(const UPiece& p, uint32_t end) const;
  bool unionOffsets(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me);
  bool emitUnion(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me);
  void frustumPiece(uint32_t strut, double x0, double x1, bool flush, ConvexPiece& p) const;
  bool nodePiece(uint32_t v, ConvexPiece& p);
};

}  // namespace gk::solidify_detail
