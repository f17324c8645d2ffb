// hull3.h: exact 3D convex hull (quickhull) of a small set of integer points, with exact
// orientation tests in 128-bit integers; solidify() builds its node hulls with it.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gk {

// A point on the integer grid. Every coordinate must satisfy |c| <= kHullCoordMax, so that
// face normals fit in 64 bits and plane tests in 128 bits: all predicates are then exact.
struct IP3 {
  int64_t x, y, z;
};
inline constexpr int64_t kHullCoordMax = int64_t(1) << 25;

// Scratch memory for convexHull, reused between calls so that hulling many small point sets
// does not allocate. One workspace per thread.
struct HullWorkspace {
  struct Face {
    uint32_t v[3];   // corners, counter-clockwise seen from outside
    uint32_t nb[3];  // nb[k]: the face across edge v[k] -> v[(k+1)%3]
    int64_t n[3];    // (v1 - v0) x (v2 - v0), outward
    __int128 off;    // n . v0
    uint32_t head;   // first point of the conflict list (kNone: empty)
    bool alive;
  };
  std::vector<Face> faces;
  std::vector<uint32_t> next;       // conflict list links, per point
  std::vector<uint32_t> startFace;  // per point: new face whose horizon edge starts there
  std::vector<uint32_t> stack, visible, horizon, orphans, freeFaces;
  std::vector<uint32_t> mark;  // per face: stamp of the last visibility search
  uint32_t stamp = 0;
};

// The convex hull of pts[0..n), as triangles of indices into pts, counter-clockwise seen from
// outside (outward normals). Exact for any input within the coordinate bound:
//   - points inside the hull, or on its boundary but not corners (on an edge or inside a
//     flat face), are not referenced;
//   - a flat face with more than three corners comes out as some triangulation of it;
//   - duplicate points are used once.
// Returns false (tris empty) when the points do not span 3D (fewer than 4 distinct points,
// or all coplanar). Throws nothing; O(n log n) expected.
bool convexHull(const IP3* pts, size_t n, HullWorkspace& ws, std::vector<std::array<uint32_t, 3>>& tris);

}  // namespace gk
