// solid_check.cpp: a solid's topology (closed, manifold, oriented, shells), its exact
// self-intersections, winding numbers and the checks' controls (see solid_check.h; the surface's
// reach is in solid_check_reach.cpp, the union volumes in solid_check_union.cpp).
#include "solid_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>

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

}  // namespace solidcheck
