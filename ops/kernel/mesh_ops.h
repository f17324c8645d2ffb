// mesh_ops.h: whole-mesh transforms and clean-up (translate, scale, merge, weld) and box helpers.
// Plain functions over gk::Mesh and gk::Box; meshes are taken by value so callers can move them in.
#pragma once
#include <cstddef>
#include <vector>

#include "geom.h"

namespace gk {

// ---------------------------------------------------------------- boxes
inline Box boxUnion(Box a, const Box& b) {
  if (!b.empty()) {
    a.add(b.min);
    a.add(b.max);
  }
  return a;
}
inline V3 boxCenter(const Box& b) { return (b.min + b.max) * 0.5; }
inline double boxDiagonal(const Box& b) { return b.empty() ? 0.0 : norm(b.size()); }
inline double boxVolume(const Box& b) {
  if (b.empty()) return 0.0;
  V3 s = b.size();
  return s.x * s.y * s.z;
}
// The box grown by d on every side (shrunk when d < 0; may become empty).
inline Box boxInflate(Box b, double d) {
  if (b.empty()) return b;
  b.min = b.min - V3(d, d, d);
  b.max = b.max + V3(d, d, d);
  return b;
}

// ---------------------------------------------------------------- transforms
// m moved by d.
Mesh translate(Mesh m, V3 d);
// m scaled about the origin by s (uniform) or by (s.x, s.y, s.z) per axis. A negative determinant
// (an odd number of mirrored axes) reverses every triangle, so outward normals stay outward.
// Throws GeomError for a zero or non-finite factor.
Mesh scale(Mesh m, double s);
Mesh scale(Mesh m, V3 s);
// m with every triangle reversed (inside out).
Mesh flip(Mesh m);
// All parts in one mesh (vertices and triangles concatenated, indices shifted; no welding).
// Throws GeomError if the result would exceed 2^32-1 vertices.
Mesh merge(const std::vector<const Mesh*>& parts);
Mesh merge(const Mesh& a, const Mesh& b);

// ---------------------------------------------------------------- clean-up
struct WeldStats {
  size_t merged = 0;        // vertices merged into another one
  size_t degenerate = 0;    // triangles dropped because two of their corners became the same vertex
  size_t unreferenced = 0;  // vertices dropped because no triangle uses them
};

// Merges coincident vertices, drops triangles with a repeated corner, then drops unreferenced
// vertices (the survivors keep their relative order).
//   tolerance == 0: exact coincidence (bitwise-equal coordinates, +0 == -0), via a hash; O(V).
//   tolerance > 0:  each vertex joins the nearest earlier kept vertex within `tolerance`
//                   (Euclidean), via a grid of cell size `tolerance`.
// Zero-area triangles with three distinct corners are kept: removing them would open the surface
// (analyze() counts them as degenerate). Throws GeomError on an out-of-range index.
Mesh weld(Mesh m, double tolerance = 0.0, WeldStats* stats = nullptr);

// True when every index is < V.size().
bool indicesValid(const Mesh& m);

}  // namespace gk
