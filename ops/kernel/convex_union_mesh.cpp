// convex_union_mesh.cpp: convex_union's polygons as one triangle mesh: equal corners merged by
// exact tests, T-junctions split, each polygon triangulated by ear clipping that never clips a
// point that is not a corner of what is left and never leaves what is left flat.
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "convex_union_detail.h"
#include "mesh_check.h"
#include "union_find.h"

namespace gk::cu {

namespace {

struct Inst {
  Corner c;
  double x, y, z;  // the vertex, approximately (units, to ~1e-8 of one): the output's
};

Inst makeInst(const Corner& c) {
  Inst in;
  in.c = c;
  const long double w = (long double)c.v.W;
  in.x = double((long double)c.v.X / w);
  in.y = double((long double)c.v.Y / w);
  in.z = double((long double)c.v.Z / w);
  return in;
}

bool onPlane(const std::vector<IPlane>& P, const Corner& c, int q) { return orient(P, c, q) == 0; }

bool same(const std::vector<IPlane>& P, const Inst& a, const Inst& b) {
  return onPlane(P, a.c, b.c.pl[0]) && onPlane(P, a.c, b.c.pl[1]) && onPlane(P, a.c, b.c.pl[2]);
}

int64_t cellKey(int64_t x, int64_t y, int64_t z) {
  return int64_t((uint64_t(x) * 2000003u + uint64_t(y)) * 2000003u + uint64_t(z));
}

// The cosine of triangle abc's largest angle (-1 for a flat one).
double cosLargestAngle(const V3& a, const V3& b, const V3& c) {
  const V3* p[3] = {&a, &b, &c};
  double m = 1;
  for (int k = 0; k < 3; k++) {
    const V3 u = *p[(k + 1) % 3] - *p[k], v = *p[(k + 2) % 3] - *p[k];
    const double l = norm(u) * norm(v);
    m = std::min(m, l > 0 ? dot(u, v) / l : -1.0);
  }
  return m;
}

using Labels = std::array<int, 2>;  // the edge lines (polygon edge indices) a boundary point lies on

bool has(const Labels& l, int e) { return e >= 0 && (l[0] == e || l[1] == e); }

// Triangulates the convex polygon whose boundary points are ids (in order, labelled by the edge
// lines they lie on): three points are collinear exactly when they share a line.
// Of the ears it may clip, it clips the one whose largest angle is smallest first: a triangle
// whose corner lies nearly on its opposite edge (an angle near 180 degrees, as when a point on an
// edge lies a hair from a corner) can fold over once its corners are rounded (pos, the rounded
// vertices), while one with a short edge and its apex well off that edge's line keeps its shape.
bool earClip(std::vector<uint32_t> ids, std::vector<Labels> lab, const V3* pos,
             std::vector<std::array<uint32_t, 3>>& tris) {
  auto share3 = [&](size_t a, size_t b, size_t c) {
    for (int e : lab[a])
      if (e >= 0 && has(lab[b], e) && has(lab[c], e)) return true;
    return false;
  };
  auto restFlat = [&](size_t skip) {
    const size_t n = ids.size(), r0 = (skip + 1) % n;
    for (int e : lab[r0]) {
      if (e < 0) continue;
      bool all = true;
      for (size_t j = 0; j < n && all; j++)
        if (j != skip && !has(lab[j], e)) all = false;
      if (all) return true;
    }
    return false;
  };
  while (ids.size() > 3) {
    const size_t n = ids.size();
    size_t best = n;
    double bestScore = -INFINITY;
    for (size_t i = 0; i < n; i++) {
      const size_t prev = (i + n - 1) % n, next = (i + 1) % n;
      const double score = 1 + cosLargestAngle(pos[ids[prev]], pos[ids[i]], pos[ids[next]]);
      if (score <= bestScore || share3(prev, i, next) || restFlat(i)) continue;
      best = i;
      bestScore = score;
    }
    if (best == n) return false;
    const size_t i = best;
    tris.push_back({ids[(i + n - 1) % n], ids[i], ids[(i + 1) % n]});
    ids.erase(ids.begin() + long(i));
    lab.erase(lab.begin() + long(i));
  }
  if (ids.size() == 3 && !share3(0, 1, 2)) tris.push_back({ids[0], ids[1], ids[2]});
  return ids.size() == 3;
}

// Drops the vertices from base on that no triangle from f0 uses, keeping their order.
void compact(Mesh& m, uint32_t base, size_t f0, Loops& loops) {
  const uint32_t nv = uint32_t(m.V.size()) - base;
  // The vertices left: those still used, in order.
  std::vector<uint32_t> to(nv, 0xFFFFFFFFu);
  for (size_t f = f0; f < m.F.size(); f++)
    for (uint32_t c : m.F[f]) to[c - base] = 0;
  uint32_t n = 0;
  for (uint32_t i = 0; i < nv; i++)
    if (to[i] == 0) {
      to[i] = n;
      m.V[base + n] = m.V[base + i];
      n++;
    }
  m.V.resize(base + n);
  for (size_t f = f0; f < m.F.size(); f++)
    for (uint32_t& c : m.F[f]) c = base + to[c - base];
  for (auto& l : loops)
    for (uint32_t& c : l) c = base + to[c - base];
}

// Welds the vertices from base on that lie within tau of each other (quantization leaves features
// a few units wide where four planes that meet at a point in the input no longer do, and
// distinct exact vertices may round to one double): each cluster becomes its first vertex, the
// triangles from f0 that lose a corner go, and so do pairs of triangles on the same corners facing
// opposite ways. Returns the vertices welded.
// Whether two of the vertices from base on lie within tau of each other (weld's test), by x.
bool anyNear(const Mesh& m, uint32_t base, double tau) {
  thread_local std::vector<uint32_t> byX;
  byX.resize(m.V.size() - base);
  for (uint32_t i = 0; i < byX.size(); i++) byX[i] = base + i;
  std::sort(byX.begin(), byX.end(), [&](uint32_t a, uint32_t b) { return m.V[a].x < m.V[b].x; });
  for (size_t i = 0; i < byX.size(); i++)
    for (size_t j = i + 1; j < byX.size() && m.V[byX[j]].x - m.V[byX[i]].x <= tau; j++)
      if (norm(m.V[byX[j]] - m.V[byX[i]]) <= tau) return true;
  return false;
}

size_t weld(Mesh& m, uint32_t base, size_t f0, double tau, Loops& loops) {
  if (!anyNear(m, base, tau)) return 0;  // nothing to weld (the common case), without the cells
  const uint32_t nv = uint32_t(m.V.size()) - base;
  UnionFind uf(nv);
  std::unordered_map<int64_t, std::vector<uint32_t>> cells;
  auto cell = [&](double x) { return int64_t(std::floor(x / tau)); };
  size_t welded = 0;
  for (uint32_t i = 0; i < nv; i++) {
    const V3& p = m.V[base + i];
    const int64_t cx = cell(p.x), cy = cell(p.y), cz = cell(p.z);
    for (int64_t x = cx - 1; x <= cx + 1; x++)
      for (int64_t y = cy - 1; y <= cy + 1; y++)
        for (int64_t z = cz - 1; z <= cz + 1; z++) {
          auto it = cells.find(cellKey(x, y, z));
          if (it == cells.end()) continue;
          for (uint32_t j : it->second)
            if (norm(m.V[base + j] - p) <= tau && uf.find(i) != uf.find(j)) {
              uf.unite(i, j);
              welded++;
            }
        }
    cells[cellKey(cx, cy, cz)].push_back(i);
  }
  if (!welded) return 0;
  for (auto& l : loops) {  // a loop's corners welded into one are one
    std::vector<uint32_t> w;
    for (uint32_t c : l) {
      const uint32_t r = base + uf.find(c - base);
      if (w.empty() || w.back() != r) w.push_back(r);
    }
    while (w.size() > 1 && w.back() == w.front()) w.pop_back();
    l.swap(w);
  }
  std::vector<std::array<uint32_t, 3>> F(m.F.begin() + long(f0), m.F.end());
  m.F.resize(f0);
  std::vector<std::pair<std::array<uint32_t, 3>, size_t>> keyed;  // sorted corners, triangle
  std::vector<std::array<uint32_t, 3>> kept;
  for (auto t : F) {
    for (auto& c : t) c = base + uf.find(c - base);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    std::array<uint32_t, 3> k = t;
    std::sort(k.begin(), k.end());
    keyed.push_back({k, kept.size()});
    kept.push_back(t);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> drop(kept.size(), 0);
  auto parity = [](const std::array<uint32_t, 3>& t) {  // the rotation that starts at the least corner
    const int m0 = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
    return t[size_t((m0 + 1) % 3)] < t[size_t((m0 + 2) % 3)];
  };
  for (size_t i = 0; i + 1 < keyed.size(); i++)
    if (keyed[i].first == keyed[i + 1].first) {
      const size_t a = keyed[i].second, b = keyed[i + 1].second;
      if (!drop[a] && !drop[b] && parity(kept[a]) != parity(kept[b])) drop[a] = drop[b] = 1, i++;
    }
  for (size_t i = 0; i < kept.size(); i++)
    if (!drop[i]) m.F.push_back(kept[i]);
  compact(m, base, f0, loops);
  return welded;
}

// Drops the closed shells (triangles from f0 joined through vertices) whose signed volume is not
// positive, cavities of the union, while an outward shell remains. Returns the shells dropped.
size_t fillVoids(Mesh& m, uint32_t base, size_t f0) {
  const uint32_t nv = uint32_t(m.V.size()) - base;
  UnionFind uf(nv);
  for (size_t f = f0; f < m.F.size(); f++)
    for (int k = 1; k < 3; k++) uf.unite(m.F[f][0] - base, m.F[f][size_t(k)] - base);
  if (nv == 0) return 0;
  const V3 o = m.V[base];
  std::unordered_map<uint32_t, double> vol;
  for (size_t f = f0; f < m.F.size(); f++) {
    const V3 a = m.V[m.F[f][0]] - o, b = m.V[m.F[f][1]] - o, c = m.V[m.F[f][2]] - o;
    vol[uf.find(m.F[f][0] - base)] += dot(a, cross(b, c));
  }
  size_t voids = 0, outward = 0;
  for (const auto& [s, v] : vol) (v > 0 ? outward : voids)++;
  if (!voids || !outward) return 0;
  size_t w = f0;
  for (size_t f = f0; f < m.F.size(); f++)
    if (vol[uf.find(m.F[f][0] - base)] > 0) m.F[w++] = m.F[f];
  m.F.resize(w);
  Loops none;
  compact(m, base, f0, none);
  return voids;
}

// analyze's counts of edges used once, edges used by more than two triangles, and vertices whose
// triangles form several fans, alone (the same tests, without its volume, area and components).
void edgeCounts(const Mesh& m, ConvexUnionStats& st) {
  const size_t nv = m.V.size(), nf = m.F.size();
  thread_local std::vector<std::pair<uint64_t, uint32_t>> uses;  // edge (lo << 32 | hi), corner 3 f + k
  uses.clear();
  auto degenerate = [&](const std::array<uint32_t, 3>& f) {
    return f[0] >= nv || f[1] >= nv || f[2] >= nv || f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
  };
  for (size_t t = 0; t < nf; t++) {
    const auto& f = m.F[t];
    if (degenerate(f)) continue;
    for (int k = 0; k < 3; k++) {
      const uint64_t u = f[size_t(k)], v = f[size_t((k + 1) % 3)];
      uses.push_back({std::min(u, v) << 32 | std::max(u, v), uint32_t(3 * t + size_t(k))});
    }
  }
  std::sort(uses.begin(), uses.end());
  UnionFind corners(3 * nf);
  std::vector<char> bad(nv, 0);
  size_t boundary = 0, nonManifold = 0;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].first == uses[i].first) j++;
    const uint32_t lo = uint32_t(uses[i].first >> 32), hi = uint32_t(uses[i].first);
    if (j - i == 1) {
      boundary++;
    } else if (j - i >= 3) {
      nonManifold++;
      bad[lo] = bad[hi] = 1;
    } else {  // the corners at lo, and at hi, of the two triangles joined
      auto cornerAt = [&](uint32_t c, uint32_t vertex) {
        const uint32_t f = c / 3, k = c % 3;
        return m.F[f][k] == vertex ? c : 3 * f + (k + 1) % 3;
      };
      corners.unite(cornerAt(uses[i].second, lo), cornerAt(uses[i + 1].second, lo));
      corners.unite(cornerAt(uses[i].second, hi), cornerAt(uses[i + 1].second, hi));
    }
    i = j;
  }
  std::vector<uint32_t> firstFan(nv, UINT32_MAX);
  for (size_t t = 0; t < nf; t++) {
    if (degenerate(m.F[t])) continue;
    for (int k = 0; k < 3; k++) {
      const uint32_t v = m.F[t][size_t(k)], r = corners.find(uint32_t(3 * t + size_t(k)));
      if (firstFan[v] == UINT32_MAX)
        firstFan[v] = r;
      else if (firstFan[v] != r)
        bad[v] = 1;
    }
  }
  st.boundaryEdges = boundary;
  st.nonManifoldEdges = nonManifold;
  st.nonManifoldVertices = size_t(std::count(bad.begin(), bad.end(), char(1)));
}

}  // namespace

bool meshPolygons(const std::vector<IPlane>& P, const Frame& fr, const std::vector<Poly>& polys, Mesh& out,
                  ConvexUnionStats& st, size_t nOpen, Loops& loops) {
  // Corners, merged where equal (a hash of their approximations, confirmed exactly).
  std::vector<Inst> inst;
  std::vector<size_t> first(polys.size() + 1, 0);
  for (size_t p = 0; p < polys.size(); p++) {
    const Poly& g = polys[p];
    const size_t n = g.E.size();
    first[p] = inst.size();
    for (size_t k = 0; k < n; k++) inst.push_back(makeInst(g.C[k]));
  }
  first[polys.size()] = inst.size();
  // The approximations only narrow the searches (within 1e-8 units of the exact points, far
  // under tol): exact tests decide, so doubles serve and keep the x87 out of the loops.
  const double tol = 1e-3;
  // The vertices by unit cell: the cell's last one, and each one's predecessor in its cell.
  constexpr uint32_t kNo = 0xFFFFFFFFu;
  std::unordered_map<int64_t, uint32_t> cells;
  cells.reserve(inst.size());
  std::vector<uint32_t> id(inst.size()), rep, prevInCell;
  for (size_t i = 0; i < inst.size(); i++) {
    const Inst& a = inst[i];
    const Corner& ac = a.c;
    uint32_t found = 0xFFFFFFFFu;
    const int64_t x0 = int64_t(std::floor(ac.x - tol)), x1 = int64_t(std::floor(ac.x + tol));
    const int64_t y0 = int64_t(std::floor(ac.y - tol)), y1 = int64_t(std::floor(ac.y + tol));
    const int64_t z0 = int64_t(std::floor(ac.z - tol)), z1 = int64_t(std::floor(ac.z + tol));
    for (int64_t x = x0; x <= x1 && found == 0xFFFFFFFFu; x++)
      for (int64_t y = y0; y <= y1 && found == 0xFFFFFFFFu; y++)
        for (int64_t z = z0; z <= z1 && found == 0xFFFFFFFFu; z++) {
          auto it = cells.find(cellKey(x, y, z));
          if (it == cells.end()) continue;
          for (uint32_t r = it->second; r != kNo; r = prevInCell[r])
            if (same(P, a, inst[rep[r]])) {
              found = r;
              break;
            }
        }
    if (found == 0xFFFFFFFFu) {
      found = uint32_t(rep.size());
      rep.push_back(uint32_t(i));
      auto [it, fresh] = cells.try_emplace(
          cellKey(int64_t(std::floor(ac.x)), int64_t(std::floor(ac.y)), int64_t(std::floor(ac.z))), found);
      prevInCell.push_back(fresh ? kNo : it->second);
      it->second = found;
    }
    id[i] = found;
  }
  st.vertices = rep.size();
  // The vertices by x, for the T-junction search.
  std::vector<uint32_t> byX(rep.size());
  for (uint32_t r = 0; r < rep.size(); r++) byX[r] = r;
  std::sort(byX.begin(), byX.end(), [&](uint32_t a, uint32_t b) { return inst[rep[a]].c.x < inst[rep[b]].c.x; });
  std::vector<double> xs(rep.size());
  for (size_t k = 0; k < byX.size(); k++) xs[k] = inst[rep[byX[k]]].c.x;
  const uint32_t base = uint32_t(out.V.size());
  for (uint32_t r : rep) {
    const Inst& a = inst[r];
    V3 p{double(fr.origin.x + a.x * fr.unit), double(fr.origin.y + a.y * fr.unit), double(fr.origin.z + a.z * fr.unit)};
    if (fr.grid > 0)
      p = V3{std::nearbyint(p.x / fr.grid) * fr.grid, std::nearbyint(p.y / fr.grid) * fr.grid,
             std::nearbyint(p.z / fr.grid) * fr.grid};
    out.V.push_back(p);
  }
  const size_t f0 = out.F.size();
  std::vector<uint32_t> ids;
  std::vector<Labels> lab;
  std::vector<std::pair<double, uint32_t>> onEdge;
  std::vector<std::array<uint32_t, 3>> tris;
  std::vector<uint32_t> onS;  // the vertices on the polygon's plane, in its box
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> openEdges(nOpen);
  size_t failed = 0;
  for (size_t p = 0; p < polys.size(); p++) {
    const Poly& g = polys[p];
    const int n = int(g.E.size());
    ids.clear();
    lab.clear();
    double plx = INFINITY, phx = -INFINITY, ply = INFINITY, phy = -INFINITY, plz = INFINITY, phz = -INFINITY;
    for (int k = 0; k < n; k++) {
      const Corner& u = g.C[size_t(k)];
      plx = std::min(plx, u.x), phx = std::max(phx, u.x);
      ply = std::min(ply, u.y), phy = std::max(phy, u.y);
      plz = std::min(plz, u.z), phz = std::max(phz, u.z);
    }
    onS.clear();
    for (size_t q = size_t(std::lower_bound(xs.begin(), xs.end(), plx - tol) - xs.begin());
         q < xs.size() && xs[q] <= phx + tol; q++) {
      const Corner& c = inst[rep[byX[q]]].c;
      if (c.y < ply - tol || c.y > phy + tol || c.z < plz - tol || c.z > phz + tol) continue;
      if (onPlane(P, c, g.S)) onS.push_back(byX[q]);
    }
    for (int k = 0; k < n; k++) {
      const Inst& u = inst[first[p] + size_t(k)];
      const Inst& v = inst[first[p] + size_t((k + 1) % n)];
      ids.push_back(id[first[p] + size_t(k)]);
      lab.push_back({(k + n - 1) % n, k});
      // Vertices strictly inside edge k: on its line, strictly behind its neighbours' planes.
      const int e = g.E[size_t(k)], ep = g.E[size_t((k + n - 1) % n)], en = g.E[size_t((k + 1) % n)];
      const Corner &uc = u.c, &vc = v.c;
      const double lx = std::min(uc.x, vc.x) - tol, hx = std::max(uc.x, vc.x) + tol;
      const double ly = std::min(uc.y, vc.y) - tol, hy = std::max(uc.y, vc.y) + tol;
      const double lz = std::min(uc.z, vc.z) - tol, hz = std::max(uc.z, vc.z) + tol;
      onEdge.clear();
      for (uint32_t w : onS) {
        const Inst& c = inst[rep[w]];
        const Corner& cc = c.c;
        if (cc.x < lx || cc.x > hx || cc.y < ly || cc.y > hy || cc.z < lz || cc.z > hz) continue;
        if (w == ids.back() || w == id[first[p] + size_t((k + 1) % n)]) continue;
        if (!onPlane(P, cc, e) || orient(P, cc, ep) >= 0 || orient(P, cc, en) >= 0) continue;
        const double t = (c.x - u.x) * (v.x - u.x) + (c.y - u.y) * (v.y - u.y) + (c.z - u.z) * (v.z - u.z);
        onEdge.push_back({t, w});
      }
      std::sort(onEdge.begin(), onEdge.end());
      for (const auto& [t, w] : onEdge) {
        ids.push_back(w);
        lab.push_back({k, -1});
      }
      st.tJunctions += onEdge.size();
    }
    if (g.open >= 0) {  // left open: its outline's edges, for the loops
      for (size_t q = 0; q < ids.size(); q++)
        openEdges[size_t(g.open)].push_back({base + ids[q], base + ids[(q + 1) % ids.size()]});
      continue;
    }
    tris.clear();
    if (!earClip(ids, lab, out.V.data() + base, tris)) failed++;
    for (const auto& t : tris) out.F.push_back({base + t[0], base + t[1], base + t[2]});
  }
  // Each open group's loops: its polygons' edges less those two of them share (both ways),
  // chained; they run as the removed face did, counter-clockwise about its outward normal.
  loops.clear();
  size_t loopEdges = 0, badLoops = 0;
  for (auto& E : openEdges) {
    std::sort(E.begin(), E.end());
    std::vector<std::pair<uint32_t, uint32_t>> keep;
    for (const auto& e : E)
      if (!std::binary_search(E.begin(), E.end(), std::pair<uint32_t, uint32_t>{e.second, e.first})) keep.push_back(e);
    loopEdges += keep.size();
    std::vector<char> used(keep.size(), 0);
    for (size_t s0 = 0; s0 < keep.size(); s0++) {
      if (used[s0]) continue;
      std::vector<uint32_t> l;
      size_t at = s0, last = s0;
      while (!used[at]) {
        used[at] = 1;
        last = at;
        l.push_back(keep[at].first);
        auto it = std::lower_bound(keep.begin(), keep.end(), std::pair<uint32_t, uint32_t>{keep[at].second, 0});
        if (it == keep.end() || it->first != keep[at].second) break;
        at = size_t(it - keep.begin());
      }
      badLoops += keep[last].second != l.front();  // it does not close
      loops.push_back(l);
    }
  }
  st.welded = weld(out, base, f0, 1e-3 * fr.unit, loops);
  if (!nOpen) st.voids = fillVoids(out, base, f0);
  loopEdges = 0;
  for (const auto& l : loops) loopEdges += l.size();
  // Edges and fans (out holds this union alone).
  edgeCounts(out, st);
  if (failed) st.boundaryEdges += failed;  // an untriangulated polygon leaves a hole
  st.boundaryEdges = st.boundaryEdges >= loopEdges ? st.boundaryEdges - loopEdges : st.boundaryEdges;
  st.boundaryEdges += badLoops;
  return st.boundaryEdges == 0 && st.nonManifoldEdges == 0 && st.nonManifoldVertices == 0;
}

}  // namespace gk::cu
