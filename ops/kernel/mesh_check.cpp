// mesh_check.cpp: analyze() and signedVolume(): edge-use counts, orientation, components,
// non-manifold vertices, area and volume, from one sort of the 3F directed edges.
#include "mesh_check.h"

#include <algorithm>
#include <numeric>

#include "mesh_ops.h"
#include "union_find.h"

namespace gk {

namespace {

// Corners referring to a vertex that does not exist, or a repeated corner: left out of topology.
inline bool topologicallyDegenerate(const std::array<uint32_t, 3>& f, size_t nv) {
  return f[0] >= nv || f[1] >= nv || f[2] >= nv || f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
}

// One directed edge use: the undirected key (lo << 32 | hi), and (corner index << 1 | reversed).
// The corner index 3*f+k names the edge from corner k to corner k+1 of triangle f.
struct EdgeUse {
  uint64_t key;
  uint64_t tag;
};

}  // namespace

double signedVolume(const Mesh& m) {
  const size_t nv = m.V.size();
  const V3 o = m.V.empty() ? V3() : boxCenter(m.bbox());
  double vol = 0;
  for (const auto& f : m.F) {
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv) continue;
    const V3 a = m.V[f[0]] - o, b = m.V[f[1]] - o, c = m.V[f[2]] - o;
    vol += dot(a, cross(b, c));
  }
  return vol / 6.0;
}

MeshStats analyze(const Mesh& m) {
  MeshStats s;
  const size_t nv = m.V.size(), nf = m.F.size();
  s.vertices = nv;
  s.triangles = nf;
  s.volume = signedVolume(m);

  std::vector<EdgeUse> uses;
  uses.reserve(3 * nf);
  for (size_t t = 0; t < nf; ++t) {
    const auto& f = m.F[t];
    if (topologicallyDegenerate(f, nv)) {
      ++s.degenerate;
      continue;
    }
    const V3 a = m.V[f[0]], b = m.V[f[1]], c = m.V[f[2]];
    const double twiceArea = norm(cross(b - a, c - a));
    s.area += 0.5 * twiceArea;
    const V3 e0 = b - a, e1 = c - b, e2 = a - c;
    const double longest2 = std::max({dot(e0, e0), dot(e1, e1), dot(e2, e2)});
    if (!(twiceArea > 1e-14 * longest2)) ++s.degenerate;  // zero area within rounding
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = f[k], v = f[(k + 1) % 3];
      const uint64_t lo = std::min(u, v), hi = std::max(u, v);
      uses.push_back({lo << 32 | hi, (uint64_t(3 * t + k) << 1) | (u > v ? 1u : 0u)});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });

  // Faces joined through any shared edge form components; corners around a vertex joined through
  // a manifold edge (exactly two uses) form that vertex's fans.
  UnionFind faces(nf), corners(3 * nf);
  std::vector<char> onBadEdge(nv, 0);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    int forward = 0;
    while (j < uses.size() && uses[j].key == uses[i].key) forward += (uses[j++].tag & 1) == 0;
    const size_t count = j - i;
    const uint32_t lo = uint32_t(uses[i].key >> 32), hi = uint32_t(uses[i].key);
    if (count == 1) {
      ++s.boundary_edges;
    } else if (count >= 3) {
      ++s.nonmanifold_edges;
      onBadEdge[lo] = onBadEdge[hi] = 1;
    } else if (forward != 1) {
      s.oriented = false;
    }
    for (size_t k = i + 1; k < j; ++k) faces.unite(uint32_t((uses[i].tag >> 1) / 3), uint32_t((uses[k].tag >> 1) / 3));
    if (count == 2) {
      // Edge from corner c to corner next(c) in each face; join the corners at lo and at hi.
      auto cornerAt = [&](uint64_t tag, uint32_t vertex) {
        const uint32_t c = uint32_t(tag >> 1), f = c / 3, k = c % 3;
        return m.F[f][k] == vertex ? c : 3 * f + (k + 1) % 3;
      };
      corners.unite(cornerAt(uses[i].tag, lo), cornerAt(uses[i + 1].tag, lo));
      corners.unite(cornerAt(uses[i].tag, hi), cornerAt(uses[i + 1].tag, hi));
    }
    i = j;
  }

  std::vector<char> used(nf, 0);
  for (size_t t = 0; t < nf; ++t) {
    if (topologicallyDegenerate(m.F[t], nv)) continue;
    used[t] = 1;
    s.components += faces.find(uint32_t(t)) == t;
  }

  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> firstFan(nv, kNone);
  std::vector<char> bad = std::move(onBadEdge);
  for (size_t t = 0; t < nf; ++t) {
    if (!used[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.F[t][k], r = corners.find(uint32_t(3 * t + k));
      if (firstFan[v] == kNone)
        firstFan[v] = r;
      else if (firstFan[v] != r)
        bad[v] = 1;
    }
  }
  for (char b : bad) s.nonmanifold_vertices += b != 0;
  return s;
}

}  // namespace gk
