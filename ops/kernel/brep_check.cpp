// brep_check.cpp: the B-rep's consistency check (every pointer, loop, vertex cycle, ring list and
// count, and Euler-Poincaré per shell) and its triangulation into the project's mesh (each face by
// fillPolygons).
#include <cmath>
#include <numeric>

#include "brep.h"
#include "polyfill.h"

namespace gk {

bool Brep::valid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  const int H = int(he_.size());
  size_t nv = 0, nh = 0, nf = 0, nr = 0;
  std::vector<int> incoming(H, 0), perFace(fs_.size(), 0), perVert(vs_.size(), 0);
  for (int h = 0; h < H; h++) {
    const HalfEdge& x = he_[h];
    if (!x.alive) continue;
    nh++;
    std::string at = "edge " + std::to_string(h) + ": ";
    if (!he_[h ^ 1].alive) return bad(at + "its mate is dead");
    if (x.vert < 0 || size_t(x.vert) >= vs_.size() || !vs_[x.vert].alive) return bad(at + "dead vertex");
    if (x.face < 0 || size_t(x.face) >= fs_.size() || !fs_[x.face].alive) return bad(at + "dead face");
    if (x.next < 0 || x.next >= H || !he_[x.next].alive) return bad(at + "dead next");
    if (he_[x.next].face != x.face) return bad(at + "next is on another loop");
    if (he_[x.next].vert != he_[h ^ 1].vert) return bad(at + "next does not start where it ends");
    incoming[x.next]++;
    perFace[x.face]++;
    perVert[x.vert]++;
  }
  for (int h = 0; h < H; h++)
    if (he_[h].alive && incoming[h] != 1)
      return bad("edge " + std::to_string(h) + " follows " + std::to_string(incoming[h]) + " edges");
  for (size_t f = 0; f < fs_.size(); f++) {
    const Face& F = fs_[f];
    if (!F.alive) continue;
    std::string at = "face " + std::to_string(f) + ": ";
    if (F.edge < 0 || F.edge >= H || !he_[F.edge].alive || he_[F.edge].face != int(f))
      return bad(at + "its edge is not on it");
    int n = 0;
    for (int e = F.edge;;) {
      n++;
      e = he_[e].next;
      if (e == F.edge) break;
      if (n > H) return bad(at + "loop does not close");
    }
    if (n != perFace[f])
      return bad(at + "loop of " + std::to_string(n) + " edges, but " + std::to_string(perFace[f]) + " name it");
    if (F.base == int(f)) {
      nf++;
      for (int r = F.nextRing, k = 0; r >= 0; r = fs_[r].nextRing, k++) {
        if (size_t(r) >= fs_.size() || !fs_[r].alive || fs_[r].base != int(f) || r == int(f))
          return bad(at + "bad ring list");
        if (k > int(fs_.size())) return bad(at + "ring list does not end");
        nr++;
      }
    } else if (F.base < 0 || size_t(F.base) >= fs_.size() || !fs_[F.base].alive || fs_[F.base].base != F.base) {
      return bad(at + "a ring of a dead face or of a ring");
    }
  }
  size_t ringsAlive = 0;
  for (size_t f = 0; f < fs_.size(); f++) ringsAlive += fs_[f].alive && fs_[f].base != int(f);
  if (ringsAlive != nr) return bad("a ring is missing from its face's ring list");
  for (size_t v = 0; v < vs_.size(); v++) {
    if (!vs_[v].alive) continue;
    nv++;
    int e0 = vs_[v].edge;
    std::string at = "vertex " + std::to_string(v) + ": ";
    if (e0 < 0 || e0 >= H || !he_[e0].alive || he_[e0].vert != int(v)) return bad(at + "its edge does not start there");
    int n = 0;
    for (int e = e0;;) {
      n++;
      e = he_[e ^ 1].next;
      if (e == e0) break;
      if (n > H) return bad(at + "cycle does not close");
    }
    if (n != perVert[v])
      return bad(at + "cycle of " + std::to_string(n) + " edges, but " + std::to_string(perVert[v]) + " start there");
  }
  if (nv != nV_ || nh != 2 * nE_ || nf != nF_ || nr != nR_) return bad("the element counts are off");
  // Euler-Poincaré per shell: V - E + F - R = 2(1 - H) with genus H >= 0.
  std::vector<int> up(vs_.size());
  std::iota(up.begin(), up.end(), 0);
  auto find = [&](int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  };
  for (int h = 0; h < H; h += 2)
    if (he_[h].alive) up[find(he_[h].vert)] = find(he_[h + 1].vert);
  for (size_t f = 0; f < fs_.size(); f++)
    if (fs_[f].alive && fs_[f].base != int(f)) up[find(he_[fs_[f].edge].vert)] = find(he_[fs_[fs_[f].base].edge].vert);
  std::vector<long> chi(vs_.size(), 0);
  for (size_t v = 0; v < vs_.size(); v++)
    if (vs_[v].alive) chi[find(int(v))] += 2;  // in halves: each edge is counted from both sides
  for (int h = 0; h < H; h++)
    if (he_[h].alive) chi[find(he_[h].vert)] -= 1;
  for (size_t f = 0; f < fs_.size(); f++)
    if (fs_[f].alive) chi[find(he_[fs_[f].edge].vert)] += fs_[f].base == int(f) ? 2 : -2;
  for (size_t v = 0; v < vs_.size(); v++) {
    if (!vs_[v].alive || find(int(v)) != int(v)) continue;
    long c = chi[v] / 2;
    if (chi[v] % 4 != 0 || c > 2) return bad("a shell has V-E+F-R = " + std::to_string(c) + ", not 2(1-genus)");
  }
  return true;
}

Mesh Brep::toMesh() const {
  Mesh m;
  std::vector<int> index(vs_.size(), -1);
  for (size_t v = 0; v < vs_.size(); v++)
    if (vs_[v].alive) {
      index[v] = int(m.V.size());
      m.V.push_back(vs_[v].pos);
    }
  std::vector<P2> pts;
  std::vector<uint32_t> ids;  // per point of pts: its mesh vertex
  std::vector<std::vector<uint32_t>> loops;
  std::vector<std::array<uint32_t, 3>> tris;
  for (size_t f = 0; f < fs_.size(); f++) {
    if (!fs_[f].alive || fs_[f].base != int(f)) continue;
    std::vector<int> outer = faceLoop(fs_[f].edge);
    if (outer.size() < 3) continue;
    V3 n;
    try {
      n = faceNormal(fs_[f].edge);
    } catch (const GeomError&) {
      continue;  // collinear: no area to cover
    }
    V3 u = std::fabs(n.x) < 0.9 ? cross(n, V3(1, 0, 0)) : cross(n, V3(0, 1, 0));
    u = u / std::sqrt(dot(u, u));
    const V3 w = cross(n, u);
    // the face in its plane, (u, w, n) right-handed: the outer loop counter-clockwise, its rings
    // clockwise; loops may touch at vertices
    pts.clear();
    ids.clear();
    loops.assign(1, {});
    auto add = [&](const std::vector<int>& loop, std::vector<uint32_t>& into) {
      for (int e : loop) {
        const V3 p = vs_[he_[e].vert].pos;
        into.push_back(uint32_t(pts.size()));
        pts.push_back({dot(p, u), dot(p, w)});
        ids.push_back(uint32_t(index[he_[e].vert]));
      }
    };
    add(outer, loops[0]);
    for (int r = fs_[f].nextRing; r >= 0; r = fs_[r].nextRing) {
      loops.emplace_back();
      add(faceLoop(fs_[r].edge), loops.back());
    }
    tris.clear();
    fillPolygons(pts, loops, tris);
    for (const auto& t : tris) m.F.push_back({ids[t[0]], ids[t[1]], ids[t[2]]});
  }
  return m;
}

}  // namespace gk
