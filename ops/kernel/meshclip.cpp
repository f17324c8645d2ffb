// meshclip.cpp: half-space clipping of closed meshes with exact caps (polyfill), and the measure
// of what lies past a plane.
#include "meshclip.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "mesh_ops.h"
#include "polyfill.h"
#include "work.h"

namespace gk {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

// The plane with a unit normal. When the normal is a coordinate axis, h and the projection onto
// the plane use that coordinate alone, so points moved onto the plane have h == 0 exactly.
struct UnitPlane {
  V3 p0, n;
  int axis = -1;
  explicit UnitPlane(const Plane& pl) : p0(pl.point) {
    const double len = norm(pl.normal);
    if (!(len > 0) || !std::isfinite(len)) throw GeomError("a plane needs a non-zero, finite normal");
    n = pl.normal / len;
    for (int k = 0; k < 3; ++k)
      if (n[(k + 1) % 3] == 0 && n[(k + 2) % 3] == 0) {
        axis = k;
        n = V3{0, 0, 0};
        n[k] = pl.normal[k] > 0 ? 1 : -1;
      }
  }
  double h(V3 p) const { return axis >= 0 ? (p[axis] - p0[axis]) * n[axis] : dot(p - p0, n); }
  V3 onto(V3 p) const {
    if (axis >= 0) {
      p[axis] = p0[axis];
      return p;
    }
    return p - n * dot(p - p0, n);
  }
};

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

Mesh clipBelow(const Mesh& m, const Plane& plane, double tol, ClipStats* stats, const Lines* keep) {
  ClipStats local;
  ClipStats& st = stats ? *stats : local;
  st = ClipStats{};
  const UnitPlane pl(plane);
  if (!(tol > 0)) tol = 1e-9 * boxDiagonal(m.bbox());
  const size_t nv = m.V.size();
  // d > 0 kept, d < 0 dropped, 0 on the plane (within tol)
  std::vector<double> d(nv);
  bool anyPast = false;
  for (size_t i = 0; i < nv; ++i) {
    double s = -pl.h(m.V[i]);
    if (std::fabs(s) <= tol) s = 0;
    d[i] = s;
  }
  if (keep && !keep->empty()) {
    // past the plane, within a kept strut: kept as if on this side (d > 0, not moved)
    std::vector<uint8_t> zone(nv, 0);
    for (size_t i = 0; i < nv; ++i)
      if (d[i] < 0)
        for (const Seg& g : *keep)
          if (segmentDistance(m.V[i], g) <= std::max(g.ra, g.rb) + 0.15) {
            zone[i] = 1;
            break;
          }
    // a face with a vertex in the zone and one past the plane outside it: the zone does not hold
    // the strut alone
    for (auto& f : m.F) {
      bool in = false, out = false;
      for (uint32_t v : f) in |= zone[v], out |= d[v] < 0 && !zone[v];
      if (in && out) {
        Mesh plain = clipBelow(m, plane, tol, stats);
        st.keepFailed = true;
        return plain;
      }
    }
    for (size_t i = 0; i < nv; ++i)
      if (zone[i]) d[i] = -d[i], st.keptPast++;
  }
  for (auto& f : m.F)
    for (uint32_t v : f) anyPast |= d[v] < 0;
  if (!anyPast) {
    st.unchanged = true;
    return m;
  }

  std::vector<uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  for (auto& f : m.F) {
    const uint32_t a = findRoot(parent, f[0]), b = findRoot(parent, f[1]), c = findRoot(parent, f[2]);
    parent[b] = a;
    parent[findRoot(parent, c)] = a;
  }

  Mesh out;
  std::vector<uint32_t> remap(nv, kNone);
  std::vector<uint8_t> onPlane;  // per output vertex
  std::vector<uint32_t> shell;   // per output vertex: its input shell (root vertex)
  auto vertexOf = [&](uint32_t i) {
    if (remap[i] == kNone) {
      remap[i] = uint32_t(out.V.size());
      const bool on = d[i] == 0;
      if (on && pl.h(m.V[i]) != 0) st.snapped++;
      out.V.push_back(on ? pl.onto(m.V[i]) : m.V[i]);
      onPlane.push_back(on);
      shell.push_back(findRoot(parent, i));
    }
    return remap[i];
  };
  std::unordered_map<uint64_t, uint32_t> cuts;
  auto cutOf = [&](uint32_t i, uint32_t j) {
    if (i > j) std::swap(i, j);
    auto [it, fresh] = cuts.try_emplace((uint64_t(i) << 32) | j, uint32_t(out.V.size()));
    if (fresh) {
      const double t = d[i] / (d[i] - d[j]);
      out.V.push_back(pl.onto(m.V[i] + (m.V[j] - m.V[i]) * t));
      onPlane.push_back(1);
      shell.push_back(findRoot(parent, i));
    }
    return it->second;
  };
  out.F.reserve(m.F.size());
  for (auto& f : m.F) {
    int pos = 0, neg = 0;
    for (uint32_t v : f) {
      pos += d[v] > 0;
      neg += d[v] < 0;
    }
    if (pos == 0) {
      st.dropped++;
      continue;
    }
    if (neg == 0) {
      out.F.push_back({vertexOf(f[0]), vertexOf(f[1]), vertexOf(f[2])});
      st.kept++;
      continue;
    }
    st.cut++;
    uint32_t poly[4];
    int k = 0;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = f[e], b = f[(e + 1) % 3];
      if (d[a] >= 0) poly[k++] = vertexOf(a);
      if ((d[a] > 0 && d[b] < 0) || (d[a] < 0 && d[b] > 0)) poly[k++] = cutOf(a, b);
    }
    out.F.push_back({poly[0], poly[1], poly[2]});
    if (k == 4) out.F.push_back({poly[0], poly[2], poly[3]});
  }

  // The cut's boundary: directed edges in the plane whose reverse is not in the kept surface.
  std::vector<std::pair<uint32_t, uint32_t>> inPlane;
  for (auto& f : out.F)
    for (int e = 0; e < 3; ++e)
      if (onPlane[f[e]] && onPlane[f[(e + 1) % 3]]) inPlane.push_back({f[e], f[(e + 1) % 3]});
  std::sort(inPlane.begin(), inPlane.end());
  // cap edges run opposite to the boundary edges: from -> to
  std::vector<std::pair<uint32_t, uint32_t>> capEdges;
  for (auto& e : inPlane)
    if (!std::binary_search(inPlane.begin(), inPlane.end(), std::make_pair(e.second, e.first)))
      capEdges.push_back({e.second, e.first});
  if (capEdges.empty()) return out;
  std::sort(capEdges.begin(), capEdges.end(), [&](auto& a, auto& b) {
    return shell[a.first] != shell[b.first] ? shell[a.first] < shell[b.first] : a < b;
  });

  // The cap seen from outside (along +n) in a right-handed frame: outer loops run counter-clockwise.
  V3 u, v;
  perpendicularFrame(pl.n, u, v);
  std::vector<uint8_t> used(capEdges.size(), 0);
  std::vector<P2> pts;
  std::vector<uint32_t> localOf(out.V.size(), kNone), globalOf;
  std::vector<std::vector<uint32_t>> loops;
  std::vector<std::array<uint32_t, 3>> tris;
  for (size_t s0 = 0; s0 < capEdges.size();) {
    size_t s1 = s0;
    while (s1 < capEdges.size() && shell[capEdges[s1].first] == shell[capEdges[s0].first]) ++s1;
    // one shell's cap edges: [s0, s1), sorted by their start vertex
    for (uint32_t g : globalOf) localOf[g] = kNone;
    pts.clear();
    globalOf.clear();
    loops.clear();
    auto local = [&](uint32_t g) {
      if (localOf[g] == kNone) {
        localOf[g] = uint32_t(pts.size());
        globalOf.push_back(g);
        const V3 q = out.V[g] - pl.p0;
        pts.push_back({dot(q, u), dot(q, v)});
      }
      return localOf[g];
    };
    for (size_t e = s0; e < s1; ++e) {
      local(capEdges[e].first);
      local(capEdges[e].second);
    }
    auto firstFrom = [&](uint32_t g) {
      return size_t(std::lower_bound(capEdges.begin() + s0, capEdges.begin() + s1, std::make_pair(g, 0u),
                                     [](auto& a, auto& b) { return a.first < b.first; }) -
                    capEdges.begin());
    };
    for (size_t e0 = s0; e0 < s1; ++e0) {
      if (used[e0]) continue;
      used[e0] = 1;
      std::vector<uint32_t> loop{local(capEdges[e0].first)};
      const uint32_t start = capEdges[e0].first;
      uint32_t prev = start, cur = capEdges[e0].second;
      bool closed = false;
      while (true) {
        if (cur == start) {
          closed = true;
          break;
        }
        loop.push_back(local(cur));
        // the unused edges out of cur; at a pinch, the one turning most to the left
        size_t pick = s1;
        double best = 10;
        const P2 pc = pts[localOf[cur]], pp = pts[localOf[prev]];
        for (size_t e = firstFrom(cur); e < s1 && capEdges[e].first == cur; ++e) {
          if (used[e]) continue;
          const P2 pn = pts[localOf[capEdges[e].second]];
          const double ox = pn.x - pc.x, oy = pn.y - pc.y, bx = pp.x - pc.x, by = pp.y - pc.y;
          double a = std::atan2(ox * by - oy * bx, ox * bx + oy * by);
          if (a <= 0) a += 2 * std::numbers::pi;
          if (a < best) {
            best = a;
            pick = e;
          }
        }
        if (pick == s1) break;
        used[pick] = 1;
        prev = cur;
        cur = capEdges[pick].second;
      }
      if (closed && loop.size() >= 3)
        loops.push_back(std::move(loop));
      else
        st.openEdges += loop.size();
    }
    FillStats fs;
    tris.clear();
    fillPolygons(pts, loops, tris, &fs);
    for (auto& t : tris) out.F.push_back({globalOf[t[0]], globalOf[t[1]], globalOf[t[2]]});
    st.capLoops += loops.size();
    st.capHoles += fs.holes;
    st.capTriangles += fs.triangles;
    tick(Cost::Node, fs.triangles);  // this cap's ear tests, cap by cap (--max-steps)
    st.capDropped += fs.dropped;
    st.capForced += fs.forced;
    st.capTests += fs.tests;
    s0 = s1;
  }
  return out;
}

PastPlane pastPlane(const Mesh& m, const Plane& plane) {
  const UnitPlane pl(plane);
  PastPlane r;
  std::vector<double> h(m.V.size());
  for (size_t i = 0; i < m.V.size(); ++i) {
    h[i] = pl.h(m.V[i]);
    if (h[i] > 0) {
      r.vertices++;
      r.distance = std::max(r.distance, h[i]);
    }
  }
  // the polygon of each triangle where h >= 0, fanned; tetrahedra with their apex at p0
  double vol = 0;
  for (auto& f : m.F) {
    if (!(h[f[0]] > 0 || h[f[1]] > 0 || h[f[2]] > 0)) continue;
    V3 poly[4];
    int k = 0;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = f[e], b = f[(e + 1) % 3];
      if (h[a] >= 0) poly[k++] = m.V[a] - pl.p0;
      if ((h[a] > 0 && h[b] < 0) || (h[a] < 0 && h[b] > 0)) {
        const double t = h[a] / (h[a] - h[b]);
        poly[k++] = pl.onto(m.V[a] + (m.V[b] - m.V[a]) * t) - pl.p0;
      }
    }
    for (int i = 1; i + 1 < k; ++i) vol += dot(poly[0], cross(poly[i], poly[i + 1]));
  }
  r.volume = vol / 6;
  return r;
}

}  // namespace gk
