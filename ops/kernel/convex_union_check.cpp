// convex_union_check.cpp: convex_union's output vertices on a power-of-two grid (the doubles' own
// spacing at the largest coordinate), and an exact check, in integers on that grid, that rounding them there made no
// two triangles meet beyond the vertices and edges they share (see convex_union_detail.h).
#include <algorithm>
#include <array>
#include <cmath>

#include "convex_union_detail.h"

namespace gk::cu {

double outputGrid(const Box& b) {
  double m = 1e-300;
  for (int k = 0; k < 3; k++) m = std::max({m, std::fabs(b.min[k]), std::fabs(b.max[k])});
  // |coordinates| <= 2^52 steps: the doubles' own spacing at the largest coordinate.
  return std::ldexp(1.0, std::ilogb(m) + 1 - 52);
}

namespace {

using P3 = std::array<int64_t, 3>;

int sgn(i128 v) { return (v > 0) - (v < 0); }

// Coordinates within 2^52: differences within 2^53 (exact in doubles), 2x2 minors within
// 2^107, terms within 2^160. First in doubles where that settles it (Shewchuk's bound: within
// 7u (1 + 8u) of the permanent, u = 2^-53; the test allows 16u), else exactly in 128 bits.
int orient3(const P3& a, const P3& b, const P3& c, const P3& d) {
  {
    const double b0 = double(b[0] - a[0]), b1 = double(b[1] - a[1]), b2 = double(b[2] - a[2]);
    const double c0 = double(c[0] - a[0]), c1 = double(c[1] - a[1]), c2 = double(c[2] - a[2]);
    const double d0 = double(d[0] - a[0]), d1 = double(d[1] - a[1]), d2 = double(d[2] - a[2]);
    const double m0 = c1 * d2 - c2 * d1, m1 = c0 * d2 - c2 * d0, m2 = c0 * d1 - c1 * d0;
    const double det = b0 * m0 - b1 * m1 + b2 * m2;
    const double perm = std::fabs(b0) * (std::fabs(c1 * d2) + std::fabs(c2 * d1)) +
                        std::fabs(b1) * (std::fabs(c0 * d2) + std::fabs(c2 * d0)) +
                        std::fabs(b2) * (std::fabs(c0 * d1) + std::fabs(c1 * d0));
    const double bound = perm * 0x1p-49;
    if (det > bound) return 1;
    if (det < -bound) return -1;
  }
  const int64_t b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
  const i128 c0 = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
  const i128 d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
  const i128 m0 = c1 * d2 - c2 * d1, m1 = c0 * d2 - c2 * d0, m2 = c0 * d1 - c1 * d0;
  // In 128 bits: the minors (within 2^107) split at 2^54, m = h 2^54 + l with 0 <= l < 2^54,
  // h within 2^53; the determinant is H 2^54 + L, H and L sums of products within 2^107, and
  // its sign that of H + floor(L / 2^54), or of L mod 2^54 where that is 0.
  constexpr i128 kLow = (i128(1) << 54) - 1;
  const i128 H = i128(b0) * int64_t(m0 >> 54) - i128(b1) * int64_t(m1 >> 54) + i128(b2) * int64_t(m2 >> 54);
  const i128 L = i128(b0) * int64_t(m0 & kLow) - i128(b1) * int64_t(m1 & kLow) + i128(b2) * int64_t(m2 & kLow);
  const i128 top = H + (L >> 54);
  return top != 0 ? sgn(top) : (L & kLow) != 0;
}

// In doubles where that settles it (Shewchuk's bound: within 3u (1 + 6u) of the sum of the two
// products' magnitudes; the test allows 8u), else in 128 bits.
int orient2(const P3& a, const P3& b, const P3& c, int i, int j) {
  {
    const double l = double(b[size_t(i)] - a[size_t(i)]) * double(c[size_t(j)] - a[size_t(j)]);
    const double r = double(b[size_t(j)] - a[size_t(j)]) * double(c[size_t(i)] - a[size_t(i)]);
    const double det = l - r, bound = (std::fabs(l) + std::fabs(r)) * 0x1p-50;
    if (det > bound) return 1;
    if (det < -bound) return -1;
  }
  return sgn(i128(b[size_t(i)] - a[size_t(i)]) * (c[size_t(j)] - a[size_t(j)]) -
             i128(b[size_t(j)] - a[size_t(j)]) * (c[size_t(i)] - a[size_t(i)]));
}

// p in the closed triangle abc of the plane (i, j).
bool inTri2(const P3& p, const P3& a, const P3& b, const P3& c, int i, int j) {
  const int s0 = orient2(a, b, p, i, j), s1 = orient2(b, c, p, i, j), s2 = orient2(c, a, p, i, j);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// Segment pq (ps, qs: its ends are corners of the triangle too) against triangle t: true where
// they meet anywhere but at those shared ends.
// s1, s2: orient3(t[0], t[1], t[2], p) and (.., q).
bool segHits(const P3& p, const P3& q, bool ps, bool qs, const P3* t, int s1, int s2) {
  if (s1 * s2 > 0) return false;
  if (s1 == 0 && s2 == 0) {  // coplanar: in the plane the triangle leans on least
    const i128 ux = t[1][0] - t[0][0], uy = t[1][1] - t[0][1], uz = t[1][2] - t[0][2];
    const i128 vx = t[2][0] - t[0][0], vy = t[2][1] - t[0][1], vz = t[2][2] - t[0][2];
    const i128 n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    int k = 0;
    for (int m = 1; m < 3; m++)
      if ((n[m] < 0 ? -n[m] : n[m]) > (n[k] < 0 ? -n[k] : n[k])) k = m;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    if (!ps && inTri2(p, t[0], t[1], t[2], i, j)) return true;
    if (!qs && inTri2(q, t[0], t[1], t[2], i, j)) return true;
    for (int e = 0; e < 3; e++) {  // proper crossings of pq with the triangle's edges
      const P3 &a = t[e], &b = t[(e + 1) % 3];
      if (orient2(p, q, a, i, j) * orient2(p, q, b, i, j) < 0 && orient2(a, b, p, i, j) * orient2(a, b, q, i, j) < 0)
        return true;
    }
    return false;
  }
  if ((s1 == 0 && ps) || (s2 == 0 && qs)) return false;  // it touches the plane at a shared corner only
  const int o0 = orient3(p, q, t[0], t[1]), o1 = orient3(p, q, t[1], t[2]), o2 = orient3(p, q, t[2], t[0]);
  return (o0 >= 0 && o1 >= 0 && o2 >= 0) || (o0 <= 0 && o1 <= 0 && o2 <= 0);
}

// Not collinear: some projection has area.
bool proper(const P3* t) {
  return orient2(t[0], t[1], t[2], 0, 1) || orient2(t[0], t[1], t[2], 1, 2) || orient2(t[0], t[1], t[2], 2, 0);
}

// pa, pb: proper(a), proper(b).
// A triangle t's normal (t1 - t0) x (t2 - t0) in doubles, (m0, -m1, m2), and the magnitudes of
// its terms (p0, p1, p2): for orient3(t, u)'s filter.
struct TriN {
  double m0, m1, m2, p0, p1, p2;
};

TriN triN(const P3* t) {
  const double b0 = double(t[1][0] - t[0][0]), b1 = double(t[1][1] - t[0][1]), b2 = double(t[1][2] - t[0][2]);
  const double c0 = double(t[2][0] - t[0][0]), c1 = double(t[2][1] - t[0][1]), c2 = double(t[2][2] - t[0][2]);
  return {b1 * c2 - b2 * c1,
          b0 * c2 - b2 * c0,
          b0 * c1 - b1 * c0,
          std::fabs(b1 * c2) + std::fabs(b2 * c1),
          std::fabs(b0 * c2) + std::fabs(b2 * c0),
          std::fabs(b0 * c1) + std::fabs(b1 * c0)};
}

// na, nb: triN(a), triN(b).
bool clash(const P3* a, const uint32_t* ia, bool pa, const TriN& na, const P3* b, const uint32_t* ib, bool pb,
           const TriN& nb) {
  bool sa[3], sb[3];
  int shared = 0;
  for (int k = 0; k < 3; k++) {
    sa[k] = ia[k] == ib[0] || ia[k] == ib[1] || ia[k] == ib[2];
    sb[k] = ib[k] == ia[0] || ib[k] == ia[1] || ib[k] == ia[2];
    shared += sa[k];
  }
  if (shared == 3) return true;
  // Two proper triangles whose other corners lie strictly on one side of the other's plane meet
  // in the corners they share alone: the tests below say so too, only more slowly.
  // orient3(t, u[k]) = (u[k] - t0) . ((t1 - t0) x (t2 - t0)): the cross product's terms once per
  // triangle, then in doubles under the same bound as orient3's, else orient3 itself; each
  // corner's side of the other triangle found once (0 for the corners they share), for segHits too.
  auto sides = [](const P3* t, const TriN& n, const P3* u, const bool* su, int* o) {
    const double m0 = n.m0, m1 = n.m1, m2 = n.m2, p0 = n.p0, p1 = n.p1, p2 = n.p2;
    int seen = 0;
    bool one = true;  // the corners not shared strictly on one side
    for (int k = 0; k < 3; k++) {
      if (su[k]) {
        o[k] = 0;
        continue;
      }
      const double d0 = double(u[k][0] - t[0][0]), d1 = double(u[k][1] - t[0][1]), d2 = double(u[k][2] - t[0][2]);
      const double det = d0 * m0 - d1 * m1 + d2 * m2;
      const double bound = (std::fabs(d0) * p0 + std::fabs(d1) * p1 + std::fabs(d2) * p2) * 0x1p-49;
      o[k] = det > bound ? 1 : det < -bound ? -1 : orient3(t[0], t[1], t[2], u[k]);
      if (o[k] == 0 || (seen && o[k] != seen)) one = false;
      seen = o[k];
    }
    return one;
  };
  int ob[3], oa[3];  // b's corners against a's plane, a's against b's
  const bool sepB = sides(a, na, b, sb, ob);
  if (pa && pb && sepB) return false;
  const bool sepA = sides(b, nb, a, sa, oa);
  if (pa && pb && sepA) return false;
  for (int k = 0; k < 3; k++) {
    const int l = (k + 1) % 3;
    if (!(sa[k] && sa[l]) && segHits(a[k], a[l], sa[k], sa[l], b, oa[k], oa[l])) return true;
    if (!(sb[k] && sb[l]) && segHits(b[k], b[l], sb[k], sb[l], a, ob[k], ob[l])) return true;
  }
  return false;
}

}  // namespace

int gridOrient3(const GridPoint& a, const GridPoint& b, const GridPoint& c, const GridPoint& d) {
  return orient3(a, b, c, d);
}

size_t roundingClashes(const Mesh& m, size_t f0, double grid) {
  const size_t nf = m.F.size() - f0;
  if (!nf) return 0;
  Box all;
  for (size_t f = f0; f < m.F.size(); f++)
    for (uint32_t c : m.F[f]) all.add(m.V[c]);
  const V3 ext = all.size();
  const double span = std::max({ext.x, ext.y, ext.z}), thin = 1e-6 * span;
  // Rounding moves a corner by at most half a grid step: only triangles near a feature far below
  // the extent (a short edge, a small height) can cross another. Each is tested exactly against
  // every triangle whose box comes within a few grid steps of its own.
  std::vector<std::array<P3, 3>> P(nf);
  std::vector<Box> box(nf);
  std::vector<size_t> sus;
  // Each vertex on the grid once (v / grid is an integer where v is on the grid: exact, as
  // llround gives it; else llround itself).
  auto onGrid = [&](double x) {
    const double q = x / grid, r = (q + 0x1.8p52) - 0x1.8p52;
    return r == q && std::fabs(q) < 0x1p52 ? int64_t(r) : int64_t(std::llround(q));
  };
  std::vector<P3> G(m.V.size());
  std::vector<char> gridded(m.V.size(), 0);
  for (size_t f = f0; f < m.F.size(); f++)
    for (uint32_t c : m.F[f])
      if (!gridded[c]) G[c] = {onGrid(m.V[c].x), onGrid(m.V[c].y), onGrid(m.V[c].z)}, gridded[c] = 1;
  for (size_t f = 0; f < nf; f++) {
    const auto& t = m.F[f0 + f];
    Box& bx = box[f];
    for (int k = 0; k < 3; k++) {
      const V3& v = m.V[t[size_t(k)]];
      P[f][size_t(k)] = G[t[size_t(k)]];
      for (int d = 0; d < 3; d++) bx.min[d] = std::min(bx.min[d], v[d]), bx.max[d] = std::max(bx.max[d], v[d]);
    }
    const V3 &a = m.V[t[0]], &b = m.V[t[1]], &c = m.V[t[2]];
    const double ab = norm(b - a), bc = norm(c - b), ca = norm(a - c);
    const double l = std::max({ab, bc, ca}), s = std::min({ab, bc, ca});
    if (s < thin || norm(cross(b - a, c - a)) < thin * l) sus.push_back(f);
  }
  const double pad = 4 * grid;
  std::vector<std::pair<size_t, size_t>> hits;
  // The triangles in a grid of cells over the mesh's box, each in the cells its box (grown by
  // pad) meets: those that can come near f's box share a cell with it. Cells of an eighth of the
  // extent, in x, y and z; each sus triangle's candidates are the triangles of its cells.
  constexpr int kCells = 8;
  const V3 lo = all.min;
  const double cs = std::max(span, 1e-300) / kCells;
  auto cellOf = [&](double x, int k) { return std::clamp(int(std::floor((x - lo[k]) / cs)), 0, kCells - 1); };
  auto range = [&](const Box& b, double g, int* c0, int* c1) {
    for (int k = 0; k < 3; k++) c0[k] = cellOf(b.min[k] - g, k), c1[k] = cellOf(b.max[k] + g, k);
  };
  std::vector<uint32_t> start(kCells * kCells * kCells + 1, 0), items;
  for (int pass = 0; pass < 2; pass++) {
    std::vector<uint32_t> fill;
    if (pass) {
      for (size_t c = 1; c < start.size(); c++) start[c] += start[c - 1];
      items.resize(start.back());
      fill.assign(start.begin(), start.end() - 1);
    }
    for (size_t g = 0; g < nf; g++) {
      int c0[3], c1[3];
      range(box[g], pad, c0, c1);
      for (int x = c0[0]; x <= c1[0]; x++)
        for (int y = c0[1]; y <= c1[1]; y++)
          for (int z = c0[2]; z <= c1[2]; z++) {
            const size_t c = size_t((x * kCells + y) * kCells + z);
            if (pass)
              items[fill[c]++] = uint32_t(g);
            else
              start[c + 1]++;
          }
    }
  }
  std::vector<uint32_t> seen(nf, 0xFFFFFFFFu);
  std::vector<int8_t> prop(nf, -1);  // proper(P[f]) and triN(P[f]), once needed
  std::vector<TriN> tn(nf);
  auto isProper = [&](size_t f) {
    if (prop[f] < 0) prop[f] = proper(P[f].data()), tn[f] = triN(P[f].data());
    return prop[f] != 0;
  };
  for (size_t f : sus) {
    int c0[3], c1[3];
    range(box[f], 0, c0, c1);
    for (int x = c0[0]; x <= c1[0]; x++)
      for (int y = c0[1]; y <= c1[1]; y++)
        for (int z = c0[2]; z <= c1[2]; z++) {
          const size_t c = size_t((x * kCells + y) * kCells + z);
          for (uint32_t i = start[c]; i < start[c + 1]; i++) {
            const size_t g = items[i];
            if (g == f || seen[g] == f) continue;
            seen[g] = uint32_t(f);
            bool apart = false;
            for (int k = 0; k < 3; k++)
              apart |= box[f].min[k] > box[g].max[k] + pad || box[g].min[k] > box[f].max[k] + pad;
            if (apart || !clash(P[f].data(), m.F[f0 + f].data(), isProper(f), tn[f], P[g].data(), m.F[f0 + g].data(),
                                isProper(g), tn[g]))
              continue;
            hits.push_back({std::min(f, g), std::max(f, g)});
          }
        }
  }
  std::sort(hits.begin(), hits.end());
  return size_t(std::unique(hits.begin(), hits.end()) - hits.begin());
}

}  // namespace gk::cu
