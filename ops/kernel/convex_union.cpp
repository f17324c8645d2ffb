// convex_union.cpp: the exact union of convex polytopes (see convex_union.h). Each face of each
// polytope less the open interior of every other is a set of convex polygons, each a support plane
// and a cycle of edge planes (convex_union_clip.cpp); their vertices are merged and their
// T-junctions split by exact tests (convex_union_mesh.cpp), then each polygon is triangulated
// without a degenerate triangle. Here: the exact vertices, the planes quantized, the tries.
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
