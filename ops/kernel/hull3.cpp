// hull3.cpp: quickhull in 3D over integer points with exact 128-bit plane tests: conflict
// lists per face, farthest point first, horizon by visibility search, cone of new faces.
#include "hull3.h"

#include <algorithm>
#include <cmath>

namespace gk {

namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

inline void faceGeometry(HullWorkspace::Face& f, const IP3* p) {
  const IP3 &a = p[f.v[0]], &b = p[f.v[1]], &c = p[f.v[2]];
  const int64_t ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const int64_t vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  f.n[0] = uy * vz - uz * vy;
  f.n[1] = uz * vx - ux * vz;
  f.n[2] = ux * vy - uy * vx;
  f.off = __int128(f.n[0]) * a.x + __int128(f.n[1]) * a.y + __int128(f.n[2]) * a.z;
}

// Signed distance of q above f's plane, scaled by |n|: > 0 means q sees the face.
inline __int128 above(const HullWorkspace::Face& f, const IP3& q) {
  return __int128(f.n[0]) * q.x + __int128(f.n[1]) * q.y + __int128(f.n[2]) * q.z - f.off;
}

uint32_t newFace(HullWorkspace& ws, uint32_t a, uint32_t b, uint32_t c, const IP3* p) {
  uint32_t id;
  if (!ws.freeFaces.empty()) {
    id = ws.freeFaces.back();
    ws.freeFaces.pop_back();
  } else {
    id = uint32_t(ws.faces.size());
    ws.faces.emplace_back();
    ws.mark.push_back(0);
  }
  HullWorkspace::Face& f = ws.faces[id];
  f.v[0] = a;
  f.v[1] = b;
  f.v[2] = c;
  f.nb[0] = f.nb[1] = f.nb[2] = kNone;
  f.head = kNone;
  f.alive = true;
  faceGeometry(f, p);
  ws.mark[id] = 0;
  return id;
}

inline int64_t sq(int64_t a) { return a * a; }

// The point farthest from a (squared distance in double, only used to choose).
uint32_t farthestFrom(const IP3* p, size_t n, const IP3& a) {
  double best = -1;
  uint32_t bi = 0;
  for (size_t i = 0; i < n; ++i) {
    double d = double(sq(p[i].x - a.x)) + double(sq(p[i].y - a.y)) + double(sq(p[i].z - a.z));
    if (d > best) best = d, bi = uint32_t(i);
  }
  return bi;
}

}  // namespace

bool convexHull(const IP3* p, size_t n, HullWorkspace& ws, std::vector<std::array<uint32_t, 3>>& tris) {
  tris.clear();
  ws.faces.clear();
  ws.mark.clear();
  ws.freeFaces.clear();
  ws.stack.clear();
  ws.stamp = 0;  // marks are cleared per call, so stamps restart
  if (n < 4) return false;

  // --- initial tetrahedron: two far points, the farthest from their line, the farthest from
  // their plane; the last two choices are checked exactly for degeneracy.
  uint32_t i0 = 0;
  for (uint32_t i = 1; i < n; ++i)
    if (p[i].x < p[i0].x || (p[i].x == p[i0].x && (p[i].y < p[i0].y || (p[i].y == p[i0].y && p[i].z < p[i0].z))))
      i0 = i;
  uint32_t i1 = farthestFrom(p, n, p[i0]);
  i0 = farthestFrom(p, n, p[i1]);
  if (p[i0].x == p[i1].x && p[i0].y == p[i1].y && p[i0].z == p[i1].z) return false;
  const int64_t ex = p[i1].x - p[i0].x, ey = p[i1].y - p[i0].y, ez = p[i1].z - p[i0].z;
  uint32_t i2 = kNone;
  double best = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const int64_t fx = p[i].x - p[i0].x, fy = p[i].y - p[i0].y, fz = p[i].z - p[i0].z;
    const int64_t cx = ey * fz - ez * fy, cy = ez * fx - ex * fz, cz = ex * fy - ey * fx;
    if (cx == 0 && cy == 0 && cz == 0) continue;
    double d = double(cx) * double(cx) + double(cy) * double(cy) + double(cz) * double(cz);
    if (d > best) best = d, i2 = i;
  }
  if (i2 == kNone) return false;
  HullWorkspace::Face base{};
  base.v[0] = i0, base.v[1] = i1, base.v[2] = i2;
  faceGeometry(base, p);
  // The first point whose |h| as a double is the largest: found as the largest exact |h| (no
  // conversion, a library call for 128 bits), then the first point whose |h| rounds to the
  // same double, converting only those within 2^-50 of it (the rest round lower).
  unsigned __int128 top = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const __int128 h = above(base, p[i]);
    const unsigned __int128 a = h < 0 ? (unsigned __int128)(-h) : (unsigned __int128)h;
    if (a > top) top = a;
  }
  if (top == 0) return false;
  const double topD = double(top);
  const unsigned __int128 nearTop = top - (top >> 50);
  uint32_t i3 = kNone;
  for (uint32_t i = 0; i < n && i3 == kNone; ++i) {
    const __int128 h = above(base, p[i]);
    const unsigned __int128 a = h < 0 ? (unsigned __int128)(-h) : (unsigned __int128)h;
    if (a >= nearTop && double(a) == topD) i3 = i;
  }
  if (above(base, p[i3]) > 0) std::swap(i1, i2);  // i3 below the base: base faces outward
  // Faces of the tetrahedron, all outward: base (i0,i1,i2), sides meeting at i3.
  const uint32_t f0 = newFace(ws, i0, i1, i2, p);
  const uint32_t f1 = newFace(ws, i1, i0, i3, p);
  const uint32_t f2 = newFace(ws, i2, i1, i3, p);
  const uint32_t f3 = newFace(ws, i0, i2, i3, p);
  // Neighbours across each edge v[k] -> v[k+1].
  auto link = [&](uint32_t f, uint32_t a, uint32_t b, uint32_t c) {
    ws.faces[f].nb[0] = a, ws.faces[f].nb[1] = b, ws.faces[f].nb[2] = c;
  };
  link(f0, f1, f2, f3);  // i0i1 | f1, i1i2 | f2, i2i0 | f3
  link(f1, f0, f3, f2);  // i1i0 | f0, i0i3 | f3, i3i1 | f2
  link(f2, f0, f1, f3);  // i2i1 | f0, i1i3 | f1, i3i2 | f3
  link(f3, f0, f2, f1);  // i0i2 | f0, i2i3 | f2, i3i0 | f1

  // --- conflict lists: each remaining point goes to the first face it sees.
  ws.next.assign(n, kNone);
  ws.startFace.assign(n, kNone);
  for (uint32_t i = 0; i < n; ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    for (uint32_t f : {f0, f1, f2, f3}) {
      if (above(ws.faces[f], p[i]) > 0) {
        ws.next[i] = ws.faces[f].head;
        ws.faces[f].head = i;
        break;
      }
    }
  }
  for (uint32_t f : {f0, f1, f2, f3})
    if (ws.faces[f].head != kNone) ws.stack.push_back(f);

  // --- main loop
  while (!ws.stack.empty()) {
    const uint32_t f = ws.stack.back();
    ws.stack.pop_back();
    if (!ws.faces[f].alive || ws.faces[f].head == kNone) continue;
    // The farthest point of f's conflict list (the scaled distance orders points of one face).
    uint32_t eye = kNone;
    __int128 bestD = 0;
    for (uint32_t q = ws.faces[f].head; q != kNone; q = ws.next[q]) {
      __int128 d = above(ws.faces[f], p[q]);
      if (eye == kNone || d > bestD) bestD = d, eye = q;
    }
    const IP3& e = p[eye];
    // Visible faces: search from f across edges while the eye sees the neighbour.
    const uint32_t stamp = ++ws.stamp;
    ws.visible.clear();
    ws.visible.push_back(f);
    ws.mark[f] = stamp;
    for (size_t k = 0; k < ws.visible.size(); ++k) {
      const HullWorkspace::Face& vf = ws.faces[ws.visible[k]];
      for (int j = 0; j < 3; ++j) {
        const uint32_t g = vf.nb[j];
        if (ws.mark[g] == stamp || ws.mark[g] == stamp + 1) continue;
        if (above(ws.faces[g], e) > 0) {
          ws.mark[g] = stamp;
          ws.visible.push_back(g);
        } else {
          ws.mark[g] = stamp + 1;  // seen, not visible
        }
      }
    }
    ++ws.stamp;  // stamps stamp and stamp + 1 are now used
    // Horizon edges u -> v of visible faces whose neighbour is not visible; a new face
    // (u, v, eye) replaces each.
    ws.horizon.clear();
    for (uint32_t vfi : ws.visible) {
      for (int j = 0; j < 3; ++j) {
        const uint32_t g = ws.faces[vfi].nb[j];
        if (ws.mark[g] == stamp) continue;
        const uint32_t u = ws.faces[vfi].v[j], v = ws.faces[vfi].v[(j + 1) % 3];
        const uint32_t nf = newFace(ws, u, v, eye, p);
        HullWorkspace::Face& gf = ws.faces[g];
        for (int k = 0; k < 3; ++k)
          if (gf.v[k] == v && gf.v[(k + 1) % 3] == u) gf.nb[k] = nf;
        ws.faces[nf].nb[0] = g;
        ws.startFace[u] = nf;
        ws.horizon.push_back(nf);
      }
    }
    for (uint32_t nf : ws.horizon) {
      HullWorkspace::Face& F = ws.faces[nf];
      const uint32_t g = ws.startFace[F.v[1]];  // (v, x, eye): its edge eye -> v is ours v -> eye
      F.nb[1] = g;
      ws.faces[g].nb[2] = nf;
    }
    // Points that saw a visible face go to the first new face they see, or are inside now.
    ws.orphans.clear();
    for (uint32_t vfi : ws.visible) {
      for (uint32_t q = ws.faces[vfi].head; q != kNone; q = ws.next[q])
        if (q != eye) ws.orphans.push_back(q);
      ws.faces[vfi].alive = false;
      ws.faces[vfi].head = kNone;
      ws.freeFaces.push_back(vfi);
    }
    for (uint32_t q : ws.orphans) {
      for (uint32_t nf : ws.horizon) {
        if (above(ws.faces[nf], p[q]) > 0) {
          ws.next[q] = ws.faces[nf].head;
          ws.faces[nf].head = q;
          break;
        }
      }
    }
    for (uint32_t nf : ws.horizon)
      if (ws.faces[nf].head != kNone) ws.stack.push_back(nf);
  }

  for (const HullWorkspace::Face& F : ws.faces)
    if (F.alive) tris.push_back({F.v[0], F.v[1], F.v[2]});
  return true;
}

}  // namespace gk
