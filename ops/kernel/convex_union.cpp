// convex_union.cpp: the exact union of convex polytopes (see convex_union.h). Each face of each
// polytope less the open interior of every other is a set of convex polygons, each a support plane
// and a cycle of edge planes; their vertices are merged and their T-junctions split by exact tests
// (convex_union_mesh.cpp), then each polygon is triangulated without a degenerate triangle.
#include "convex_union.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "convex_union_detail.h"

namespace gk {

namespace cu {

HV vertexOf(const std::vector<IPlane>& P, int s, int e1, int e2) {
  const IPlane &p = P[size_t(s)], &q = P[size_t(e1)], &r = P[size_t(e2)];
  auto det = [](i128 a1, i128 b1, i128 c1, i128 a2, i128 b2, i128 c2, i128 a3, i128 b3, i128 c3) {
    return a1 * (b2 * c3 - b3 * c2) - b1 * (a2 * c3 - a3 * c2) + c1 * (a2 * b3 - a3 * b2);
  };
  HV v;
  v.W = det(p.a, p.b, p.c, q.a, q.b, q.c, r.a, r.b, r.c);
  v.X = det(p.d, p.b, p.c, q.d, q.b, q.c, r.d, r.b, r.c);
  v.Y = det(p.a, p.d, p.c, q.a, q.d, q.c, r.a, r.d, r.c);
  v.Z = det(p.a, p.b, p.d, q.a, q.b, q.d, r.a, r.b, r.d);
  if (v.W < 0) v.X = -v.X, v.Y = -v.Y, v.Z = -v.Z, v.W = -v.W;
  return v;
}

namespace {

enum Clip { kEmpty, kWhole, kCut, kFlat };

// The part of p where plane q <= 0: kWhole (p itself), kEmpty (no area), kCut (in out), or kFlat
// (p lies on q).
Clip clip(const std::vector<IPlane>& P, const Poly& p, int q, Poly& out) {
  const size_t n = p.E.size();
  thread_local std::vector<int> sgv;
  sgv.resize(n);
  int* sg = sgv.data();
  bool neg = false, pos = false;
  for (size_t k = 0; k < n; k++) {
    sg[k] = orient(P, p.V[k], q);
    neg |= sg[k] < 0;
    pos |= sg[k] > 0;
  }
  if (!neg && !pos) return kFlat;
  if (!pos) return kWhole;
  if (!neg) return kEmpty;
  out.S = p.S;
  out.piece = p.piece;
  out.E.clear();
  out.V.clear();
  for (size_t k = 0; k < n; k++) {
    const int s0 = sg[k], s1 = sg[(k + 1) % n];
    if (s0 < 0 || s1 < 0) {  // kept; after q (entering) when its start is not strictly inside
      out.E.push_back(p.E[k]);
      out.V.push_back(s0 < 0 ? p.V[k] : vertexOf(P, p.S, q, p.E[k]));
      if (s1 >= 0) {  // leaving: q next
        out.E.push_back(q);
        out.V.push_back(vertexOf(P, p.S, p.E[k], q));
      }
    }
  }
  return kCut;
}

// f less the closed polytope Q (its planes; f's plane is none of them): the parts of f outside
// Q, appended to out. f itself when they do not meet with positive area.
void subtract(const std::vector<IPlane>& P, const Poly& f, const std::vector<int>& Q, std::vector<Poly>& out) {
  Poly r = f, t;
  for (int q : Q) {
    const Clip c = clip(P, r, q, t);
    if (c == kEmpty) {
      out.push_back(f);
      return;
    }
    if (c == kCut) std::swap(r, t);
  }
  r = f;
  for (int q : Q) {
    const Clip co = clip(P, r, q ^ 1, t);
    if (co == kWhole) {  // cannot happen (r meets Q): keep it rather than lose it
      out.push_back(r);
      return;
    }
    if (co == kCut) out.push_back(t);
    const Clip ci = clip(P, r, q, t);
    if (ci == kEmpty) return;
    if (ci == kCut) std::swap(r, t);
  }
}

bool boxesMeet(const Box& a, const Box& b, double m) {
  for (int k = 0; k < 3; k++)
    if (a.min[k] > b.max[k] + m || b.min[k] > a.max[k] + m) return false;
  return true;
}

}  // namespace
}  // namespace cu

UnionPolytope frustumPolytope(V3 a, V3 b, double ra, double rb, int sides) {
  UnionPolytope u;
  const V3 d = b - a;
  const double L = norm(d);
  if (!(L > 0) || sides < 3) return u;
  V3 e1, e2;
  perpendicularFrame(d / L, e1, e2);
  const size_t ns = size_t(sides);
  std::vector<V3> dir(ns), ca(ns), cb(ns);
  for (int k = 0; k < sides; k++) {
    const double t = 2 * std::numbers::pi * k / sides;
    dir[size_t(k)] = e1 * std::cos(t) + e2 * std::sin(t);
    ca[size_t(k)] = a + dir[size_t(k)] * ra;
    cb[size_t(k)] = b + dir[size_t(k)] * rb;
    u.box.add(ca[size_t(k)]);
    u.box.add(cb[size_t(k)]);
  }
  // The caps' shift out, kept to a growth of 1e-6 of the radius along grazing sides.
  auto shift = [&](double r) {
    return std::min(3e-8, std::fabs(rb - ra) > 0 ? 1e-6 * r * L / std::fabs(rb - ra) : 1.0);
  };
  u.planes.push_back({-d / L, a, shift(ra), {}});
  u.planes.push_back({d / L, b, shift(rb), {}});
  for (int k = 0; k < sides; k++) {
    const size_t i = size_t(k), j = size_t((k + 1) % sides);
    V3 n = normalized(cross(dir[j] - dir[i], cb[i] - ca[i]));
    if (dot(n, dir[i] + dir[j]) < 0) n = -n;
    u.planes.push_back({n, (ca[i] + ca[j] + cb[i] + cb[j]) / 4.0, 0, {}});
    // A side nearly parallel to the caps (a short frustum of strong taper): its ring vertices
    // move by the normal's rounding over the sine of that angle; fit the plane to its corners.
    if (std::fabs(dot(n, d / L)) > 0.9) u.planes.back().fit = {ca[i], ca[j], cb[i], cb[j]};
  }
  return u;
}

namespace {

// One try at the union in the local frame fr.
bool unionIn(const std::vector<UnionPolytope>& pieces, const cu::Frame& fr, Mesh& out, ConvexUnionStats& st,
             cu::Loops& loops) {
  using namespace cu;
  const double half = fr.unit * kHalf;
  // Planes: the six box planes first, then each input plane snapped to an earlier one when equal.
  std::vector<IPlane> P;
  auto addPlane = [&](const IPlane& p) {
    P.push_back(p);
    P.push_back({-p.a, -p.b, -p.c, -p.d});
    return int(P.size()) - 2;
  };
  for (int k = 0; k < 3; k++)
    for (int s = -1; s <= 1; s += 2) {
      IPlane p{0, 0, 0, kM};
      (k == 0 ? p.a : k == 1 ? p.b : p.c) = s;
      addPlane(p);
    }
  struct Canon {
    V3 n, p;
    int ref;
    bool beyond;  // moved out past p: never one plane with a plane through its p
  };
  std::vector<Canon> canon;
  std::unordered_map<int64_t, std::vector<int>> buckets;
  const double kGrid = 1e6, tolN = 1e-7, tolD = 1e-7 * 2 * half;
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return int64_t((uint64_t(x) * 4000037u + uint64_t(y)) * 4000037u + uint64_t(z));
  };
  auto planeRef = [&](V3 n, V3 p, double beyond, const std::vector<V3>& fit) {
    n = normalized(n);
    const int64_t ix = std::llround(n.x * kGrid), iy = std::llround(n.y * kGrid), iz = std::llround(n.z * kGrid);
    for (int sgn = 1; sgn >= -1; sgn -= 2)
      for (int64_t dx = -1; dx <= 1; dx++)
        for (int64_t dy = -1; dy <= 1; dy++)
          for (int64_t dz = -1; dz <= 1; dz++) {
            auto it = buckets.find(key(sgn * ix + dx, sgn * iy + dy, sgn * iz + dz));
            if (it == buckets.end()) continue;
            for (int c : it->second) {
              const Canon& C = canon[size_t(c)];
              if (C.beyond != (beyond > 0)) continue;
              const V3 m = n * double(sgn) - C.n;
              if (std::max({std::fabs(m.x), std::fabs(m.y), std::fabs(m.z)}) > tolN) continue;
              if (std::fabs(dot(C.n, p - C.p)) > tolD) continue;
              st.snapped++;
              return sgn > 0 ? C.ref : C.ref ^ 1;
            }
          }
    IPlane q;
    q.a = std::llround(n.x * kNormalScale);
    q.b = std::llround(n.y * kNormalScale);
    q.c = std::llround(n.z * kNormalScale);
    const V3 l = (p - fr.origin) / fr.unit;
    const int64_t px = std::llround(l.x), py = std::llround(l.y), pz = std::llround(l.z);
    const int64_t lim = (int64_t(1) << 26) + 1024;
    if (std::llabs(px) > lim || std::llabs(py) > lim || std::llabs(pz) > lim)
      throw GeomError("convexUnion: a plane's point lies outside its polytopes' box");
    q.d = q.a * px + q.b * py + q.c * pz;  // |d| < 2^52 (see convex_union_detail.h)
    // beyond: from p itself (to 1e-7 units), not its rounding (up to 0.87 units off).
    if (beyond > 0)
      q.d = std::llround(double(q.a) * l.x + double(q.b) * l.y + double(q.c) * l.z + beyond / fr.unit * kNormalScale);
    if (!fit.empty()) {  // the integer normal within 3 of q's, and offset, closest to the corners
      std::vector<V3> at;
      for (const V3& c : fit) at.push_back((c - fr.origin) / fr.unit);
      const int64_t cap = int64_t(kNormalScale);
      double best = INFINITY;
      IPlane b = q;
      for (int64_t c = -1; c < 343; c++) {  // q's own normal first: it wins ties
        const int64_t i = c < 0 ? 0 : c / 49 - 3, j = c < 0 ? 0 : c / 7 % 7 - 3, k = c < 0 ? 0 : c % 7 - 3;
        const IPlane t{q.a + i, q.b + j, q.c + k, 0};
        if (std::llabs(t.a) > cap || std::llabs(t.b) > cap || std::llabs(t.c) > cap) continue;
        double lo = INFINITY, hi = -INFINITY;
        for (const V3& x : at) {
          const double v = double(t.a) * x.x + double(t.b) * x.y + double(t.c) * x.z;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        const double e = (hi - lo) / std::sqrt(double(t.a * t.a + t.b * t.b + t.c * t.c));
        if (e < best) best = e, b = t, b.d = std::llround((lo + hi) / 2);
      }
      q = b;
    }
    const int ref = addPlane(q);
    canon.push_back({n, p, ref, beyond > 0});
    buckets[key(ix, iy, iz)].push_back(int(canon.size()) - 1);
    return ref;
  };
  std::vector<int> openRefs;        // the open planes' refs, in the order first given
  std::vector<std::vector<int>> Q;  // per live piece: its plane refs
  std::vector<Box> qbox;
  for (const UnionPolytope& u : pieces) {
    if (u.planes.empty()) continue;
    if (u.planes.size() > (1u << 16)) throw GeomError("convexUnion: a polytope with too many planes");
    std::vector<int> refs;
    for (const UnionPlane& pl : u.planes) {
      if (!(norm(pl.n) > 0)) throw GeomError("convexUnion: a plane without a normal");
      refs.push_back(planeRef(pl.n, pl.p, pl.beyond, pl.fit));
      if (pl.open && std::find(openRefs.begin(), openRefs.end(), refs.back()) == openRefs.end())
        openRefs.push_back(refs.back());
    }
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    bool flat = false;
    for (size_t i = 1; i < refs.size(); i++) flat |= (refs[i] ^ 1) == refs[i - 1];
    if (flat) continue;  // a plane and its opposite: no interior
    Q.push_back(refs);
    qbox.push_back(u.box);
  }
  st.planes = canon.size();
  // Each piece's faces.
  std::vector<std::vector<Poly>> faces(Q.size());
  for (size_t i = 0; i < Q.size(); i++)
    for (int s : Q[i]) {
      Poly f = boxQuad(P, s), t;
      f.piece = int(i);
      bool empty = false;
      for (int q : Q[i]) {
        if (q == s) continue;
        const Clip c = clip(P, f, q, t);
        if (c == kEmpty || c == kFlat) {
          empty = true;
          break;
        }
        if (c == kCut) std::swap(f, t);
      }
      if (!empty) faces[i].push_back(f);
    }
  // Each face less the other pieces.
  const double margin = 1e-9 * half;
  std::vector<Poly> polys, cur, next;
  std::vector<int> Qj;
  for (size_t i = 0; i < Q.size(); i++) {
    if (!faces[i].empty()) st.pieces++;
    for (const Poly& f : faces[i]) {
      cur.assign(1, f);
      for (size_t j = 0; j < Q.size() && !cur.empty(); j++) {
        if (j == i || faces[j].empty() || !boxesMeet(qbox[i], qbox[j], margin)) continue;
        const bool same = std::binary_search(Q[j].begin(), Q[j].end(), f.S);
        const bool opposite = std::binary_search(Q[j].begin(), Q[j].end(), f.S ^ 1);
        if (same && j > i) continue;  // the lower piece keeps a shared face
        Qj.clear();
        for (int q : Q[j])
          if (q != f.S && q != (f.S ^ 1)) Qj.push_back(q);
        (void)opposite;  // same or opposite: less j's face on the plane; else less j's interior
        next.clear();
        for (const Poly& g : cur) subtract(P, g, Qj, next);
        std::swap(cur, next);
      }
      const int open = int(std::find(openRefs.begin(), openRefs.end(), f.S) - openRefs.begin());
      for (Poly& g : cur) g.open = open < int(openRefs.size()) ? open : -1;
      polys.insert(polys.end(), cur.begin(), cur.end());
    }
  }
  st.polygons = polys.size();
  return meshPolygons(P, fr, polys, out, st, openRefs.size(), loops);
}
}  // namespace

bool convexUnion(const std::vector<UnionPolytope>& pieces, Mesh& out, ConvexUnionStats* stats,
                 std::vector<std::vector<uint32_t>>* loops) {
  using namespace cu;
  ConvexUnionStats st;
  Box all;
  for (const UnionPolytope& u : pieces)
    if (!u.planes.empty()) all.add(u.box.min), all.add(u.box.max);
  if (loops) loops->clear();
  if (all.empty()) {
    if (stats) *stats = st;
    return true;
  }
  const V3 ext = all.size();
  const double half = 0.5 * std::max({ext.x, ext.y, ext.z, 1e-300}) * (1 + 1e-6);
  if (!std::isfinite(half)) throw GeomError("convexUnion: the polytopes' extent is not finite");
  // Planes that meet at a point (or in a line) in the input rarely do once quantized: they leave
  // features a few units wide, and rounding the vertices to doubles can make such a feature's
  // triangles cross. The rounded mesh is checked exactly; where it fails, the union is computed
  // again in a frame shifted and scaled by fractions of a unit (other roundings), up to kTries.
  constexpr int kTries = 8;
  Mesh best;
  Loops bestLoops;
  ConvexUnionStats bestSt;
  bool bestOk = false;
  size_t bestClashes = SIZE_MAX;
  for (int k = 0; k < kTries && bestClashes; k++) {
    Frame fr;
    fr.unit = half / kHalf * (1 + 0.0173 * k);
    fr.origin = (all.min + all.max) / 2.0 + V3{0.31, 0.57, 0.83} * (fr.unit * k);
    fr.grid = outputGrid(all);
    Mesh m;
    ConvexUnionStats s;
    Loops l;
    const bool ok = unionIn(pieces, fr, m, s, l);
    s.clashes = roundingClashes(m, 0, fr.grid);
    s.tries = size_t(k) + 1;
    if (s.clashes < bestClashes) {
      bestClashes = s.clashes;
      best = std::move(m);
      bestLoops = std::move(l);
      bestSt = s;
      bestOk = ok;
    }
  }
  const uint32_t base = uint32_t(out.V.size());
  out.V.insert(out.V.end(), best.V.begin(), best.V.end());
  for (auto t : best.F) out.F.push_back({t[0] + base, t[1] + base, t[2] + base});
  if (loops)
    for (auto& l : bestLoops) {
      for (uint32_t& c : l) c += base;
      loops->push_back(std::move(l));
    }
  if (stats) *stats = bestSt;
  return bestOk && bestClashes == 0;
}

}  // namespace gk
