// convex_union_detail.h: convex_union's plane-based geometry, shared by its sources.
// Planes a x + b y + c z <= d in integer units of a local frame, |a|, |b|, |c| <= 2^23 and
// |d| <= 3 * 2^23 * (2^26 + 2^10) < 2^52 (points within 2^26 units). A vertex, three planes, is
// the homogeneous point (X, Y, Z, W) by Cramer's rule: |W| <= 6 * 2^69 < 2^72,
// |X| <= 6 * 2^46 * 2^52 < 2^101. A vertex against a plane is the sign of a X + b Y + c Z - d W,
// at most 3 * 2^23 * 2^101 + 2^52 * 2^72 < 2^126: exact in __int128.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "convex_union.h"

namespace gk::cu {

using i128 = __int128;

constexpr double kNormalScale = double(1 << 23);  // a unit normal's components, times this
constexpr double kHalf = double(1 << 26);         // the polytopes' box reaches this far (units)
constexpr int64_t kM = int64_t(1) << 27;          // the box planes (starting polygons)

struct IPlane {
  int64_t a, b, c, d;
};
// Plane references: P[2k] and P[2k + 1] are one plane facing both ways (ref ^ 1 flips a plane);
// refs 0..11 are the box planes, -x, +x, -y, +y, -z, +z <= kM.

struct HV {
  i128 X, Y, Z, W;  // W > 0
};

// A polygon corner: the exact vertex of its three planes (pl), and it divided out in doubles
// (x = X / W within 6u, u = 2^-53: X and W each within 2u, 1 / W and the product rounded).
struct Corner {
  HV v;
  double x, y, z;
  int pl[3];
};

// A convex polygon on plane S (outward S's normal): the points of S behind every edge plane,
// corner k between E[k - 1] and E[k] (C[k], when filled), counter-clockwise seen from outside.
struct Poly {
  int S = 0;
  std::vector<int> E;
  std::vector<Corner> C;
  int piece = 0;
  int open = -1;   // >= 0: on an open plane, this loop group's: left out, its outline a loop
  double ball[4];  // a ball about the corners (centre, radius; units), once balled
  bool balled = false;
};

using Loops = std::vector<std::vector<uint32_t>>;

struct Frame {
  V3 origin;
  double unit = 1;  // mm per integer unit
  double grid = 0;  // > 0: output vertices rounded to multiples of this (outputGrid)
};

HV vertexOf(const std::vector<IPlane>& P, int s, int e1, int e2);

inline int orient(const std::vector<IPlane>& P, const HV& v, int q) {
  const IPlane& p = P[size_t(q)];
  const i128 t = i128(p.a) * v.X + i128(p.b) * v.Y + i128(p.c) * v.Z - i128(p.d) * v.W;
  return (t > 0) - (t < 0);
}

Corner cornerOf(const std::vector<IPlane>& P, int s, int e1, int e2);

// orient of a corner, the same sign: a x + b y + c z - d in doubles where that settles it, else 0
// at once for one of its own planes, else exactly. Its error: x, y, z within 6u (u = 2^-53) of the
// exact ratios, a, b, c, d exact (under 2^53), four products and three sums within 4u/(1 - 4u) of
// the sum of their magnitudes S: under 10.1u S in all, and the test allows 32u S (S computed in
// doubles, within 4u of its own value).
inline int orient(const std::vector<IPlane>& P, const Corner& c, int q) {
  const IPlane& p = P[size_t(q)];
  const double ax = double(p.a) * c.x, by = double(p.b) * c.y, cz = double(p.c) * c.z, d = double(p.d);
  const double t = ax + by + cz - d;
  const double bound = (std::fabs(ax) + std::fabs(by) + std::fabs(cz) + std::fabs(d)) * 0x1p-48;
  if (t > bound) return 1;
  if (t < -bound) return -1;
  if ((q | 1) == (c.pl[0] | 1) || (q | 1) == (c.pl[1] | 1) || (q | 1) == (c.pl[2] | 1)) return 0;
  return orient(P, c.v, q);
}

// The square of the box planes on plane s, the two axes its normal leans on least.
inline Poly boxQuad(const std::vector<IPlane>& P, int s) {
  const IPlane& p = P[size_t(s)];
  const int64_t n[3] = {p.a, p.b, p.c};
  int k = 0;
  for (int t = 1; t < 3; t++)
    if ((n[t] < 0 ? -n[t] : n[t]) > (n[k] < 0 ? -n[k] : n[k])) k = t;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Poly q;
  q.S = s;
  q.E = {4 * i + 2, 4 * j + 2, 4 * i, 4 * j};
  if (n[k] < 0) std::swap(q.E[1], q.E[3]);
  return q;
}

// The pieces' planes in a frame: P (box planes, then the distinct input planes, each both ways),
// per piece with an interior its sorted plane refs Q and its box.
struct Quantized {
  std::vector<IPlane> P;
  std::vector<std::vector<int>> Q;
  std::vector<Box> qbox;
  std::vector<int> openRefs;       // the open planes' refs, in the order first given
  size_t planes = 0, snapped = 0;  // ConvexUnionStats' counts
};

void quantize(const std::vector<UnionPolytope>& pieces, const Frame& fr, Quantized& qz, ConvexUnionStats& st);

// One try at the union of the quantized pieces in frame fr (loops: see meshPolygons).
bool unionOf(const Quantized& qz, const Frame& fr, Mesh& out, ConvexUnionStats& st, Loops& loops);

inline bool boxesMeet(const Box& a, const Box& b, double m) {
  for (int k = 0; k < 3; k++)
    if (a.min[k] > b.max[k] + m || b.min[k] > a.max[k] + m) return false;
  return true;
}

Box piecesBox(const std::vector<UnionPolytope>& pieces);

// convexUnion's frame for pieces in box all: centred, a unit of 2^-26 of half the extent.
Frame frameOf(const Box& all);

// convexUnion's tries, until the rounded mesh has no clash, into best (a new mesh) and its loops:
// try k < 8 in base with its unit scaled by 1 + 0.0173 k and its origin moved by (0.31, 0.57,
// 0.83) k units; first: try 0's planes, when quantized already. True when best is a closed
// 2-manifold (but for the loops).
bool unionTries(const std::vector<UnionPolytope>& pieces, const Frame& base, const Quantized* first, Mesh& best,
                ConvexUnionStats& st, Loops& loops);

// m appended to out (moved by *by when given), l's vertex indices to loops (when given) as out's.
void appendLoops(const Mesh& m, const Loops& l, Mesh& out, Loops* loops, const V3* by = nullptr);

// The polygons' mesh: their corners merged where equal, every vertex on another polygon's edge
// inserted there, each polygon triangulated but those on open planes, whose outlines (per group,
// nOpen of them) go to loops instead; then its edges and fans counted into st. True when the mesh
// is a 2-manifold closed but for the loops.
bool meshPolygons(const std::vector<IPlane>& P, const Frame& fr, const std::vector<Poly>& polys, Mesh& out,
                  ConvexUnionStats& st, size_t nOpen, Loops& loops);

// The step of the grid the output vertices are rounded to: a power of two with every coordinate
// of b within 2^52 steps (the doubles' spacing at b's largest coordinate), so the exact check
// below works on 53-bit integers.
double outputGrid(const Box& b);

// The rounding check's orientation of d against the plane of a, b, c (points on the grid, each
// coordinate within 2^52 steps): the sign of (b - a) . ((c - a) x (d - a)), exactly.
using GridPoint = std::array<int64_t, 3>;
int gridOrient3(const GridPoint& a, const GridPoint& b, const GridPoint& c, const GridPoint& d);

// Triangle pairs from f0 on that meet beyond the corners they share, exactly on the grid (every
// vertex a multiple of grid); only triangles near a feature under 1e-6 of the extent are tested.
size_t roundingClashes(const Mesh& m, size_t f0, double grid);

}  // namespace gk::cu
