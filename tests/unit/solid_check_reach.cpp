// solid_check_reach.cpp: how far a solid's surface lies from the strut axes, and which axis
// points lie outside it (see solid_check.h).
#include <algorithm>
#include <cmath>

#include "solid_check.h"

using gk::V3;

namespace solidcheck {
namespace {

double reachOf(const V3& p, const gk::Lines& struts) {
  double best = INFINITY;
  for (const gk::Seg& s : struts) {
    const V3 d = s.b - s.a;
    const double L2 = dot(d, d);
    const double t = L2 > 0 ? std::clamp(dot(p - s.a, d) / L2, 0.0, 1.0) : 0.0;
    const double r = s.ra + (s.rb - s.ra) * t;
    best = std::min(best, norm(p - (s.a + d * t)) / r);
  }
  return best;
}

}  // namespace

Reach surfaceReach(const gk::Mesh& m, const gk::Lines& struts, const std::vector<gk::NodeBound>* bounds, double tol) {
  Reach r;
  // A point beyond r(1 + tol) of every axis must lie in a node bound (solidify's clearance).
  auto bounded = [&](const V3& p, double x) {
    if (!bounds || x <= 1 + tol) return;
    for (const gk::NodeBound& b : *bounds)
      if (norm(p - b.c) <= b.R + 1e-9 * (1 + norm(b.c))) return;
    if (r.unbounded++ == 0) r.unboundedAt = p;
  };
  for (const V3& p : m.V) {
    const double x = reachOf(p, struts);
    if (x > r.vertexWorst) r.vertexWorst = x;
    if (x > r.sampleWorst) {
      r.sampleWorst = x;
      r.where = p;
    }
    bounded(p, x);
  }
  // Inside each triangle: the points of a barycentric grid of k steps (k = 5 for a small one,
  // up to 12 so no two samples are farther apart than half the thinnest radius), corners and
  // edges left out (the corners are the vertices).
  double rmin = INFINITY;
  for (const gk::Seg& s : struts) rmin = std::min({rmin, s.ra, s.rb});
  for (const auto& f : m.F) {
    const V3 &a = m.V[f[0]], &b = m.V[f[1]], &c = m.V[f[2]];
    const double e = std::max({norm(b - a), norm(c - b), norm(a - c)});
    const int k = std::clamp(int(std::ceil(e / (0.5 * rmin))), 5, 12);
    for (int i = 1; i < k; i++)
      for (int j = 1; i + j < k; j++) {
        const double u = double(i) / k, v = double(j) / k;
        const V3 p = a * (1 - u - v) + b * u + c * v;
        const double x = reachOf(p, struts);
        if (x > r.sampleWorst) {
          r.sampleWorst = x;
          r.where = p;
        }
        bounded(p, x);
      }
  }
  return r;
}

size_t axisPointsOutside(const gk::Mesh& m, const gk::Lines& struts, V3* first) {
  std::vector<V3> probes, ends;
  for (const gk::Seg& s : struts) {
    if (!(norm(s.b - s.a) > 0)) continue;
    for (int k = 0; k < 4; k++) probes.push_back(s.a + (s.b - s.a) * ((k + 0.5) / 4));
    ends.push_back(s.a);
    ends.push_back(s.b);
  }
  std::sort(ends.begin(), ends.end(), [](const V3& a, const V3& b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  });
  auto same = [](const V3& a, const V3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  for (size_t k = 0; k < ends.size();) {  // one probe per end point shared by two or more struts
    size_t e = k + 1;
    while (e < ends.size() && same(ends[e], ends[k])) e++;
    if (e - k >= 2) probes.push_back(ends[k]);
    k = e;
  }
  size_t out = 0;
  for (const V3& p : probes) {
    const double w = winding(m, p);
    if (!(w > 0.5) && !(std::fabs(w - 0.5) < 0.01 && onSurface(m, p, 1e-9 * (1 + norm(p))))) {
      if (out++ == 0 && first) *first = p;
    }
  }
  return out;
}

}  // namespace solidcheck
