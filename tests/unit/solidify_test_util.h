// solidify_test_util.h: what the solidify unit tests share (test_solidify.cpp,
// test_solidify_bounds.cpp, test_solidify_unions.cpp): the exact self-intersection count, the
// reach past the prisms, the invariants of a solid, jittered octet struts, the small frame
// around a sphere and the node-bound check.
#pragma once
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <numbers>
#include <random>

#include "hull3.h"
#include "lattice.h"
#include "lattice_graph.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "scene.h"
#include "solid_check.h"
#include "solidify.h"
#include "test_meshes.h"
#include "octet_lines.h"

namespace soltest {
using namespace gk;
using testmesh::kDirs110;
using testmesh::octetLines;

// True when segment pq crosses triangle abc properly (not merely touching), with a tolerance
// relative to the triangle's size.
inline bool segmentHitsTriangle(V3 p, V3 q, V3 a, V3 b, V3 c) {
  const V3 nrm = cross(b - a, c - a);
  const double area2 = norm(nrm);
  if (!(area2 > 0)) return false;
  const double scale = std::max({norm(b - a), norm(c - a), norm(c - b)});
  const double eps = 1e-9 * scale * area2;
  const double dp = dot(nrm, p - a), dq = dot(nrm, q - a);
  if (!((dp > eps && dq < -eps) || (dp < -eps && dq > eps))) return false;
  const V3 x = p + (q - p) * (dp / (dp - dq));
  const double w0 = dot(cross(b - a, x - a), nrm), w1 = dot(cross(c - b, x - b), nrm),
               w2 = dot(cross(a - c, x - c), nrm);
  const double e2 = 1e-9 * area2 * area2;
  return w0 > e2 && w1 > e2 && w2 > e2;
}

// Number of pairs of triangles that intersect, ignoring pairs that share a vertex (by index or
// by position). Sweep and prune on x.
inline size_t intersectingPairs(const Mesh& m) {
  const size_t T = m.F.size();
  std::vector<Box> bb(T);
  for (size_t i = 0; i < T; ++i)
    for (int k = 0; k < 3; ++k) bb[i].add(m.V[m.F[i][k]]);
  std::vector<size_t> order(T);
  for (size_t i = 0; i < T; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return bb[a].min.x < bb[b].min.x; });
  auto same = [](V3 a, V3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  size_t hits = 0;
  for (size_t x = 0; x < T; ++x) {
    const size_t i = order[x];
    for (size_t y = x + 1; y < T && bb[order[y]].min.x <= bb[i].max.x; ++y) {
      const size_t j = order[y];
      if (bb[j].min.y > bb[i].max.y || bb[j].max.y < bb[i].min.y || bb[j].min.z > bb[i].max.z ||
          bb[j].max.z < bb[i].min.z)
        continue;
      bool share = false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) share |= m.F[i][a] == m.F[j][b] || same(m.V[m.F[i][a]], m.V[m.F[j][b]]);
      if (share) continue;
      const V3 A[3] = {m.V[m.F[i][0]], m.V[m.F[i][1]], m.V[m.F[i][2]]};
      const V3 B[3] = {m.V[m.F[j][0]], m.V[m.F[j][1]], m.V[m.F[j][2]]};
      bool hit = false;
      for (int e = 0; e < 3 && !hit; ++e) {
        hit |= segmentHitsTriangle(A[e], A[(e + 1) % 3], B[0], B[1], B[2]);
        hit |= segmentHitsTriangle(B[e], B[(e + 1) % 3], A[0], A[1], A[2]);
      }
      hits += hit;
    }
  }
  return hits;
}

// How far the solid reaches past the prisms: the largest (distance to the nearest segment's
// axis - that segment's radius there) over the vertices. Never more than the hulls' snapping.
inline double reachPastPrisms(const Mesh& m, const Lines& ls, double radius) {
  double worst = -INFINITY;
  for (const V3& p : m.V) {
    double best = INFINITY;
    for (const Seg& sg : ls) {
      const V3 d = sg.b - sg.a;
      const double dd = dot(d, d);
      if (!(dd > 0)) continue;
      const double t = std::clamp(dot(p - sg.a, d) / dd, 0.0, 1.0);
      const double ra = sg.ra > 0 ? sg.ra : radius, rb = sg.rb > 0 ? sg.rb : radius;
      best = std::min(best, norm(sg.a + d * t - p) - (ra + (rb - ra) * t));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The invariants every solidify result must have; with segments, also that no vertex lies
// outside the prisms (beyond snapping, or beyond reachTol when given: a union's cut loops lie on
// chords of its surface).
inline void checkSolid(const Mesh& m, size_t components, bool bruteForce = true, const Lines* ls = nullptr,
                       double radius = 0, double reachTol = -1) {
  const MeshStats s = analyze(m);
  CHECK(s.boundary_edges == 0);
  CHECK(s.nonmanifold_edges == 0);
  CHECK(s.nonmanifold_vertices == 0);
  CHECK(s.oriented);
  CHECK(s.components == components);
  // No triangle with collinear corners: exactly (a union's vertices, rounded to doubles, may
  // leave a corner within rounding of its opposite edge).
  CHECK(solidcheck::selfIntersections(m).degenerate == 0);
  CHECK(s.volume > 0);
  CHECK(std::fabs(s.volume - signedVolume(m)) <= 1e-9 * std::fabs(s.volume));
  if (bruteForce) CHECK(intersectingPairs(m) == 0);
  if (ls) CHECK(reachPastPrisms(m, *ls, radius) < (reachTol >= 0 ? reachTol : 1e-6 * norm(m.bbox().size())));
}

// Struts between the FCC nodes (cell a, n cells per axis, from the origin) that are nearest
// solidify(ls) at radius 1 with 8 sides: one closed shell, its volume within tol (relative) of
// the ray-integrated union of the same prisms.
inline SolidifyStats solidifyNearUnion(const Lines& ls, double tol) {
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
  checkSolid(m, 1);
  const UnionVolumeInfo uv = unionVolume(ls, 1, 8);
  CHECK(testmesh::relDiff(signedVolume(m), uv.volume) < tol);
  return st;
}

// neighbours, each node jittered by up to `jitter` per axis.
inline Lines octetStruts(int cells, double a, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int N = 2 * cells;  // half-cell grid
  auto id = [&](int i, int j, int k) { return (i * (N + 1) + j) * (N + 1) + k; };
  std::vector<V3> pos((N + 1) * (N + 1) * (N + 1));
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j)
      for (int k = 0; k <= N; ++k) pos[id(i, j, k)] = V3{i * a / 2 + u(rng), j * a / 2 + u(rng), k * a / 2 + u(rng)};
  Lines out;
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j)
      for (int k = 0; k <= N; ++k) {
        if ((i + j + k) % 2) continue;
        for (V3 d : kDirs110) {
          const int i2 = i + int(d.x), j2 = j + int(d.y), k2 = k + int(d.z);
          if (i2 < 0 || j2 < 0 || k2 < 0 || i2 > N || j2 > N || k2 > N) continue;
          out.push_back({pos[id(i, j, k)], pos[id(i2, j2, k2)]});
        }
      }
  return out;
}

// The frame pipeline in small, shared by the tests below: a 3-cell octet lattice of 10 mm cells
// around sphereBall(), carved and eroded for struts of radius r and 1 mm clearance, to be split
// on kSphereFramePlane.
inline const Plane kSphereFramePlane{{0, 0, 1.3}, {0, 0, 1}};
inline Mesh sphereBall() { return testmesh::icosphere(9, 3); }
inline Lines sphereFrame(const Scene& scene, double r) {
  return erode(carve(translate(octetLines(3, 10), {-15, -15, -15}), scene), scene, r + 1);
}

// Checks solidify's clearance guarantee on points sampled over m's surface (vertices, edge
// midpoints, face centres and points near each corner): each is within its radius of a centre
// line of ls (up to the hulls' snapping) or inside one of st.nodeBounds. Returns how many
// points needed a ball (so a test can see the bounds mattered), and counts the points that
// were covered by neither into `outside`.
inline size_t checkNodeBounds(const Mesh& m, const Lines& ls, double radius, const SolidifyStats& st, size_t& outside) {
  const double tol = 1e-6 * norm(m.bbox().size());
  size_t needed = 0;
  outside = 0;
  auto inLines = [&](V3 p) {
    for (const Seg& sg : ls) {
      const V3 d = sg.b - sg.a;
      const double dd = dot(d, d);
      const double t = dd > 0 ? std::clamp(dot(p - sg.a, d) / dd, 0.0, 1.0) : 0.0;
      const double ra = sg.ra > 0 ? sg.ra : radius, rb = sg.rb > 0 ? sg.rb : radius;
      if (norm(sg.a + d * t - p) <= ra + (rb - ra) * t + tol) return true;
    }
    return false;
  };
  auto inBall = [&](V3 p) {
    for (const NodeBound& b : st.nodeBounds)
      if (norm(p - b.c) <= b.R) return true;
    return false;
  };
  auto sample = [&](V3 p) {
    if (inLines(p)) return;
    ++needed;
    if (!inBall(p)) ++outside;
  };
  for (const V3& p : m.V) sample(p);
  for (const auto& f : m.F) {
    const V3 a = m.V[f[0]], b = m.V[f[1]], c = m.V[f[2]];
    sample((a + b + c) / 3);
    sample((a + b) * 0.5);
    sample((b + c) * 0.5);
    sample((c + a) * 0.5);
    sample(a * 0.8 + b * 0.1 + c * 0.1);
    sample(a * 0.1 + b * 0.8 + c * 0.1);
    sample(a * 0.1 + b * 0.1 + c * 0.8);
  }
  return needed;
}

}  // namespace soltest
