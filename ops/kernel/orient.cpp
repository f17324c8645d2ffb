// orient.cpp: see orient.h.
#include "orient.h"

#include <algorithm>

namespace gk {

Turn turnFor(const std::string& up) {
  // rows: where each output coordinate comes from; each has determinant +1
  if (up == "z") return {V3{1, 0, 0}, V3{0, 1, 0}, V3{0, 0, 1}};
  if (up == "-z") return {V3{1, 0, 0}, V3{0, -1, 0}, V3{0, 0, -1}};
  if (up == "y") return {V3{1, 0, 0}, V3{0, 0, -1}, V3{0, 1, 0}};
  if (up == "-y") return {V3{1, 0, 0}, V3{0, 0, 1}, V3{0, -1, 0}};
  if (up == "x") return {V3{0, 0, -1}, V3{0, 1, 0}, V3{1, 0, 0}};
  if (up == "-x") return {V3{0, 0, 1}, V3{0, 1, 0}, V3{-1, 0, 0}};
  throw GeomError("up must be x, y, z, -x, -y or -z, not '" + up + "'");
}

V3 applyTurn(const Turn& t, V3 p) { return {dot(t[0], p), dot(t[1], p), dot(t[2], p)}; }

Mesh turnMesh(const Mesh& m, const Turn& t) {
  Mesh out;
  out.F = m.F;
  out.V.reserve(m.V.size());
  for (const V3& p : m.V) out.V.push_back(applyTurn(t, p));
  return out;
}

namespace {
double cross2(const V3& o, const V3& a, const V3& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
}  // namespace

double footprintArea(const Mesh& m, double band) {
  if (m.V.empty()) return 0;
  double zmin = INFINITY;
  for (const V3& p : m.V) zmin = std::min(zmin, p.z);
  std::vector<V3> pts;
  for (const V3& p : m.V)
    if (p.z <= zmin + band) pts.push_back({p.x, p.y, 0});
  // Andrew's monotone chain
  std::sort(pts.begin(), pts.end(), [](const V3& a, const V3& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return 0;
  std::vector<V3> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); i++) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], pts[i]) <= 0) k--;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], pts[i]) <= 0) k--;
    h[k++] = pts[i];
  }
  double a2 = 0;
  for (size_t i = 0; i + 1 < k; i++) a2 += h[i].x * h[i + 1].y - h[i + 1].x * h[i].y;
  return std::fabs(a2) / 2;
}

}  // namespace gk
