// pull_test.cpp: does a part stand in the way of pulling the artefact out (blockedVertices, fit.h).
#include "fit.h"
#include "work.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

#include "parallel.h"

namespace gk {

// The rays are few (one per artefact vertex) and the part is big (millions of triangles at 24
// cells), so the vertices go into a grid across dir and each triangle, streamed once, tests
// the vertices under its shadow: no acceleration structure over the part. It replaced an Embree
// BVH of the part (built for this one batch of occlusion rays), which held ~100 bytes a
// triangle: building it cost more than all the rays, and at 24 cells it was most of the peak memory.
size_t blockedVertices(const Mesh& part, const Mesh& artefact, V3 dir, double* work) {
  const size_t nv = artefact.V.size();
  if (nv == 0 || part.F.empty()) return 0;
  const double dl = norm(dir);
  if (!(dl > 0) || !std::isfinite(dl)) return 0;
  const V3 d = dir / dl;
  // u, w, d: an orthonormal frame; a point's shadow is (p.u, p.w), its height p.d.
  const V3 helper = std::fabs(d.x) < 0.6 ? V3{1, 0, 0} : V3{0, 1, 0};
  const V3 u = normalized(cross(d, helper)), w = cross(d, u);
  struct P {
    double x, y, h;
  };
  std::vector<P> pv(nv);
  double umin = INFINITY, wmin = INFINITY, umax = -INFINITY, wmax = -INFINITY;
  for (size_t k = 0; k < nv; k++) {
    const V3& v = artefact.V[k];
    pv[k] = {dot(v, u), dot(v, w), dot(v, d)};
    if (!std::isfinite(pv[k].x + pv[k].y + pv[k].h)) continue;
    umin = std::min(umin, pv[k].x), umax = std::max(umax, pv[k].x), wmin = std::min(wmin, pv[k].y),
    wmax = std::max(wmax, pv[k].y);
  }
  if (!(umin <= umax && wmin <= wmax)) return 0;
  // About two vertices a cell, at most 4096 cells a side.
  const double area = std::max((umax - umin) * (wmax - wmin), 1e-300);
  double cs = std::sqrt(2 * area / double(nv));
  cs = std::max({cs, (umax - umin) / 4096, (wmax - wmin) / 4096, 1e-12 * std::max(umax - umin, wmax - wmin), 1e-300});
  const int gx = std::max(1, int(std::floor((umax - umin) / cs)) + 1),
            gy = std::max(1, int(std::floor((wmax - wmin) / cs)) + 1);
  auto cellX = [&](double x) { return std::clamp(int(std::floor((x - umin) / cs)), 0, gx - 1); };
  auto cellY = [&](double y) { return std::clamp(int(std::floor((y - wmin) / cs)), 0, gy - 1); };
  // Counting sort of the vertices by cell.
  std::vector<uint32_t> start(size_t(gx) * gy + 1, 0), items(nv);
  std::vector<uint32_t> cellOfV(nv, UINT32_MAX);
  for (size_t k = 0; k < nv; k++) {
    if (!std::isfinite(pv[k].x + pv[k].y + pv[k].h)) continue;
    cellOfV[k] = uint32_t(cellY(pv[k].y)) * uint32_t(gx) + uint32_t(cellX(pv[k].x));
    start[cellOfV[k] + 1]++;
  }
  for (size_t c = 1; c < start.size(); c++) start[c] += start[c - 1];
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < nv; k++)
      if (cellOfV[k] != UINT32_MAX) items[fill[cellOfV[k]]++] = uint32_t(k);
  }
  // Per cell, the lowest vertex: a triangle wholly below it blocks none of the cell's vertices.
  std::vector<double> lowest(size_t(gx) * gy, INFINITY);
  for (size_t k = 0; k < nv; k++)
    if (cellOfV[k] != UINT32_MAX) lowest[cellOfV[k]] = std::min(lowest[cellOfV[k]], pv[k].h);
  // And per block of 8 x 8 cells, and overall: most of a half's triangles are below every
  // vertex near them, and these reject them before any row is walked, which is most of
  // pullblocked's work on a fine frame.
  constexpr int kBlock = 8;
  const int bgx = (gx + kBlock - 1) / kBlock, bgy = (gy + kBlock - 1) / kBlock;
  std::vector<double> blockLowest(size_t(bgx) * bgy, INFINITY);
  double lowestAll = INFINITY;
  for (int j = 0; j < gy; j++)
    for (int i = 0; i < gx; i++) {
      double& b = blockLowest[size_t(j / kBlock) * bgx + i / kBlock];
      b = std::min(b, lowest[size_t(j) * gx + i]);
      lowestAll = std::min(lowestAll, b);
    }
  const unsigned nt = std::max(1u, maxThreads());
  std::vector<std::vector<uint8_t>> blocked(nt, std::vector<uint8_t>(nv, 0));
  std::vector<double> visited(nt, 0);
  const size_t pn = part.V.size();
  tick(uint64_t(nv) + uint64_t(gx) * uint64_t(gy));  // the vertices binned and the grid, done by now
  parallelFor(part.F.size(), 4096, [&](size_t b, size_t e, unsigned wk) {
    uint8_t* hit = blocked[wk].data();
    double seen = 0, ticked = 0;  // the work, summed here: visited[] entries share a cache line between threads
    for (size_t f = b; f < e; f++) {
      const auto& t = part.F[f];
      if (t[0] >= pn || t[1] >= pn || t[2] >= pn) continue;
      const V3 &A = part.V[t[0]], &B = part.V[t[1]], &C = part.V[t[2]];
      const double ah = dot(A, d), bh = dot(B, d), ch = dot(C, d);
      const double hmax = std::max({ah, bh, ch});
      if (hmax < lowestAll) continue;  // below every vertex
      const double ax = dot(A, u), ay = dot(A, w), bx = dot(B, u), by = dot(B, w), cx = dot(C, u), cy = dot(C, w);
      const double area2 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
      if (!(std::fabs(area2) > 0) || !std::isfinite(area2 + ah + bh + ch)) continue;  // edge-on or broken
      const double tx0 = std::min({ax, bx, cx}), tx1 = std::max({ax, bx, cx});
      const double ty0 = std::min({ay, by, cy}), ty1 = std::max({ay, by, cy});
      if (tx1 < umin || tx0 > umax || ty1 < wmin || ty0 > wmax) continue;
      const int i0 = cellX(tx0), i1 = cellX(tx1), j0 = cellY(ty0), j1 = cellY(ty1);
      bool reaches = false;  // is some block under the triangle's box lower than its top?
      for (int bj = j0 / kBlock; bj <= j1 / kBlock && !reaches; bj++)
        for (int bi = i0 / kBlock; bi <= i1 / kBlock && !reaches; bi++)
          reaches = hmax >= blockLowest[size_t(bj) * bgx + bi];
      if (!reaches) continue;
      const double sgn = area2 > 0 ? 1 : -1;
      const double ex[3] = {ax, bx, cx}, ey[3] = {ay, by, cy};
      const double pad = 1e-6 * cs;
      seen += 8;
      for (int j = j0; j <= j1; j++) {
        // Only the cells of this row that the triangle crosses: its x-range inside the row's
        // strip (padded by a hair, so rounding adds cells and never drops one). A strut's long
        // thin triangles lie diagonally across the grid, and their bounding boxes were mostly
        // empty cells, each still tested against the per-cell lowest vertex below.
        int a0 = i0, a1 = i1;
        if (j0 < j1) {
          const double ylo = j == 0 ? -INFINITY : wmin + j * cs - pad;
          const double yhi = j == gy - 1 ? INFINITY : wmin + (j + 1) * cs + pad;
          double xlo = INFINITY, xhi = -INFINITY;
          for (int k = 0; k < 3; k++) {
            const double px = ex[k], py = ey[k], qx = ex[(k + 1) % 3], qy = ey[(k + 1) % 3];
            double t0 = 0, t1 = 1;
            if (py == qy) {
              if (py < ylo || py > yhi) continue;
            } else {
              double s0 = (ylo - py) / (qy - py), s1 = (yhi - py) / (qy - py);
              if (s0 > s1) std::swap(s0, s1);
              t0 = std::max(t0, s0), t1 = std::min(t1, s1);
              if (!(t0 <= t1)) continue;
            }
            const double x0 = px + (qx - px) * t0, x1 = px + (qx - px) * t1;
            xlo = std::min({xlo, x0, x1}), xhi = std::max({xhi, x0, x1});
          }
          if (!(xlo <= xhi)) continue;
          a0 = std::max(i0, cellX(xlo - pad)), a1 = std::min(i1, cellX(xhi + pad));
        }
        seen += double(a1 - a0 + 1);
        for (int i = a0; i <= a1; i++) {
          const size_t c = size_t(j) * size_t(gx) + size_t(i);
          if (hmax < lowest[c]) continue;
          seen += start[c + 1] - start[c];
          for (uint32_t q = start[c]; q < start[c + 1]; q++) {
            const uint32_t k = items[q];
            if (hit[k]) continue;
            const P& p = pv[k];
            if (p.h > hmax) continue;  // the triangle is wholly behind the vertex
            // Inside the shadow, edges included (a ray along a shared edge is blocked).
            const double e0 = sgn * ((bx - ax) * (p.y - ay) - (by - ay) * (p.x - ax));
            const double e1 = sgn * ((cx - bx) * (p.y - by) - (cy - by) * (p.x - bx));
            const double e2 = sgn * ((ax - cx) * (p.y - cy) - (ay - cy) * (p.x - cx));
            if (e0 < 0 || e1 < 0 || e2 < 0) continue;
            // The triangle's height over the vertex's shadow, by barycentric weights.
            const double sum = e0 + e1 + e2;
            const double th = (e1 * ah + e2 * bh + e0 * ch) / sum;
            if (th >= p.h) hit[k] = 1;
          }
        }
      }
      tick(units(seen - ticked)), ticked = seen;  // this triangle's cells and tests, as it goes (--max-steps)
    }
    visited[wk] += seen;
  });
  if (work) {
    *work = double(nv) + double(gx) * double(gy);
    for (double x : visited) *work += x;
  }
  size_t count = 0;
  for (size_t k = 0; k < nv; k++) {
    bool any = false;
    for (unsigned t = 0; t < nt; t++) any |= blocked[t][k] != 0;
    count += any;
  }
  return count;
}

}  // namespace gk
