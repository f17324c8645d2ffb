// convex_union.cpp: the exact union of convex polytopes (see convex_union.h). Each face of each
// polytope less the open interior of every other is a set of convex polygons, each a support plane
// and a cycle of edge planes; their vertices are merged and their T-junctions split by exact tests
// (convex_union_mesh.cpp), then each polygon is triangulated without a degenerate triangle.
#include "convex_union.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <iterator>
#include <numbers>
#include <string>
#include <unordered_map>

#include "convex_union_detail.h"

namespace gk {

namespace cu {

HV vertexOf(const std::vector<IPlane>& P, int s, int e1, int e2) {
  // Cramer's rule by the 2 x 2 minors of the last two rows, M(u, v) = q.u r.v - r.u q.v: those of
  // a, b, c under 2^47 (int64), those with d under 2^77; every product exact in 128 bits.
  const IPlane &p = P[size_t(s)], &q = P[size_t(e1)], &r = P[size_t(e2)];
  const int64_t mbc = q.b * r.c - r.b * q.c, mac = q.a * r.c - r.a * q.c, mab = q.a * r.b - r.a * q.b;
  const i128 mdc = i128(q.d) * r.c - i128(r.d) * q.c, mdb = i128(q.d) * r.b - i128(r.d) * q.b,
             mda = i128(q.d) * r.a - i128(r.d) * q.a;
  HV v;
  v.W = i128(p.a) * mbc - i128(p.b) * mac + i128(p.c) * mab;
  v.X = i128(p.d) * mbc - p.b * mdc + p.c * mdb;
  v.Y = p.a * mdc - i128(p.d) * mac - p.c * mda;   // M(a, d) = -M(d, a)
  v.Z = -p.a * mdb + p.b * mda + i128(p.d) * mab;  // M(b, d) = -M(d, b)
  if (v.W < 0) v.X = -v.X, v.Y = -v.Y, v.Z = -v.Z, v.W = -v.W;
  return v;
}

namespace {

// v in doubles within 2u (u = 2^-53) of it: exactly rounded while it fits 64 bits, else its high
// word (under 2^53 here: exact) times 2^64 plus its low word (rounded: under 2^11 off, u of v).
double toDouble(i128 v) {
  if (v == i128(int64_t(v))) return double(int64_t(v));
  return double(int64_t(v >> 64)) * 0x1p64 + double(uint64_t(v));
}

}  // namespace

Corner cornerOf(const std::vector<IPlane>& P, int s, int e1, int e2) {
  Corner c;
  c.v = vertexOf(P, s, e1, e2);
  const double w = 1 / toDouble(c.v.W);
  c.x = toDouble(c.v.X) * w;
  c.y = toDouble(c.v.Y) * w;
  c.z = toDouble(c.v.Z) * w;
  c.pl[0] = s, c.pl[1] = e1, c.pl[2] = e2;
  return c;
}

namespace {

enum Clip { kEmpty, kWhole, kCut, kFlat };

void fillCorners(const std::vector<IPlane>& P, Poly& p) {
  const size_t n = p.E.size();
  p.C.resize(n);
  for (size_t k = 0; k < n; k++) p.C[k] = cornerOf(P, p.S, p.E[(k + n - 1) % n], p.E[k]);
}

// The signs of p's corners against plane q (sg[k] for corner k); bit 1: one is negative, bit 2:
// one is positive.
int signs(const std::vector<IPlane>& P, const Poly& p, int q, int* sg) {
  int m = 0;
  for (size_t k = 0; k < p.E.size(); k++) {
    sg[k] = orient(P, p.C[k], q);
    m |= sg[k] < 0 ? 1 : sg[k] > 0 ? 2 : 0;
  }
  return m;
}

// The part of p where plane q <= 0 (flip: where q >= 0, cut by q ^ 1), p's corners having the
// signs sg against q and some on each side.
void cut(const std::vector<IPlane>& P, const Poly& p, int q, const int* sg, bool flip, Poly& out) {
  const size_t n = p.E.size();
  const int f = flip ? -1 : 1;
  if (flip) q ^= 1;
  out.S = p.S;
  out.piece = p.piece;
  out.E.clear();
  out.C.clear();
  // Corner k is kept where inside; the edges into and out of the outside run get new corners
  // on q (the same exact vertex whichever order its planes come in).
  for (size_t k = 0; k < n; k++) {
    const int s0 = f * sg[k], s1 = f * sg[(k + 1) % n];
    if (s0 < 0 || s1 < 0) {
      out.E.push_back(p.E[k]);
      out.C.push_back(s0 < 0 ? p.C[k] : cornerOf(P, p.S, q, p.E[k]));
      if (s1 >= 0) {
        out.E.push_back(q);
        out.C.push_back(cornerOf(P, p.S, p.E[k], q));
      }
    }
  }
}

// A buffer of signs for n corners.
int* signBuffer(size_t n) {
  thread_local std::vector<int> sgv;
  if (sgv.size() < n) sgv.resize(n);
  return sgv.data();
}

// The part of p where plane q <= 0: kWhole (p itself), kEmpty (no area), kCut (in out), or kFlat
// (p lies on q).
Clip clip(const std::vector<IPlane>& P, const Poly& p, int q, Poly& out) {
  int* sg = signBuffer(p.E.size());
  const int m = signs(P, p, q, sg);
  if (!m) return kFlat;
  if (!(m & 2)) return kWhole;
  if (!(m & 1)) return kEmpty;
  cut(P, p, q, sg, false, out);
  return kCut;
}

// f less the closed polytope Q (its planes; f's plane is none of them): the parts of f outside
// Q, appended to out. f itself when they do not meet with positive area: when f lies beyond
// one of Q's planes (tested first, cheaply), or what is left of f once clipped to Q's planes in
// turn has no area; else the parts cut off on the way.
// A ball about a polygon's corners, in units: centre c and a radius that holds the exact corners
// (the double ones' farthest, grown by 1e-12 of it and of the coordinates: far over their 3 ulps).
struct Ball {
  double x, y, z, r;
};

Ball ballOf(const Poly& p) {
  Ball b{0, 0, 0, 0};
  const double n = double(p.C.size());
  for (const Corner& c : p.C) b.x += c.x, b.y += c.y, b.z += c.z;
  b.x /= n, b.y /= n, b.z /= n;
  double r2 = 0, m = 0;
  for (const Corner& c : p.C) {
    const double dx = c.x - b.x, dy = c.y - b.y, dz = c.z - b.z;
    r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    m = std::max({m, std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)});
  }
  b.r = std::sqrt(r2) * (1 + 1e-12) + 1e-12 * m;
  return b;
}

// The signs of a polygon in ball b against plane q as signs() would give them where the ball
// settles it: 2 (every corner strictly beyond q), 1 (strictly behind), else 0 (not settled). The
// centre's value within 2^-48 of its terms' magnitudes (4 products, 3 sums), the corners within
// |n| r of it (|n| exact but for its square root's rounding, grown by 2^-40).
int ballSide(const std::vector<IPlane>& P, const Ball& b, int q) {
  const IPlane& p = P[size_t(q)];
  const double a = double(p.a), bb = double(p.b), c = double(p.c), d = double(p.d);
  const double ax = a * b.x, by = bb * b.y, cz = c * b.z;
  const double t = ax + by + cz - d;
  const double e = (std::fabs(ax) + std::fabs(by) + std::fabs(cz) + std::fabs(d)) * 0x1p-48 +
                   std::sqrt(a * a + bb * bb + c * c) * (1 + 0x1p-40) * b.r;
  return t > e ? 2 : t < -e ? 1 : 0;
}

void subtract(const std::vector<IPlane>& P, Poly&& f, const std::vector<int>& Q, std::vector<Poly>& out) {
  int* sg = signBuffer(f.E.size());
  Ball b = ballOf(f);
  thread_local std::vector<int8_t> fm;  // per plane of Q: f's signs mask (1: wholly inside it)
  fm.resize(Q.size());
  for (size_t k = 0; k < Q.size(); k++) {
    const int side = ballSide(P, b, Q[k]);
    fm[k] = int8_t(side == 1 ? 1 : side == 2 ? 2 : signs(P, f, Q[k], sg));
    if (fm[k] == 2) {
      out.push_back(std::move(f));
      return;
    }
  }
  thread_local std::vector<Poly> parts;
  thread_local Poly r, t;
  size_t np = 0;
  r = f;
  bool cutYet = false;  // r is f until the first cut: its masks are fm
  for (size_t k = 0; k < Q.size(); k++) {
    const int q = Q[k];
    sg = signBuffer(r.E.size());
    int m;
    if (!cutYet) {
      if (fm[k] != 3) continue;  // f on q, or wholly inside it
      m = signs(P, r, q, sg);
    } else {
      const int side = ballSide(P, b, q);
      if (side == 1) continue;  // r wholly inside q
      if (side == 2) {
        out.push_back(std::move(f));
        return;
      }
      m = signs(P, r, q, sg);
    }
    if (m == 2) {  // nothing of f left inside Q
      out.push_back(std::move(f));
      return;
    }
    if (m != 3) continue;  // r on q, or wholly inside it
    if (parts.size() <= np) parts.resize(np + 1);
    cut(P, r, q, sg, true, parts[np++]);
    cut(P, r, q, sg, false, t);
    std::swap(r, t);
    b = ballOf(r);
    cutYet = true;
  }
  for (size_t k = 0; k < np; k++) out.push_back(parts[k]);
}

}  // namespace
}  // namespace cu

UnionPolytope frustumPolytope(V3 a, V3 b, double ra, double rb, int sides) {
  const V3 d = b - a;
  const double L = norm(d);
  if (!(L > 0) || sides < 3) return {};
  V3 e1, e2;
  perpendicularFrame(d / L, e1, e2);
  return frustumPolytope(a, b, ra, rb, sides, e1, e2);
}

UnionPolytope frustumPolytope(V3 a, V3 b, double ra, double rb, int sides, V3 e1, V3 e2) {
  UnionPolytope u;
  const V3 d = b - a;
  const double L = norm(d);
  if (!(L > 0) || sides < 3) return u;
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

namespace cu {

void quantize(const std::vector<UnionPolytope>& pieces, const Frame& fr, Quantized& qz, ConvexUnionStats& st) {
  const double half = fr.unit * kHalf;
  // Planes: the six box planes first, then each input plane snapped to an earlier one when equal.
  std::vector<IPlane>& P = qz.P;
  P.clear();
  qz.Q.clear();
  qz.qbox.clear();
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
  std::vector<int>& openRefs = qz.openRefs;  // the open planes' refs, in the order first given
  openRefs.clear();
  std::vector<std::vector<int>>& Q = qz.Q;  // per live piece: its plane refs
  std::vector<Box>& qbox = qz.qbox;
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
}

bool unionOf(const Quantized& qz, const Frame& fr, Mesh& out, ConvexUnionStats& st, Loops& loops) {
  const std::vector<IPlane>& P = qz.P;
  const std::vector<std::vector<int>>& Q = qz.Q;
  const std::vector<Box>& qbox = qz.qbox;
  const double half = fr.unit * kHalf;
  // Each piece's faces.
  std::vector<std::vector<Poly>> faces(Q.size());
  for (size_t i = 0; i < Q.size(); i++)
    for (int s : Q[i]) {
      Poly f = boxQuad(P, s), t;
      f.piece = int(i);
      fillCorners(P, f);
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
      if (!empty) faces[i].push_back(std::move(f));
    }
  // Each face less the other pieces.
  const double margin = 1e-9 * half;
  std::vector<Poly> polys, cur, next;
  std::vector<int> Qj;
  for (size_t i = 0; i < Q.size(); i++) {
    if (!faces[i].empty()) st.pieces++;
    for (Poly& f : faces[i]) {
      const int S = f.S;
      cur.clear();
      cur.push_back(std::move(f));  // faces[i] stays as long (faces[j].empty() below)
      for (size_t j = 0; j < Q.size() && !cur.empty(); j++) {
        if (j == i || faces[j].empty() || !boxesMeet(qbox[i], qbox[j], margin)) continue;
        const bool same = std::binary_search(Q[j].begin(), Q[j].end(), S);
        const bool opposite = std::binary_search(Q[j].begin(), Q[j].end(), S ^ 1);
        if (same && j > i) continue;  // the lower piece keeps a shared face
        Qj.clear();
        for (int q : Q[j])
          if (q != S && q != (S ^ 1)) Qj.push_back(q);
        (void)opposite;  // same or opposite: less j's face on the plane; else less j's interior
        next.clear();
        for (Poly& g : cur) subtract(P, std::move(g), Qj, next);
        std::swap(cur, next);
      }
      const int open = int(std::find(qz.openRefs.begin(), qz.openRefs.end(), S) - qz.openRefs.begin());
      for (Poly& g : cur) g.open = open < int(qz.openRefs.size()) ? open : -1;
      polys.insert(polys.end(), std::make_move_iterator(cur.begin()), std::make_move_iterator(cur.end()));
    }
  }
  st.polygons = polys.size();
  return meshPolygons(P, fr, polys, out, st, qz.openRefs.size(), loops);
}

Box piecesBox(const std::vector<UnionPolytope>& pieces) {
  Box all;
  for (const UnionPolytope& u : pieces)
    if (!u.planes.empty()) all.add(u.box.min), all.add(u.box.max);
  return all;
}

Frame frameOf(const Box& all) {
  const V3 ext = all.size();
  const double half = 0.5 * std::max({ext.x, ext.y, ext.z, 1e-300}) * (1 + 1e-6);
  if (!std::isfinite(half)) throw GeomError("convexUnion: the polytopes' extent is not finite");
  Frame fr;
  fr.unit = half / kHalf;
  fr.origin = (all.min + all.max) / 2.0;
  fr.grid = outputGrid(all);
  return fr;
}

bool unionTries(const std::vector<UnionPolytope>& pieces, const Frame& base, const Quantized* first, Mesh& best,
                ConvexUnionStats& bestSt, Loops& bestLoops) {
  // Planes that meet at a point (or in a line) in the input rarely do once quantized: they leave
  // features a few units wide, and rounding the vertices to doubles can make such a feature's
  // triangles cross. The rounded mesh is checked exactly; where it fails, the union is computed
  // again in a frame shifted and scaled by fractions of a unit (other roundings), up to kTries.
  constexpr int kTries = 8;
  bool bestOk = false;
  size_t bestClashes = SIZE_MAX;
  Quantized qz;
  for (int k = 0; k < kTries && bestClashes; k++) {
    Frame fr;
    fr.unit = base.unit * (1 + 0.0173 * k);
    fr.origin = base.origin + V3{0.31, 0.57, 0.83} * (fr.unit * k);
    fr.grid = base.grid;
    Mesh m;
    ConvexUnionStats s;
    Loops l;
    if (k == 0 && first) {
      s.planes = first->planes, s.snapped = first->snapped;
    } else {
      quantize(pieces, fr, qz, s);
      qz.planes = s.planes, qz.snapped = s.snapped;
    }
    const bool ok = unionOf(k == 0 && first ? *first : qz, fr, m, s, l);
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
  return bestOk && bestClashes == 0;
}

void appendLoops(const Mesh& m, const Loops& l, Mesh& out, Loops* loops, const V3* by) {
  const uint32_t base = uint32_t(out.V.size());
  out.V.reserve(out.V.size() + m.V.size());
  out.F.reserve(out.F.size() + m.F.size());
  for (const V3& v : m.V) out.V.push_back(by ? v + *by : v);
  for (auto t : m.F) out.F.push_back({t[0] + base, t[1] + base, t[2] + base});
  if (loops)
    for (const auto& c : l) {
      loops->push_back(c);
      for (uint32_t& i : loops->back()) i += base;
    }
}

}  // namespace cu

bool convexUnion(const std::vector<UnionPolytope>& pieces, Mesh& out, ConvexUnionStats* stats,
                 std::vector<std::vector<uint32_t>>* loops) {
  using namespace cu;
  ConvexUnionStats st;
  const Box all = piecesBox(pieces);
  if (loops) loops->clear();
  if (all.empty()) {
    if (stats) *stats = st;
    return true;
  }
  Mesh best;
  Loops bestLoops;
  const bool ok = unionTries(pieces, frameOf(all), nullptr, best, st, bestLoops);
  appendLoops(best, bestLoops, out, loops);
  if (stats) *stats = st;
  return ok;
}

}  // namespace gk
