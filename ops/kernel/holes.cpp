// holes.cpp: the artefact as a solid: every boundary loop capped by a fan (capHoles, fit.h).
#include "fit.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

#include "parallel.h"

namespace gk {

namespace {

double triArea(V3 a, V3 b, V3 c) { return 0.5 * norm(cross(b - a, c - a)); }

}  // namespace

Mesh capHoles(const Mesh& mesh, HoleInfo* info) {
  Mesh out;
  if (!capHolesInto(mesh, out, info)) out = mesh;
  return out;
}

bool capHolesInto(const Mesh& mesh, Mesh& out, HoleInfo* info) {
  HoleInfo hi;
  bool copied = false;  // out becomes the mesh at the first cap: a closed scan is never copied
  size_t nv = mesh.V.size();
  if (nv >= (size_t(1) << 31)) throw GeomError("closeholes: the mesh has 2^31 vertices or more");
  // The undirected edges grouped by their smaller vertex (a counting sort), each held as its
  // larger vertex with the top bit set when its triangle runs it from the larger end: 4 bytes
  // an edge. Then each vertex's few edges are sorted, and an edge met once is on the boundary.
  // (Not 16 bytes an edge twice over, as key and ends, sorted: on a million-triangle scan that
  // sort was most of closeholes' time.)
  std::vector<uint32_t> at(nv + 1, 0);
  auto eachEdge = [&](auto&& f) {
    for (const auto& t : mesh.F) {
      if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
      for (int k = 0; k < 3; k++)
        if (t[k] != t[(k + 1) % 3]) f(t[k], t[(k + 1) % 3]);
    }
  };
  for (const auto& t : mesh.F)
    if (t[0] < nv && t[1] < nv && t[2] < nv) hi.surfaceArea += triArea(mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]);
  eachEdge([&](uint32_t a, uint32_t b) { at[std::min(a, b) + 1]++; });
  for (size_t v = 0; v < nv; v++) at[v + 1] += at[v];
  constexpr uint32_t kDown = 0x80000000u, kIndex = 0x7FFFFFFFu;
  std::vector<uint32_t> other(at[nv]);
  eachEdge([&](uint32_t a, uint32_t b) { other[at[std::min(a, b)]++] = a < b ? b : (a | kDown); });
  struct E {
    uint32_t a, b;
  };  // a boundary edge, in its triangle's direction
  std::vector<E> boundary;
  for (size_t v = 0, b = 0; v < nv; v++) {
    const size_t e = at[v];  // the fill moved each start to the next vertex's
    std::sort(other.begin() + b, other.begin() + e, [](uint32_t x, uint32_t y) { return (x & kIndex) < (y & kIndex); });
    for (size_t i = b; i < e;) {
      size_t j = i + 1;
      while (j < e && (other[j] & kIndex) == (other[i] & kIndex)) j++;
      if (j - i == 1) {
        const uint32_t w = other[i] & kIndex;
        boundary.push_back(other[i] & kDown ? E{w, uint32_t(v)} : E{uint32_t(v), w});
      }
      i = j;
    }
    b = e;
  }
  hi.boundaryEdges = boundary.size();
  if (!boundary.empty()) {
    // Incidence lists of boundary edges per vertex (CSR).
    std::vector<uint32_t> start(nv + 1, 0), inc(boundary.size() * 2);
    for (const E& e : boundary) {
      start[e.a + 1]++;
      start[e.b + 1]++;
    }
    for (size_t v = 0; v < nv; v++) start[v + 1] += start[v];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t k = 0; k < boundary.size(); k++) {
      inc[fill[boundary[k].a]++] = k;
      inc[fill[boundary[k].b]++] = k;
    }
    std::vector<char> used(boundary.size(), 0);
    std::vector<int> pos(nv, -1);  // index of a vertex in the current walk, or -1
    std::vector<uint32_t> walk;
    std::vector<int> dirs;  // +1 when walk edge i runs in its triangle's direction
    // Caps one simple loop (a closed walk that visits no vertex twice).
    auto capLoop = [&](const uint32_t* loop, const int* dir, size_t n) {
      if (n < 3) return;
      long along = 0;
      for (size_t i = 0; i < n; i++) along += dir[i];
      V3 c{0, 0, 0};
      for (size_t i = 0; i < n; i++) c = c + mesh.V[loop[i]];
      c = c / double(n);
      V3 nrm{0, 0, 0};  // Newell's normal: its length is twice the area the loop encloses
      double fan = 0;
      for (size_t i = 0; i < n; i++) {
        V3 p = mesh.V[loop[i]], q = mesh.V[loop[(i + 1) % n]];
        nrm = nrm + cross(p - c, q - c);
        fan += triArea(c, p, q);
      }
      // A loop that encloses next to no area is a crack (both sides of a seam that was never
      // stitched, as in an unwelded scan with T-junctions): its sides already meet, and a fan
      // across it would cut through the solid, so it is left as it is.
      if (0.5 * norm(nrm) < 0.2 * fan) {
        hi.cracks++;
        return;
      }
      nrm = normalized(nrm);
      for (size_t i = 0; i < n; i++)
        hi.capFlatness = std::max(hi.capFlatness, std::fabs(dot(mesh.V[loop[i]] - c, nrm)));
      if (!copied) out = mesh, copied = true;
      uint32_t ci = static_cast<uint32_t>(out.V.size());
      out.V.push_back(c);
      for (size_t i = 0; i < n; i++) {
        uint32_t p = loop[i], q = loop[(i + 1) % n];
        // The loop's edges run along their triangles' boundary direction; the cap runs against it.
        if (along >= 0)
          out.F.push_back({ci, q, p});
        else
          out.F.push_back({ci, p, q});
      }
      hi.capTriangles += n;
      hi.capArea += fan;
      hi.largestCapArea = std::max(hi.largestCapArea, fan);
      hi.loops++;
    };
    for (uint32_t k0 = 0; k0 < boundary.size(); k0++) {
      if (used[k0]) continue;
      // Walk from edge k0 along unused boundary edges. Where several loops meet at a vertex the
      // walk may come back to a vertex it has passed: the stretch since then is a simple loop
      // and is capped on its own, so loops touching at a vertex are never merged into one.
      used[k0] = 1;
      walk.assign(1, boundary[k0].a);
      dirs.assign(1, 1);
      pos[boundary[k0].a] = 0;
      uint32_t cur = boundary[k0].b;
      for (;;) {
        if (pos[cur] >= 0) {
          size_t at = size_t(pos[cur]);
          capLoop(&walk[at], &dirs[at], walk.size() - at);
          for (size_t i = at + 1; i < walk.size(); i++) pos[walk[i]] = -1;
          walk.resize(at + 1);
          dirs.resize(at + 1);
        } else {
          pos[cur] = int(walk.size());
          walk.push_back(cur);
          dirs.push_back(0);
        }
        // Next edge: prefer one that goes on in the triangles' direction.
        uint32_t pick = UINT32_MAX;
        for (uint32_t q = start[cur]; q < start[cur + 1]; q++) {
          uint32_t k = inc[q];
          if (used[k]) continue;
          if (pick == UINT32_MAX || boundary[k].a == cur) pick = k;
          if (boundary[k].a == cur) break;
        }
        if (pick == UINT32_MAX) break;
        used[pick] = 1;
        const E& e = boundary[pick];
        dirs.back() = e.a == cur ? 1 : -1;
        cur = e.a == cur ? e.b : e.a;
      }
      if (walk.size() > 1) hi.openChains++;  // a chain that did not close: nothing sensible to cap
      for (uint32_t v : walk) pos[v] = -1;
    }
  }
  if (info) *info = hi;
  return copied;
}

}  // namespace gk
