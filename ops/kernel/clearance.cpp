// clearance.cpp: support near the artefact, node balls, and the certified clearance of a solid (fit.h).
#include "fit.h"
#include "work.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

#include "fit_detail.h"
#include "parallel.h"

namespace gk {

using namespace fitdetail;

// ---------------------------------------------------------------------------------------------
// support

double supportLength(const Lines& segs, const Scene& scene, double reach, double piece) {
  if (piece <= 0) piece = reach / 8;
  if (!(piece > 0)) return 0;
  std::vector<double> per(segs.size(), 0);
  parallelFor(segs.size(), 64, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; k++) nearPieces(segs[k], scene, reach, piece, [&](V3, double len) { per[k] += len; });
  });
  double total = 0;
  for (double x : per) total += x;
  return total;
}

// ---------------------------------------------------------------------------------------------
// node balls

Lines failingBalls(const Lines& balls, const Scene& scene, double clearance) {
  std::vector<char> bad(balls.size(), 0);
  parallelFor(balls.size(), 4000, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; k++) {
      double need = std::max(balls[k].ra, balls[k].rb) + clearance;
      bad[k] = scene.distance(balls[k].a, need) < need;
    }
  });
  Lines out;
  for (size_t k = 0; k < balls.size(); k++)
    if (bad[k]) out.push_back(balls[k]);
  return out;
}

Lines cutBalls(const Lines& segs, const Lines& balls, double extra, double* work) {
  if (balls.empty()) return segs;
  double tested = double(balls.size());
  tick(balls.size());  // their sort
  // Balls sorted by x, so each segment tests only those whose x range it can reach.
  std::vector<Seg> bs(balls.begin(), balls.end());
  std::sort(bs.begin(), bs.end(), [](const Seg& p, const Seg& q) { return p.a.x < q.a.x; });
  double rmax = 0;
  for (const Seg& b : bs) rmax = std::max(rmax, std::max(b.ra, b.rb) + extra);
  Lines out;
  std::vector<std::pair<double, double>> cuts;
  for (const Seg& g : segs) {
    V3 d = g.b - g.a;
    double L2 = dot(d, d);
    double x0 = std::min(g.a.x, g.b.x) - rmax, x1 = std::max(g.a.x, g.b.x) + rmax;
    auto it = std::lower_bound(bs.begin(), bs.end(), x0, [](const Seg& p, double x) { return p.a.x < x; });
    cuts.clear();
    tested += 4;
    const double before = tested - 4;
    for (; it != bs.end() && it->a.x <= x1; ++it) {
      tested += 1;
      double rr = std::max(it->ra, it->rb) + extra;
      if (L2 <= 0) {
        if (norm(g.a - it->a) < rr) cuts.push_back({0, 1});
        continue;
      }
      // |a + t d - c| < rr: a quadratic in t
      V3 f = g.a - it->a;
      double bq = dot(f, d), cq = dot(f, f) - rr * rr;
      double disc = bq * bq - L2 * cq;
      if (disc <= 0) continue;
      double sq = std::sqrt(disc);
      double t0 = (-bq - sq) / L2, t1 = (-bq + sq) / L2;
      if (t1 <= 0 || t0 >= 1) continue;
      cuts.push_back({std::max(0.0, t0), std::min(1.0, t1)});
    }
    tick(units(tested - before));  // this segment's ball tests, as it goes (--max-steps)
    keepUncut(g, cuts, 1e-9 * std::max(1.0, std::sqrt(L2)), out);
  }
  if (work) *work = tested;
  return out;
}

// ---------------------------------------------------------------------------------------------
// certified clearance

ClearanceCert certifyClearance(const Mesh& part, const Scene& scene, double clearance, int depth) {
  struct Acc {
    double lb = INFINITY, meas = INFINITY;
    std::vector<V3> failing;
    size_t q = 0;
  };
  const unsigned nt = std::max(1u, maxThreads());
  std::vector<Acc> acc(nt);
  const size_t nv = part.V.size();
  parallelFor(part.F.size(), 4000, [&](size_t b, size_t e, unsigned w) {
    Acc& A = acc[w];
    struct T {
      V3 a, b, c;
      int level;
    };
    std::vector<T> stack;
    for (size_t k = b; k < e; k++) {
      const auto& f = part.F[k];
      if (f[0] >= nv || f[1] >= nv || f[2] >= nv) continue;
      stack.push_back({part.V[f[0]], part.V[f[1]], part.V[f[2]], 0});
      while (!stack.empty()) {
        T t = stack.back();
        stack.pop_back();
        V3 m = (t.a + t.b + t.c) / 3.0;
        double R = std::max({norm(t.a - m), norm(t.b - m), norm(t.c - m)});
        // Enough to know: is m farther than clearance + R? (the query stops early beyond that)
        double need = clearance + R;
        const double cap = std::max(need, A.meas);
        // Bounds [flo, fhi] on m's distance (10% tolerance: far points open few leaves),
        // exact where the answer could lower the measured minimum or lies astride need or
        // clearance; elsewhere the decisions below are the same as with the exact distance,
        // so the results are too, for fewer leaves opened.
        Scene::Bounds fb = scene.distanceBounds(m, cap, 0.1);
        if (fb.hi == INFINITY) fb.hi = fb.lo;  // nothing within cap: lo is cap, as an exact query gives
        if (fb.lo < A.meas || (fb.lo < need && fb.hi >= need) || (fb.lo <= clearance && fb.hi > clearance))
          fb.lo = fb.hi = scene.distance(m, cap);
        const double flo = fb.lo, fhi = fb.hi;
        A.q++;
        A.meas = std::min(A.meas, fhi);  // unchanged when bounded: then fhi >= flo >= meas
        // flo >= need (the query's cap included) means every point of t clears; compared on
        // flo itself so that rounding in flo - R cannot turn a capped answer into a miss.
        if (flo >= need) {
          A.lb = std::min(A.lb, std::max(clearance, flo - R));
          continue;
        }
        // fhi <= clearance: a real shortfall (m itself is too near); else refine, down to depth
        // levels (the leaves' reach halves each level: 16 levels take a 100 mm sleeve
        // triangle to 2 um)
        if (fhi <= clearance || t.level >= depth) {
          A.lb = std::min(A.lb, flo - R);
          A.failing.push_back(m);
          continue;
        }
        V3 ab = (t.a + t.b) * 0.5, bc = (t.b + t.c) * 0.5, ca = (t.c + t.a) * 0.5;
        stack.push_back({t.a, ab, ca, t.level + 1});
        stack.push_back({ab, t.b, bc, t.level + 1});
        stack.push_back({ca, bc, t.c, t.level + 1});
        stack.push_back({ab, bc, ca, t.level + 1});
      }
    }
  });
  // The vertices too, for the measured minimum (each query stops at the smallest seen so far).
  double seen = INFINITY;
  for (auto& A : acc) seen = std::min(seen, A.meas);
  std::vector<double> vmin(nt, seen);
  parallelFor(nv, 4000, [&](size_t b, size_t e, unsigned w) {
    double& m = vmin[w];
    for (size_t k = b; k < e; k++) m = std::min(m, scene.distance(part.V[k], m));
  });
  ClearanceCert c;
  for (double m : vmin) c.measured = std::min(c.measured, m);
  c.queries = nv;
  for (auto& A : acc) {
    c.lowerBound = std::min(c.lowerBound, A.lb);
    c.measured = std::min(c.measured, A.meas);
    c.failing.insert(c.failing.end(), A.failing.begin(), A.failing.end());
    c.queries += A.q;
  }
  if (part.F.empty()) c.lowerBound = c.measured = INFINITY;
  c.certified = c.lowerBound >= clearance;
  return c;
}

Lines ballsHolding(const Lines& balls, const std::vector<V3>& points) {
  Lines out;
  for (const Seg& b : balls) {
    double R = std::max(b.ra, b.rb);
    for (V3 p : points)
      if (norm(p - b.a) <= R) {
        out.push_back(b);
        break;
      }
  }
  return out;
}

}  // namespace gk
