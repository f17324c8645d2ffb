// solidify_union.cpp: clusters of nodes joined by struts too short for two rings, solidified as
// the union of their convex pieces (each node's hull of its strut ends, the short struts whole,
// the outgoing struts up to their rings), meshed by joint_union and cut open at each ring, where
// the strut's sleeve is lofted onto the cut's loop.
#include <numbers>

#include "solidify_impl.h"

namespace gk::solidify_detail {

namespace {

// Grid steps per (smallest) strut radius of a union (radius/2: the struts are polygons of 8 sides
// by default, 7.6 % inside their circle; radius/4 made the unions 3/4 of a 4 mm frame's
// triangles); the next tries take 2 and 3 times as many.
constexpr double kStepsPerRadius = 2;
// How far (grid steps) an outgoing strut's piece runs past its ring, where it is cut open.
constexpr double kExtension = 1.5;
// Grid points a union may use (8 bytes each).
constexpr double kMaxUnionCells = 6e7;
// The cut disc's radius, x the strut radius: just over the strut's own surface.
constexpr double kCutRadius = 1 + 1e-3;
// Gap kept between a union's ring and the other pieces near it, x the radius: a cut's loop
// lies on chords of the grid's surface, up to ~4 % of the radius off the ring at radius/6, and
// must stay behind its neighbours' planes. (Rings at 60 degrees then sit 1.85 radii out:
// octet struts of 3.77 radii, 4 mm cells with 0.75 mm struts, still fit a sleeve.)
constexpr double kUnionMargin = 0.06;

// Distance between segments p0-p1 and q0-q1; cp, cq get the closest points.
double segDistance(V3 p0, V3 p1, V3 q0, V3 q1, V3& cp, V3& cq) {
  const V3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) {
    cp = p0, cq = q0;
    return norm(r);
  }
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), den = a * e - b * b;
      s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0)
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1)
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  cp = p0 + d1 * s, cq = q0 + d2 * t;
  return norm(cp - cq);
}

// An upper bound on how far along unit d (from N) the hull of circles cb[0..nc) reaches within
// distance rho of the line through N along d, found by duality: for any b perpendicular to d,
// max over the hull within the cylinder of d . (p - N) <= h(d - b) + rho |b|, where h is the
// hull's support function (h(w) = max over circles of w . (c - N) + R |w across the circle's
// axis|) and rho |b| the cylinder's; the least such bound is the exact reach (convex in b, so
// golden sections over b's two coordinates find it). Every value tried is a valid bound, so
// the search's accuracy only decides how tight it is. Stops early once a bound falls to `enough`
// (the caller needs no less); returns -kHuge when the bound falls past every circle's reach
// (the hull is clear of the cylinder).
double cylinderReach(V3 N, V3 d, double rho, const CircleSrc* cb, uint32_t nc, double enough) {
  auto h = [&](V3 w) {
    double m = -kHuge;
    const double ww = dot(w, w);
    for (uint32_t c = 0; c < nc; ++c) {
      const double wa = dot(w, cb[c].a);
      m = std::max(m, dot(w, cb[c].c - N) + cb[c].R * std::sqrt(std::max(0.0, ww - wa * wa)));
    }
    return m;
  };
  double best = h(d);  // b = 0: the hull's whole extent along d
  if (best <= enough) return best;
  // b's frame: e1 toward the hull's first circle across d, e2 = d x e1.
  V3 e1 = cb[0].c - N;
  e1 = e1 - d * dot(e1, d);
  if (!(norm(e1) > 1e-12 * (rho + cb[0].R))) {
    V3 t;
    perpendicularFrame(d, e1, t);
  }
  e1 = normalized(e1);
  const V3 e2 = cross(d, e1);
  double low = kHuge;  // the lowest the circles' centres sit: past it the hull is clear
  for (uint32_t c = 0; c < nc; ++c) low = std::min(low, dot(cb[c].c - N, d) - cb[c].R);
  bool done = false;
  auto U = [&](double b1, double b2) {
    if (done) return best;
    const V3 b = e1 * b1 + e2 * b2;
    const double u = h(d - b) + rho * std::sqrt(b1 * b1 + b2 * b2);
    if (u < best) best = u;
    if (best <= enough || best < low) done = true;
    return u;
  };
  constexpr double kG = 0.6180339887498949, kB = 16;
  constexpr int kIters = 32;
  auto golden = [&](auto f, double lo, double hi) {
    double a = hi - kG * (hi - lo), b = lo + kG * (hi - lo), fa = f(a), fb = f(b);
    for (int k = 0; k < kIters && !done; ++k) {
      if (fa < fb)
        hi = b, b = a, fb = fa, a = hi - kG * (hi - lo), fa = f(a);
      else
        lo = a, a = b, fa = fb, b = lo + kG * (hi - lo), fb = f(b);
    }
    return std::min(fa, fb);
  };
  golden([&](double b1) { return golden([&](double b2) { return U(b1, b2); }, -kB, kB); }, -kB, kB);
  return best < low ? -kHuge : best;
}

}  // namespace

// Node v's own ring offsets in offBase: its struts that leave the cluster `root` against each
// other and against all of v's strut polygons, as v's own hull would have them.
void Solidifier::baseOffsets(uint32_t v, uint32_t root) {
  if (g.valence(v) == 0) return;
  const std::vector<uint32_t> one{v};
  uint8_t failed = 0;
  std::vector<double> keep;
  for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) keep.push_back(off[g.adj[x]]);
  alone = true;
  aloneRoot = root;
  clusterOffsets(v, one, 0, 1, failed);
  alone = false;
  for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
    offBase[g.adj[x]] = off[g.adj[x]];
    off[g.adj[x]] = keep[x - g.adjStart[v]];
  }
}

// The cluster's outgoing rings and its pieces as capsules over circles (see UPiece).
void Solidifier::unionGather(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me) {
  uRings.clear();
  uCircles.clear();
  uPieces.clear();
  auto nodeCircle = [&](uint32_t end) {
    const StrutGeo& s = sg[end >> 1];
    return CircleSrc{end, (end & 1) ? s.a + s.d * s.L : s.a, s.d, (end & 1) ? s.rb : s.ra};
  };
  for (size_t q = mb; q < me; ++q) {
    const uint32_t v = members[q];
    UPiece node{g.nodes[v], g.nodes[v], 0, uint32_t(uCircles.size()), 0, -1};
    for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
      const uint32_t end = g.adj[x];
      if (detached[end >> 1]) continue;
      uCircles.push_back(nodeCircle(end));
      node.R = std::max(node.R, uCircles.back().R);
    }
    node.c1 = uint32_t(uCircles.size());
    if (node.c1 > node.c0) uPieces.push_back(node);
    for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
      const uint32_t end = g.adj[x];
      if (detached[end >> 1]) continue;
      const StrutGeo& s = sg[end >> 1];
      if (find(otherNode(end)) == root) {
        if (end & 1) continue;  // internal: once, whole
        const uint32_t c0 = uint32_t(uCircles.size());
        uCircles.push_back(nodeCircle(end));
        uCircles.push_back(nodeCircle(end + 1));
        uPieces.push_back({s.a, s.a + s.d * s.L, s.R, c0, c0 + 2, -1});
      } else {
        const uint32_t c0 = uint32_t(uCircles.size());
        uCircles.push_back(nodeCircle(end));
        uCircles.push_back(nodeCircle(end));  // the ring circle, placed by unionOffsets
        uPieces.push_back({g.nodes[v], g.nodes[v], s.R, c0, c0 + 2, int(uRings.size())});
        uRings.push_back(end);
      }
    }
  }
}

// True when piece p may reach the strut of outgoing end `end` past its ring (its sleeve, or its
// cut disc). A piece over two circles (a strut) is first cut to the part whose circles reach
// past the ring's plane; then it is far unless its capsule comes near the sleeve's axis and no
// plane along the strut, facing the piece's nearest point, separates its circles from the sleeve.
bool Solidifier::nearAxis(const UPiece& p, uint32_t end) const {
  const StrutGeo& s = sg[end >> 1];
  const V3 d = (end & 1) ? -s.d : s.d, node = g.nodes[nodeOf(end)];
  const double o = std::min(off[end], s.L);
  const V3 a = node + d * o, b = node + d * s.L;
  const double reach = kCutRadius * s.R + opt.ringMargin * s.R;
  auto ext = [&](const CircleSrc& C) {
    const double ea = dot(d, C.a);
    return dot(C.c - node, d) + C.R * std::sqrt(std::max(0.0, 1 - ea * ea));
  };
  CircleSrc two[2];
  const CircleSrc* cb = &uCircles[p.c0];
  uint32_t nc = p.c1 - p.c0;
  V3 pa = p.a, pb = p.b;
  if (nc == 2) {
    const CircleSrc &C0 = uCircles[p.c0], &C1 = uCircles[p.c0 + 1];
    const double e0 = ext(C0), e1 = ext(C1);
    const double om = o - std::max(opt.ringMargin, kUnionMargin) * s.R;
    if (e0 < om && e1 < om) return false;  // behind the ring's plane by the margin
    double ta = 0, tb = 1;
    if (e0 < om) ta = (om - e0) / (e1 - e0);
    if (e1 < om) tb = (om - e0) / (e1 - e0);
    for (int k = 0; k < 2; ++k) {
      const double t = std::clamp(k ? tb : ta, 0.0, 1.0);
      two[k] = {C0.end, C0.c + (C1.c - C0.c) * t, C0.a, C0.R + (C1.R - C0.R) * t};
    }
    cb = two;
    pa = two[0].c, pb = two[1].c;
  }
  V3 cp, cq;
  if (segDistance(pa, pb, a, b, cp, cq) >= p.R + reach) return false;
  V3 w = cp - cq;
  w = w - d * dot(w, d);
  const double wl = norm(w);
  if (!(wl > 1e-9 * s.R)) return true;
  w = w / wl;
  for (uint32_t c = 0; c < nc; ++c) {
    const CircleSrc& C = cb[c];
    const double wa = dot(w, C.a);
    if (dot(C.c - cq, w) - C.R * std::sqrt(std::max(0.0, 1 - wa * wa)) <= reach) return true;
  }
  return false;
}

// For each ring of the cluster, the pieces that may come near its strut (uCand, from
// uCandStart[ring]): those whose box, over every place of their ring along its strut, meets the
// box of the ring's strut grown by the reach nearAxis uses; found on a grid of boxes when the
// cluster is large (a cluster of hundreds of nodes spent minutes testing every piece against
// every ring, each sweep).
void Solidifier::unionCandidates() {
  const size_t nr = uRings.size(), np = uPieces.size();
  uCandStart.assign(nr + 1, 0);
  uCand.clear();
  auto pieceBox = [&](const UPiece& p) {
    Box b;
    b.add(p.a), b.add(p.b);
    if (p.ring >= 0) {
      const uint32_t end = uRings[size_t(p.ring)];
      const StrutGeo& s = sg[end >> 1];
      b.add(g.nodes[nodeOf(end)] + ((end & 1) ? -s.d : s.d) * s.L);
    }
    const V3 e{p.R, p.R, p.R};
    b.min = b.min - e, b.max = b.max + e;
    return b;
  };
  auto ringBox = [&](uint32_t end) {
    const StrutGeo& s = sg[end >> 1];
    Box b;
    const V3 node = g.nodes[nodeOf(end)];
    b.add(node), b.add(node + ((end & 1) ? -s.d : s.d) * s.L);
    const double r = (kCutRadius + opt.ringMargin) * s.R * (1 + 1e-9);
    b.min = b.min - V3{r, r, r}, b.max = b.max + V3{r, r, r};
    return b;
  };
  auto meet = [](const Box& a, const Box& b) {
    return !(a.min.x > b.max.x || b.min.x > a.max.x || a.min.y > b.max.y || b.min.y > a.max.y || a.min.z > b.max.z ||
             b.min.z > a.max.z);
  };
  uBoxes.resize(np);
  for (size_t q = 0; q < np; ++q) uBoxes[q] = pieceBox(uPieces[q]);
  if (nr * np <= 4096) {
    for (size_t i = 0; i < nr; ++i) {
      const Box rb = ringBox(uRings[i]);
      for (size_t q = 0; q < np; ++q)
        if (meet(rb, uBoxes[q])) uCand.push_back(uint32_t(q));
      uCandStart[i + 1] = uint32_t(uCand.size());
    }
    return;
  }
  double cell = 0;
  for (uint32_t end : uRings) cell = std::max(cell, 4 * sg[end >> 1].R);
  Box all;
  for (const Box& b : uBoxes) all.add(b.min), all.add(b.max);
  auto ci = [&](double x, double lo) { return int64_t(std::floor((x - lo) / cell)); };
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return uint64_t(x & 0x1FFFFF) | (uint64_t(y & 0x1FFFFF) << 21) | (uint64_t(z & 0x1FFFFF) << 42);
  };
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
  for (size_t q = 0; q < np; ++q) {
    const Box& b = uBoxes[q];
    for (int64_t z = ci(b.min.z, all.min.z); z <= ci(b.max.z, all.min.z); ++z)
      for (int64_t y = ci(b.min.y, all.min.y); y <= ci(b.max.y, all.min.y); ++y)
        for (int64_t x = ci(b.min.x, all.min.x); x <= ci(b.max.x, all.min.x); ++x)
          grid[key(x, y, z)].push_back(uint32_t(q));
  }
  std::vector<uint32_t> stamp(np, kNone);
  for (size_t i = 0; i < nr; ++i) {
    const Box rb = ringBox(uRings[i]);
    const Box c{{std::max(rb.min.x, all.min.x), std::max(rb.min.y, all.min.y), std::max(rb.min.z, all.min.z)},
                {std::min(rb.max.x, all.max.x), std::min(rb.max.y, all.max.y), std::min(rb.max.z, all.max.z)}};
    if (c.min.x <= c.max.x && c.min.y <= c.max.y && c.min.z <= c.max.z)
      for (int64_t z = ci(c.min.z, all.min.z); z <= ci(c.max.z, all.min.z); ++z)
        for (int64_t y = ci(c.min.y, all.min.y); y <= ci(c.max.y, all.min.y); ++y)
          for (int64_t x = ci(c.min.x, all.min.x); x <= ci(c.max.x, all.min.x); ++x) {
            auto it = grid.find(key(x, y, z));
            if (it == grid.end()) continue;
            for (uint32_t q : it->second)
              if (stamp[q] != uint32_t(i) && meet(rb, uBoxes[q])) stamp[q] = uint32_t(i), uCand.push_back(q);
          }
    uCandStart[i + 1] = uint32_t(uCand.size());
  }
}

// Ring offsets of a union cluster: every ring starts at its node's own offset and moves out until
// the part of every piece of the cluster within reach of its strut's axis lies behind its plane
// by the margin (cylinderReach: a strut 60 degrees off only counts where the two cylinders meet,
// 1.73 radii out, not to its far circle, 2.75 radii, which joined the whole lattice into one
// union at 4 mm cells with 0.75 mm struts); the other rings of the same node count whole (their
// runs past their rings lie next to this one's). The cluster's far pieces do not count: that is
// what keeps a cluster from spreading. False when that does not settle (the struts overlap along
// their length).
bool Solidifier::unionOffsets(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me) {
  for (size_t q = mb; q < me; ++q) baseOffsets(members[q], root);
  unionGather(root, members, mb, me);
  for (uint32_t end : uRings) off[end] = offBase[end];
  auto placeRing = [&](const UPiece& p) {
    const uint32_t end = uRings[size_t(p.ring)];
    const StrutGeo& s = sg[end >> 1];
    const V3 d = (end & 1) ? -s.d : s.d;
    const double x = (end & 1) ? s.L - off[end] : off[end];
    CircleSrc& c = uCircles[p.c0 + 1];
    c.c = g.nodes[nodeOf(end)] + d * off[end];
    c.R = s.radiusAt(std::clamp(x, 0.0, s.L));
    return c.c;
  };
  for (UPiece& p : uPieces)
    if (p.ring >= 0) p.b = placeRing(p);
  unionCandidates();
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool moved = false;
    poll(double(uCand.size()));
    st.work += double(uCand.size());
    for (size_t i = 0; i < uRings.size(); ++i) {
      const uint32_t end = uRings[i];
      const StrutGeo& s = sg[end >> 1];
      const V3 node = g.nodes[nodeOf(end)], d = (end & 1) ? -s.d : s.d;
      const double m = std::max(opt.ringMargin, kUnionMargin) * s.R;
      const double reach = (kCutRadius + opt.ringMargin) * s.R;
      double best = off[end];
      for (uint32_t ci = uCandStart[i]; ci < uCandStart[i + 1]; ++ci) {
        const UPiece& p = uPieces[uCand[ci]];
        if (p.ring == int(i) || !nearAxis(p, end)) continue;
        // Only its part within reach of the strut's axis must lie behind the ring.
        const double ext = cylinderReach(node, d, reach, &uCircles[p.c0], p.c1 - p.c0, best - m);
        if (ext > -kHuge) best = std::max(best, ext + m);
      }
      if (best > off[end]) {
        // No room within the strut: the ring sits at its far end, so the strut is too short
        // and the run joins its far node to the cluster (the pieces overlap it).
        if (!(best + 0.05 * m < s.L)) {
          if (off[end] < s.L) off[end] = s.L, moved = true;
          continue;
        }
        // Rings chasing each other along overlapping struts: ever larger steps, to the end.
        off[end] = best + 0.05 * m + (sweep > 10 ? (best - off[end]) * double(sweep - 10) : 0.0);
        moved = true;
      }
    }
    if (!moved) return true;
    for (UPiece& p : uPieces)
      if (p.ring >= 0) p.b = placeRing(p);
  }
  return false;
}

// The strut's polygon swept from axial x0 to x1 (from its a end), flat at both, clipped to the
// frame's side of the flush plane when flush.
void Solidifier::frustumPiece(uint32_t i, double x0, double x1, bool flush, ConvexPiece& p) const {
  const StrutGeo& s = sg[i];
  p.planes.clear();
  p.box = Box();
  for (int k = 0; k < n; ++k) {
    const V3 P0 = ringPoint(s, x0, k), P1 = ringPoint(s, x0, (k + 1) % n), Q0 = ringPoint(s, x1, k);
    V3 nr = normalized(cross(P1 - P0, Q0 - P0));
    if (dot(nr, P0 - (s.a + s.d * x0)) < 0) nr = nr * -1.0;
    p.planes.push_back({nr.x, nr.y, nr.z, dot(nr, P0)});
    p.box.add(P0);
    p.box.add(Q0);
  }
  const V3 c0 = s.a + s.d * x0, c1 = s.a + s.d * x1;
  p.planes.push_back({-s.d.x, -s.d.y, -s.d.z, -dot(s.d, c0)});
  p.planes.push_back({s.d.x, s.d.y, s.d.z, dot(s.d, c1)});
  if (flush) {
    const V3 q = pn * -sigma;
    p.planes.push_back({q.x, q.y, q.z, dot(q, p0)});
  }
}

// The hull of node v's strut ends' polygons (clipped to the kept side where the flush plane
// cuts them) shrunk to half about the node: it holds the node well inside the union, while the
// union stays that of the struts themselves (a full hull of polygons of different radii reaches
// past every strut's radius where they meet).
bool Solidifier::nodePiece(uint32_t v, ConvexPiece& p) {
  pts.clear();
  size_t ends = 0;
  for (uint32_t x = g.adjStart[v]; x < g.adjStart[v + 1]; ++x) {
    const uint32_t end = g.adj[x];
    if (detached[end >> 1]) continue;
    ++ends;
    if (cut[end])
      clippedNodePoints(end, pts);
    else
      for (int k = 0; k < n; ++k) pts.push_back(nodePoint(end, k));
  }
  if (ends < 2) return false;
  const V3 o = g.nodes[v];
  for (V3& q : pts) q = o + (q - o) * 0.5;
  double E = 0;
  for (const V3& q : pts) E = std::max({E, std::fabs(q.x - o.x), std::fabs(q.y - o.y), std::fabs(q.z - o.z)});
  if (!(E > 0)) return false;
  const double res = std::ldexp(1.0, std::ilogb(E) + 1 - 24);
  ipts.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const V3 q = (pts[i] - o) / res;
    ipts[i] = IP3{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
  }
  ++st.hulls;
  if (!convexHull(ipts.data(), ipts.size(), hws, tris)) return false;
  auto P = [&](uint32_t i) { return o + V3(double(ipts[i].x), double(ipts[i].y), double(ipts[i].z)) * res; };
  p.planes.clear();
  p.box = Box();
  for (const auto& t : tris) {
    const V3 a = P(t[0]), b = P(t[1]), c = P(t[2]);
    const V3 nr = normalized(cross(b - a, c - a));
    p.planes.push_back({nr.x, nr.y, nr.z, dot(nr, a)});
    p.box.add(a), p.box.add(b), p.box.add(c);
  }
  return true;
}

// A union cluster's mesh: node fillers, internal struts whole, outgoing struts to a little past
// their rings, less each ring's cut cylinder, whose face on the ring's plane is removed; a flat
// collar joins each loop to a ring of n vertices on the strut's polygon, where the sleeve starts
// as at a node hull. Tries grids of radius/4, /8 and /12. Returns false (nothing emitted) when
// none gives one clean loop a ring.
bool Solidifier::emitUnion(uint32_t root, const std::vector<uint32_t>& members, size_t mb, size_t me) {
  unionGather(root, members, mb, me);
  double Rmin = kHuge;
  for (const CircleSrc& c : uCircles) Rmin = std::min(Rmin, c.R);
  for (uint32_t end : uRings) {
    const StrutGeo& s = sg[end >> 1];
    Rmin = std::min(Rmin, s.radiusAt(std::clamp((end & 1) ? s.L - off[end] : off[end], 0.0, s.L)));
  }
  if (!(Rmin < kHuge) || !(Rmin > 0)) return false;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double hs = Rmin / (kStepsPerRadius * (attempt + 1));
    uConvex.clear();
    uCuts.clear();
    ConvexPiece piece;
    for (size_t q = mb; q < me; ++q)
      if (nodePiece(members[q], piece)) uConvex.push_back(piece);
    for (const UPiece& p : uPieces) {
      if (p.c1 - p.c0 != 2) continue;
      const uint32_t end = uCircles[p.c0].end, i = end >> 1;
      const StrutGeo& s = sg[i];
      if (p.ring < 0) {  // internal
        frustumPiece(i, 0, s.L, cut[2 * i] || cut[2 * i + 1], piece);
        uConvex.push_back(piece);
        continue;
      }
      // The stub to a little past its ring: its cut's cylinder takes the run past the ring away
      // again, leaving the strut's exact cross-section on the ring's plane as the face removed.
      const double x = std::min(off[end] + kExtension * hs, s.L);
      if (end & 1)
        frustumPiece(i, s.L - x, s.L, cut[end], piece);
      else
        frustumPiece(i, 0, x, cut[end], piece);
      uConvex.push_back(piece);
      const V3 dd = (end & 1) ? -s.d : s.d;
      uCuts.push_back({g.nodes[nodeOf(end)] + dd * off[end], dd, kCutRadius * s.R, x - off[end] + hs});
    }
    const size_t v0 = out.V.size(), f0 = out.F.size();
    UnionResult ur;
    poll(double(uConvex.size()) * 1e4);
    if (!unionOfPieces(uConvex, uCuts, hs, kMaxUnionCells, out, ur)) continue;
    st.work += double(ur.cells) * double(uConvex.size());
    // Each cut's loop lies on its ring's plane inside the strut's polygon there: a ring of n
    // vertices on that polygon starts the strut's sleeve, as at a node hull, and a flat collar
    // fills the plane between the loop and the ring.
    bool ok = true;
    std::vector<std::array<double, 2>> outer(static_cast<size_t>(n)), hole;
    std::vector<std::array<uint32_t, 3>> ctris;
    for (size_t k = 0; k < uRings.size() && ok; ++k) {
      const uint32_t end = uRings[k];
      const StrutGeo& s = sg[end >> 1];
      const V3 cc = s.a + s.d * endX(end);
      auto flat = [&](V3 p) { return std::array<double, 2>{dot(p - cc, s.u), dot(p - cc, s.v)}; };
      const uint32_t base = uint32_t(out.V.size());
      for (int j = 0; j < n; ++j) out.V.push_back(endPoint(end, j)), outer[size_t(j)] = flat(out.V.back());
      ringBase[end] = base;
      // The loop runs clockwise about the outgoing direction: about the strut's d at its b end,
      // counter-clockwise at its a end; the hole goes clockwise about d.
      std::vector<uint32_t> ids = ur.loops[k];
      if (end & 1) std::reverse(ids.begin(), ids.end());
      hole.resize(ids.size());
      for (size_t j = 0; j < ids.size(); ++j) hole[j] = flat(out.V[ids[j]]);
      ok = triangulateAnnulus(outer, hole, ctris);
      for (const auto& t : ctris) {
        uint32_t w[3];
        for (int c = 0; c < 3; ++c) w[c] = t[c] < uint32_t(n) ? base + t[c] : ids[t[c] - uint32_t(n)];
        // Facing back into the cluster at the a end (the sleeve goes on along d), along d at b.
        if (end & 1)
          out.F.push_back({w[0], w[1], w[2]});
        else
          out.F.push_back({w[0], w[2], w[1]});
      }
    }
    if (!ok) {
      out.V.resize(v0);
      out.F.resize(f0);
      for (uint32_t end : uRings) ringBase[end] = kNone;
      continue;
    }
    ++st.unionClusters;
    st.unionTriangles += out.F.size() - f0;
    if (wantBounds && out.V.size() > v0) {
      // Every vertex lies on the surface of the pieces' union and every triangle within one
      // grid cube, so a ball about each piece's box grown by the cube's diagonal holds the
      // union (one ball about the whole union would take the clearance of the whole cluster);
      // the collars and sleeves are within the struts' radius of their axes.
      for (const ConvexPiece& p : uConvex) {
        const V3 c = (p.box.min + p.box.max) * 0.5;
        st.nodeBounds.push_back({c, (norm(p.box.max - c) + std::sqrt(3.0) * hs) * (1 + 1e-9) +
                                        1e-12 * (std::fabs(c.x) + std::fabs(c.y) + std::fabs(c.z))});
      }
    }
    return true;
  }
  return false;
}

}  // namespace gk::solidify_detail
