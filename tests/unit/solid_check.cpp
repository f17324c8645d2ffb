// solid_check.cpp: see solid_check.h.
#include "solid_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unistd.h>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "exact.h"

using gk::V3;

namespace solidcheck {
namespace {

uint64_t edgeKey(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

struct UnionFind {
  std::vector<uint32_t> p;
  explicit UnionFind(size_t n) : p(n) {
    for (size_t i = 0; i < n; i++) p[i] = uint32_t(i);
  }
  uint32_t find(uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void join(uint32_t a, uint32_t b) { p[find(a)] = find(b); }
};

// The plane (i, j) a triangle projects to without degenerating (its normal's component along
// the dropped axis is exactly nonzero); false when the corners are exactly collinear.
bool projection(const V3* t, int& i, int& j) {
  const V3 n = cross(t[1] - t[0], t[2] - t[0]);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return std::fabs(n[a]) > std::fabs(n[b]); });
  for (int k : order) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    if (exact::orient2d(t[0], t[1], t[2], a, b) != 0) {
      i = a;
      j = b;
      return true;
    }
  }
  return false;
}

// c on the closed segment ab, given a, b, c collinear.
bool onSegment(const V3& a, const V3& b, const V3& c, int i, int j) {
  return std::min(a[i], b[i]) <= c[i] && c[i] <= std::max(a[i], b[i]) && std::min(a[j], b[j]) <= c[j] &&
         c[j] <= std::max(a[j], b[j]);
}

// Closed segments ab and cd in the plane (i, j) meet.
bool segSeg2(const V3& a, const V3& b, const V3& c, const V3& d, int i, int j) {
  const int o1 = exact::orient2d(a, b, c, i, j), o2 = exact::orient2d(a, b, d, i, j);
  const int o3 = exact::orient2d(c, d, a, i, j), o4 = exact::orient2d(c, d, b, i, j);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && onSegment(a, b, c, i, j)) || (o2 == 0 && onSegment(a, b, d, i, j)) ||
         (o3 == 0 && onSegment(c, d, a, i, j)) || (o4 == 0 && onSegment(c, d, b, i, j));
}

// x in the closed triangle t (plane (i, j), non-degenerate there).
bool inTriangle2(const V3* t, const V3& x, int i, int j) {
  const int o = exact::orient2d(t[0], t[1], t[2], i, j);
  return exact::orient2d(t[0], t[1], x, i, j) * o >= 0 && exact::orient2d(t[1], t[2], x, i, j) * o >= 0 &&
         exact::orient2d(t[2], t[0], x, i, j) * o >= 0;
}

// Closed segment ab meets closed triangle t (non-degenerate, projecting to (i, j)).
bool segTri(const V3& a, const V3& b, const V3* t, int i, int j) {
  const int sa = exact::orient3d(t[0], t[1], t[2], a), sb = exact::orient3d(t[0], t[1], t[2], b);
  if (sa != 0 && sa == sb) return false;
  if (sa == 0 && sb == 0) {
    if (inTriangle2(t, a, i, j) || inTriangle2(t, b, i, j)) return true;
    for (int e = 0; e < 3; e++)
      if (segSeg2(a, b, t[e], t[(e + 1) % 3], i, j)) return true;
    return false;
  }
  // ab crosses the plane at one point: inside when the line passes no edge on the other side.
  const int s1 = exact::orient3d(a, b, t[0], t[1]), s2 = exact::orient3d(a, b, t[1], t[2]),
            s3 = exact::orient3d(a, b, t[2], t[0]);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0, neg = s1 < 0 || s2 < 0 || s3 < 0;
  return !(pos && neg);
}

// The edge from t[0] (a vertex shared with triangle t) to x leaves t[0] into t: x is in t's
// plane and inside t's closed corner angle at t[0].
bool edgeIntoCorner(const V3& x, const V3* t, int i, int j) {
  if (exact::orient3d(t[0], t[1], t[2], x) != 0) return false;
  const int o = exact::orient2d(t[0], t[1], t[2], i, j);
  return exact::orient2d(t[0], t[1], x, i, j) * o >= 0 && exact::orient2d(t[0], x, t[2], i, j) * o >= 0;
}

}  // namespace

Topology topology(const gk::Mesh& m) {
  Topology r;
  const size_t nv = m.V.size(), nf = m.F.size();
  std::unordered_map<uint64_t, std::array<uint32_t, 3>> edges;  // forward uses, backward uses, a triangle
  edges.reserve(nf * 2);
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> link(nv);
  UnionFind uf(nf);
  for (size_t t = 0; t < nf; t++) {
    const auto& f = m.F[t];
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv || f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      r.badTriangles++;
      continue;
    }
    for (int k = 0; k < 3; k++) {
      const uint32_t a = f[k], b = f[(k + 1) % 3];
      auto it = edges.find(edgeKey(a, b));
      if (it == edges.end())
        it = edges.emplace(edgeKey(a, b), std::array<uint32_t, 3>{0, 0, uint32_t(t)}).first;
      else
        uf.join(uint32_t(t), it->second[2]);
      it->second[a < b ? 0 : 1]++;
      link[f[k]].push_back({b, f[(k + 2) % 3]});
    }
  }
  for (const auto& [key, e] : edges) {
    const uint32_t n = e[0] + e[1];
    if (n == 1)
      r.boundaryEdges++;
    else if (n > 2)
      r.overusedEdges++;
    else if (e[0] != 1)
      r.sameWayEdges++;
  }
  // Around a vertex the link edges (b -> c of each triangle v b c) must form one cycle.
  for (size_t v = 0; v < nv; v++) {
    auto& l = link[v];
    if (l.empty()) continue;
    std::sort(l.begin(), l.end());
    bool bad = false;
    for (size_t k = 1; k < l.size(); k++) bad |= l[k].first == l[k - 1].first;
    if (!bad) {
      size_t steps = 0;
      uint32_t cur = l[0].first;
      do {
        auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(cur, 0u));
        if (it == l.end() || it->first != cur) {
          bad = true;
          break;
        }
        cur = it->second;
        steps++;
      } while (cur != l[0].first && steps <= l.size());
      bad |= steps != l.size();
    }
    r.fanVertices += bad;
  }
  std::unordered_map<uint32_t, double> shellVolume;
  const V3 o = nv ? m.V[0] : V3{};
  for (size_t t = 0; t < nf; t++) {
    const auto& f = m.F[t];
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv) continue;
    const double v = dot(m.V[f[0]] - o, cross(m.V[f[1]] - o, m.V[f[2]] - o)) / 6;
    shellVolume[uf.find(uint32_t(t))] += v;
    r.volume += v;
  }
  r.shells = shellVolume.size();
  for (const auto& [s, v] : shellVolume) r.inwardShells += !(v > 0);
  return r;
}

bool trianglesClash(const V3* p, const uint32_t* ip, const V3* q, const uint32_t* iq) {
  int pi, pj, qi, qj;
  if (!projection(p, pi, pj) || !projection(q, qi, qj)) return false;  // degenerate: counted apart
  int shared = 0, sp[3], sq[3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      if (ip[a] == iq[b]) {
        sp[shared] = a;
        sq[shared] = b;
        shared++;
      }
  if (shared == 3) return true;
  if (shared == 2) {
    const V3 &u = p[sp[0]], &w = p[sp[1]], &a = p[3 - sp[0] - sp[1]], &b = q[3 - sq[0] - sq[1]];
    if (exact::orient3d(u, w, a, b) != 0) return false;
    return exact::orient2d(u, w, a, pi, pj) == exact::orient2d(u, w, b, pi, pj);  // folded over the edge
  }
  if (shared == 1) {
    // Rotate both so the shared corner comes first (keeping each one's orientation).
    const V3 P[3] = {p[sp[0]], p[(sp[0] + 1) % 3], p[(sp[0] + 2) % 3]};
    const V3 Q[3] = {q[sq[0]], q[(sq[0] + 1) % 3], q[(sq[0] + 2) % 3]};
    return segTri(P[1], P[2], Q, qi, qj) || segTri(Q[1], Q[2], P, pi, pj) || edgeIntoCorner(P[1], Q, qi, qj) ||
           edgeIntoCorner(P[2], Q, qi, qj) || edgeIntoCorner(Q[1], P, pi, pj) || edgeIntoCorner(Q[2], P, pi, pj);
  }
  for (int e = 0; e < 3; e++) {
    if (segTri(p[e], p[(e + 1) % 3], q, qi, qj)) return true;
    if (segTri(q[e], q[(e + 1) % 3], p, pi, pj)) return true;
  }
  return false;
}

Intersections selfIntersections(const gk::Mesh& m) {
  Intersections r;
  const size_t nf = m.F.size();
  std::vector<gk::Box> box(nf);
  std::vector<uint32_t> order;
  order.reserve(nf);
  for (size_t t = 0; t < nf; t++) {
    const auto& f = m.F[t];
    if (f[0] >= m.V.size() || f[1] >= m.V.size() || f[2] >= m.V.size()) continue;
    const V3 c[3] = {m.V[f[0]], m.V[f[1]], m.V[f[2]]};
    int i, j;
    if (!projection(c, i, j)) {
      r.degenerate++;
      continue;
    }
    for (const V3& x : c) box[t].add(x);
    order.push_back(uint32_t(t));
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return box[a].min.x < box[b].min.x; });
  for (size_t a = 0; a < order.size(); a++) {
    const uint32_t s = order[a];
    const gk::Box& bs = box[s];
    for (size_t b = a + 1; b < order.size() && box[order[b]].min.x <= bs.max.x; b++) {
      const uint32_t t = order[b];
      const gk::Box& bt = box[t];
      if (bt.min.y > bs.max.y || bs.min.y > bt.max.y || bt.min.z > bs.max.z || bs.min.z > bt.max.z) continue;
      r.tested++;
      const auto &fs = m.F[s], &ft = m.F[t];
      const V3 p[3] = {m.V[fs[0]], m.V[fs[1]], m.V[fs[2]]}, q[3] = {m.V[ft[0]], m.V[ft[1]], m.V[ft[2]]};
      if (trianglesClash(p, fs.data(), q, ft.data())) {
        if (r.pairs++ == 0) {
          r.firstA = long(std::min(s, t));
          r.firstB = long(std::max(s, t));
        }
      }
    }
  }
  return r;
}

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

double winding(const gk::Mesh& m, const V3& p) {
  double sum = 0;
  for (const auto& f : m.F) {
    const V3 a = m.V[f[0]] - p, b = m.V[f[1]] - p, c = m.V[f[2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * std::numbers::pi);
}

bool onSurface(const gk::Mesh& m, const V3& p, double tol) {
  for (const auto& f : m.F) {
    const V3 t[3] = {m.V[f[0]], m.V[f[1]], m.V[f[2]]};
    bool away = false;
    for (int k = 0; k < 3; k++)
      away |= p[k] < std::min({t[0][k], t[1][k], t[2][k]}) - tol || p[k] > std::max({t[0][k], t[1][k], t[2][k]}) + tol;
    if (away) continue;
    const V3 n = cross(t[1] - t[0], t[2] - t[0]);
    const double a2 = dot(n, n);
    if (!(a2 > 0)) continue;
    if (tol == 0) {
      int i, j;
      if (projection(t, i, j) && exact::orient3d(t[0], t[1], t[2], p) == 0 && inTriangle2(t, p, i, j)) return true;
      continue;
    }
    const double h = dot(n, p - t[0]) / std::sqrt(a2);
    if (std::fabs(h) > tol) continue;
    // Barycentric coordinates of p's projection, each allowed tol / (the opposite edge's height).
    const V3 q = p - n * (h / std::sqrt(a2));
    bool in = true;
    for (int e = 0; e < 3 && in; e++) {
      const V3 &u = t[e], &w = t[(e + 1) % 3];
      const double edge = norm(w - u);
      in = dot(cross(w - u, q - u), n) / std::sqrt(a2) >= -tol * edge;
    }
    if (in) return true;
  }
  return false;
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

std::string selfTest() {
  std::string bad;
  auto need = [&](bool ok, const char* what) {
    if (!ok) bad += std::string(bad.empty() ? "" : "; ") + what;
  };
  // A closed cube, the same with a face missing, and one with a face flipped.
  const std::vector<V3> cv = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}, {0, 0, 2}, {2, 0, 2}, {0, 2, 2}, {2, 2, 2}};
  gk::Mesh cube{cv,
                {{0, 2, 3},
                 {0, 3, 1},
                 {4, 5, 7},
                 {4, 7, 6},
                 {0, 1, 5},
                 {0, 5, 4},
                 {2, 6, 7},
                 {2, 7, 3},
                 {0, 4, 6},
                 {0, 6, 2},
                 {1, 3, 7},
                 {1, 7, 5}}};
  const Topology t = topology(cube);
  need(t.closed() && t.manifold() && t.oriented() && t.shells == 1 && std::fabs(t.volume - 8) < 1e-12, "a closed cube");
  gk::Mesh open = cube;
  open.F.pop_back();
  need(!topology(open).closed(), "a cube with a face missing");
  gk::Mesh flipped = cube;
  std::swap(flipped.F[0][1], flipped.F[0][2]);
  need(!topology(flipped).oriented(), "a cube with a face flipped");
  need(std::fabs(winding(cube, {1, 1, 1}) - 1) < 1e-9 && std::fabs(winding(cube, {3, 1, 1})) < 1e-9,
       "winding about a cube");
  need(selfIntersections(cube).pairs == 0, "a cube's own triangles");
  // A triangle dipping one ulp through another, one ulp short of it, touching it at a corner
  // under another index, and sharing that corner's index.
  const V3 a{0.1, 0.2, 0.3}, b{1.7, 0.3, 0.3}, c{0.4, 2.9, 0.3};
  auto pair = [&](V3 d, V3 e, V3 f) {
    return selfIntersections(gk::Mesh{{a, b, c, d, e, f}, {{0, 1, 2}, {3, 4, 5}}}).pairs;
  };
  need(pair({0.6, 0.7, std::nextafter(0.3, 0.0)}, {0.6, 0.9, 2}, {0.8, 0.7, 2}) == 1, "triangles crossing by one ulp");
  need(pair({0.6, 0.7, std::nextafter(0.3, 1.0)}, {0.6, 0.9, 2}, {0.8, 0.7, 2}) == 0, "triangles one ulp apart");
  need(pair(b, {2, 1, 2}, {2, 0, 2}) == 1, "triangles touching at a corner under two indices");
  need(selfIntersections(gk::Mesh{{a, b, c, {2, 1, 2}, {2, 0, 2}}, {{0, 1, 2}, {1, 3, 4}}}).pairs == 0,
       "triangles sharing a corner");
  return bad;
}

std::vector<V3> strutCorners(const gk::Seg& s, int sides) {
  std::vector<V3> c;
  const V3 d = s.b - s.a;
  const double L = norm(d);
  if (!(L > 0)) return c;
  V3 u, v;
  gk::perpendicularFrame(d / L, u, v);
  for (int e = 0; e < 2; e++) {
    const V3 o = e ? s.b : s.a;
    const double r = e ? s.rb : s.ra;
    for (int k = 0; k < sides; k++) {
      const double a = 2 * std::numbers::pi * k / sides;
      c.push_back(o + (u * std::cos(a) + v * std::sin(a)) * r);
    }
  }
  return c;
}

double rayUnionVolume(const gk::Lines& struts, int sides, double h) {
  // A fixed rotation that puts no strut face of axis-aligned or lattice struts along the rays.
  const double a = 0.3, b = 0.7, c = 1.1;
  const V3 r0{std::cos(b) * std::cos(c), std::cos(b) * std::sin(c), -std::sin(b)};
  const V3 r1 = normalized(cross({std::sin(a), std::cos(a), 0.2}, r0));
  const V3 r2 = cross(r0, r1);
  auto rot = [&](const V3& p) { return V3{dot(p, r1), dot(p, r2), dot(p, r0)}; };
  struct Shape {
    std::vector<std::pair<V3, double>> planes;       // n.x <= d
    std::vector<std::pair<double, double>> outline;  // the projected corners' hull, in (x, y)
    double x0, x1, y0, y1;
  };
  std::vector<Shape> shapes;
  double X0 = INFINITY, Y0 = INFINITY;
  for (const gk::Seg& s : struts) {
    std::vector<V3> c = strutCorners(s, sides);
    if (c.empty()) continue;
    for (V3& p : c) p = rot(p);
    Shape sh;
    V3 mid{0, 0, 0};
    for (const V3& p : c) mid = mid + p / double(c.size());
    auto plane = [&](const V3& p, const V3& q, const V3& r) {
      V3 n = cross(q - p, r - p);
      if (!(norm(n) > 0)) return;
      if (dot(n, mid - p) > 0) n = -n;
      sh.planes.push_back({n, dot(n, p)});
    };
    const int n = sides;
    plane(c[0], c[1], c[2]);
    plane(c[size_t(n)], c[size_t(n) + 1], c[size_t(n) + 2]);
    for (int k = 0; k < n; k++) plane(c[size_t(k)], c[size_t((k + 1) % n)], c[size_t(n + k)]);
    sh.x0 = sh.y0 = INFINITY;
    sh.x1 = sh.y1 = -INFINITY;
    for (const V3& p : c) {
      sh.x0 = std::min(sh.x0, p.x);
      sh.x1 = std::max(sh.x1, p.x);
      sh.y0 = std::min(sh.y0, p.y);
      sh.y1 = std::max(sh.y1, p.y);
    }
    std::vector<std::pair<double, double>> pts;
    for (const V3& p : c) pts.push_back({p.x, p.y});
    std::sort(pts.begin(), pts.end());
    std::vector<std::pair<double, double>> hull(2 * pts.size());
    size_t k = 0;
    auto turn = [](const auto& o, const auto& a, const auto& b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    for (size_t i = 0; i < pts.size(); hull[k++] = pts[i++])
      while (k >= 2 && turn(hull[k - 2], hull[k - 1], pts[i]) <= 0) k--;
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; hull[k++] = pts[--i])
      while (k >= t && turn(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) k--;
    hull.resize(k);
    sh.outline = hull;
    X0 = std::min(X0, sh.x0);
    Y0 = std::min(Y0, sh.y0);
    shapes.push_back(std::move(sh));
  }
  // Chords per ray (ray (i, j) at X0 + (i + 0.5) h, Y0 + (j + 0.5) h), each shape visiting
  // only the rays inside its outline (the hull of its projected corners, widened by a pitch).
  double X1 = -INFINITY, Y1 = -INFINITY;
  for (const Shape& sh : shapes) {
    X1 = std::max(X1, sh.x1);
    Y1 = std::max(Y1, sh.y1);
  }
  if (shapes.empty()) return 0;
  const long nx = long((X1 - X0) / h) + 1, ny = long((Y1 - Y0) / h) + 1;
  struct Chord {
    uint32_t ray;
    float pad;
    double lo, hi;
  };
  std::vector<Chord> chords;
  double sumOfChords = 0;
  for (const Shape& sh : shapes) {
    const long i0 = std::max(0L, long(std::floor((sh.x0 - X0) / h))),
               i1 = std::min(nx - 1, long(std::floor((sh.x1 - X0) / h)));
    const long j0 = std::max(0L, long(std::floor((sh.y0 - Y0) / h))),
               j1 = std::min(ny - 1, long(std::floor((sh.y1 - Y0) / h)));
    for (long i = i0; i <= i1; i++) {
      const double x = X0 + (double(i) + 0.5) * h;
      // The column's rays inside the outline (a convex polygon): its y range at x.
      double ylo = INFINITY, yhi = -INFINITY;
      for (size_t e = 0; e < sh.outline.size(); e++) {
        const auto& p = sh.outline[e];
        const auto& q = sh.outline[(e + 1) % sh.outline.size()];
        if ((p.first - x) * (q.first - x) > 0) continue;
        const double y = p.first == q.first ? std::min(p.second, q.second)
                                            : p.second + (q.second - p.second) * (x - p.first) / (q.first - p.first);
        const double y2 = p.first == q.first ? std::max(p.second, q.second) : y;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y2);
      }
      if (!(ylo <= yhi)) continue;
      const double slack = 1e-9 * (1 + std::fabs(ylo) + std::fabs(yhi));
      const long ja = std::max(j0, long(std::floor((ylo - slack - Y0) / h - 0.5))),
                 jb = std::min(j1, long(std::ceil((yhi + slack - Y0) / h - 0.5)));
      for (long j = ja; j <= jb; j++) {
        const double y = Y0 + (double(j) + 0.5) * h;
        double lo = -INFINITY, hi = INFINITY;
        for (const auto& [nrm, d] : sh.planes) {
          const double rhs = d - nrm.x * x - nrm.y * y;
          if (nrm.z > 0)
            hi = std::min(hi, rhs / nrm.z);
          else if (nrm.z < 0)
            lo = std::max(lo, rhs / nrm.z);
          else if (rhs < 0) {
            lo = INFINITY;
            break;
          }
          if (!(lo < hi)) break;
        }
        if (lo < hi) {
          chords.push_back({uint32_t(i * ny + j), 0, lo, hi});
          sumOfChords += hi - lo;
        }
      }
    }
  }
  // The union's chords, and (a control variate) the sum of the shapes' own chords: the shapes'
  // volumes are known exactly, so only the overlaps are left to the rays' discretisation.
  std::sort(chords.begin(), chords.end(),
            [](const Chord& a, const Chord& b) { return a.ray != b.ray ? a.ray < b.ray : a.lo < b.lo; });
  double length = 0;
  for (size_t k = 0; k < chords.size();) {
    double lo = chords[k].lo, hi = chords[k].hi;
    size_t e = k + 1;
    for (; e < chords.size() && chords[e].ray == chords[k].ray; e++) {
      if (chords[e].lo > hi) {
        length += hi - lo;
        lo = chords[e].lo;
      }
      hi = std::max(hi, chords[e].hi);
    }
    length += hi - lo;
    k = e;
  }
  double exactSum = 0;  // each shape a frustum of a regular polygon: L/3 (A + B + sqrt(AB))
  for (const gk::Seg& s : struts) {
    const double L = norm(s.b - s.a), k = 0.5 * sides * std::sin(2 * std::numbers::pi / sides);
    const double A = k * s.ra * s.ra, B = k * s.rb * s.rb;
    if (L > 0) exactSum += L / 3 * (A + B + std::sqrt(A * B));
  }
  return (length - sumOfChords) * h * h + exactSum;
}

bool unionVolumes(const std::vector<gk::Lines>& graphs, int sides, UnionAnswer& out, std::string& why) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GML_SOURCE_DIR) / "tests" / "node";
  if (std::system("node --version >/dev/null 2>&1") != 0) {
    why = "node is not installed";
    return false;
  }
  if (!fs::is_directory(dir / "node_modules" / "manifold-3d")) {
    why = "tests/node/node_modules/manifold-3d is not installed (npm ci --prefix tests/node)";
    return false;
  }
  nlohmann::json req;
  req["graphs"] = nlohmann::json::array();
  for (const gk::Lines& g : graphs) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const gk::Seg& s : g) {
      nlohmann::json flat = nlohmann::json::array();
      for (const V3& p : strutCorners(s, sides)) {
        flat.push_back(p.x);
        flat.push_back(p.y);
        flat.push_back(p.z);
      }
      if (!flat.empty()) shapes.push_back(flat);
    }
    req["graphs"].push_back(shapes);
  }
  const fs::path in = fs::temp_directory_path() / ("gml-union-" + std::to_string(getpid()) + ".json");
  {
    std::ofstream f(in);
    f << req.dump();
  }
  const std::string cmd = "node '" + (dir / "union_oracle.mjs").string() + "' < '" + in.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  if (p) {
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  }
  const int rc = p ? pclose(p) : -1;
  std::error_code ec;
  fs::remove(in, ec);
  if (rc != 0) {
    why = "union_oracle.mjs failed (status " + std::to_string(rc) + ")";
    return false;
  }
  try {
    const auto ans = nlohmann::json::parse(text);
    out.controls = ans["controls"]["report"].get<std::string>();
    if (!ans["controls"]["ok"].get<bool>()) {
      why = "union oracle control failed: " + out.controls;
      return false;
    }
    out.volumes.clear();
    for (const auto& v : ans["volumes"]) out.volumes.push_back(v.is_number() ? v.get<double>() : NAN);
  } catch (const std::exception& e) {
    why = std::string("union_oracle.mjs answered badly: ") + e.what();
    return false;
  }
  if (out.volumes.size() != graphs.size()) {
    why = "union_oracle.mjs answered for the wrong number of graphs";
    return false;
  }
  return true;
}

}  // namespace solidcheck
