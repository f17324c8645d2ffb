// convex_union_clip.cpp: convex_union's faces (each piece's planes clipped to one another) and
// each face less the other pieces (see convex_union.cpp), as convex polygons for the mesh.
#include <algorithm>
#include <cmath>
#include <iterator>

#include "convex_union_detail.h"

namespace gk::cu {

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

// signs' mask alone, stopping once it is 3 (corners on both sides): what subtract's first pass
// reads.
int mask(const std::vector<IPlane>& P, const Poly& p, int q) {
  int m = 0;
  for (size_t k = 0; k < p.E.size() && m != 3; k++) {
    const int s = orient(P, p.C[k], q);
    m |= s < 0 ? 1 : s > 0 ? 2 : 0;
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
  out.balled = false;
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

// Both parts of p cut by plane q, p's corners having the signs sg against q and some on each
// side: in, where q <= 0, and beyond, where q >= 0 (cut by q ^ 1), as cut(.., false, in) and
// cut(.., true, beyond) make them. Their new corners on edge k are all the one point of S, E[k]
// and q, found once: the order of three planes, or a plane's flip, leaves the exact vertex as it
// is (each term of Cramer's rule changes sign, and W > 0 is restored), but where they do not
// meet in a point (W = 0; never for a corner a cut makes: then each is found anew).
void cutBoth(const std::vector<IPlane>& P, const Poly& p, int q, const int* sg, Poly& in, Poly& beyond) {
  const size_t n = p.E.size();
  in.S = beyond.S = p.S;
  in.piece = beyond.piece = p.piece;
  in.balled = beyond.balled = false;
  in.E.clear(), in.C.clear(), beyond.E.clear(), beyond.C.clear();
  for (size_t k = 0; k < n; k++) {
    const int s0 = sg[k], s1 = sg[(k + 1) % n], e = p.E[k];
    if (s0 == s1) {  // no new corner on edge k
      if (s0 < 0) in.E.push_back(e), in.C.push_back(p.C[k]);
      if (s0 > 0) beyond.E.push_back(e), beyond.C.push_back(p.C[k]);
      continue;
    }
    const Corner x = cornerOf(P, p.S, e, q);  // the point of S, E[k] and q
    auto on = [&](int e1, int e2) {
      if (x.v.W == 0) return cornerOf(P, p.S, e1, e2);
      Corner c = x;
      c.pl[1] = e1, c.pl[2] = e2;
      return c;
    };
    if (s0 < 0 || s1 < 0) {
      in.E.push_back(e);
      in.C.push_back(s0 < 0 ? p.C[k] : on(q, e));
      if (s1 >= 0) in.E.push_back(q), in.C.push_back(on(e, q));
    }
    if (s0 > 0 || s1 > 0) {
      beyond.E.push_back(e);
      beyond.C.push_back(s0 > 0 ? p.C[k] : on(q ^ 1, e));
      if (s1 <= 0) beyond.E.push_back(q ^ 1), beyond.C.push_back(on(e, q ^ 1));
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
// The planes in doubles (a, b, c, d and |(a, b, c)|), for ballSide.
struct PlaneD {
  double a, b, c, d, n;
};

void planesD(const std::vector<IPlane>& P, std::vector<PlaneD>& D) {
  D.resize(P.size());
  for (size_t k = 0; k < P.size(); k++) {
    const double a = double(P[k].a), b = double(P[k].b), c = double(P[k].c);
    D[k] = {a, b, c, double(P[k].d), std::sqrt(a * a + b * b + c * c)};
  }
}

int ballSide(const std::vector<PlaneD>& D, const Ball& b, int q) {
  const PlaneD& p = D[size_t(q)];
  const double ax = p.a * b.x, by = p.b * b.y, cz = p.c * b.z;
  const double t = ax + by + cz - p.d;
  const double e =
      (std::fabs(ax) + std::fabs(by) + std::fabs(cz) + std::fabs(p.d)) * 0x1p-48 + p.n * (1 + 0x1p-40) * b.r;
  return t > e ? 2 : t < -e ? 1 : 0;
}

// f's ball, found once.
Ball ballOfCached(Poly& f) {
  if (!f.balled) {
    const Ball b = ballOf(f);
    f.ball[0] = b.x, f.ball[1] = b.y, f.ball[2] = b.z, f.ball[3] = b.r;
    f.balled = true;
  }
  return Ball{f.ball[0], f.ball[1], f.ball[2], f.ball[3]};
}

// (f's plane S, or its flip, among Q: skipped, as planes f lies on.)
// hint: the index in Q of a plane that set a polygon apart from Q before (-1: none), tried first
// (a neighbour of f mostly lies beyond the same plane), and updated.
void subtract(const std::vector<IPlane>& P, const std::vector<PlaneD>& D, Poly&& f, const std::vector<int>& Q,
              std::vector<Poly>& out, int& hint) {
  int sgLocal[32];
  int* sg = f.E.size() <= 32 ? sgLocal : signBuffer(f.E.size());
  Ball b = ballOfCached(f);
  const int S1 = f.S | 1;
  if (hint >= 0 && (Q[size_t(hint)] | 1) != S1) {
    const int side = ballSide(D, b, Q[size_t(hint)]);
    if (side == 2 || (side == 0 && mask(P, f, Q[size_t(hint)]) == 2)) {
      out.push_back(std::move(f));
      return;
    }
  }
  thread_local std::vector<int8_t> fm;  // per plane of Q: f's signs mask (1: wholly inside it)
  fm.resize(Q.size());
  for (size_t k = 0; k < Q.size(); k++) {
    if ((Q[k] | 1) == S1) {
      fm[k] = 0;
      continue;
    }
    const int side = ballSide(D, b, Q[k]);
    fm[k] = int8_t(side == 1 ? 1 : side == 2 ? 2 : mask(P, f, Q[k]));
    if (fm[k] == 2) {
      hint = int(k);
      out.push_back(std::move(f));
      return;
    }
  }
  thread_local std::vector<Poly> parts;
  thread_local Poly r, t;
  size_t np = 0;
  const Poly* cur = &f;  // f until the first cut (its masks are fm), then r: what is left of it
  for (size_t k = 0; k < Q.size(); k++) {
    const int q = Q[k];
    if ((q | 1) == S1) continue;
    if (cur->E.size() > 32) sg = signBuffer(cur->E.size());
    int m;
    if (cur == &f) {
      if (fm[k] != 3) continue;  // f on q, or wholly inside it
      m = signs(P, f, q, sg);
    } else {
      const int side = ballSide(D, b, q);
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
    cutBoth(P, *cur, q, sg, t, parts[np++]);
    std::swap(r, t);
    cur = &r;
    b = ballOf(r);
  }
  for (size_t k = 0; k < np; k++) out.push_back(parts[k]);
}

}  // namespace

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
  thread_local std::vector<PlaneD> D;
  planesD(P, D);
  std::vector<int> hint;  // per other piece: the plane that set the last face apart from it
  for (size_t i = 0; i < Q.size(); i++) {
    hint.assign(Q.size(), -1);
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
        (void)opposite;               // same or opposite: less j's face on the plane; else less j's interior
        next.clear();
        for (Poly& g : cur) subtract(P, D, std::move(g), Q[j], next, hint[j]);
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

}  // namespace gk::cu
