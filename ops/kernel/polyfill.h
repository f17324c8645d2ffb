// polyfill.h: triangulation of plane polygons with holes (the caps of a mesh cut by a plane), by
// ear clipping on a grid index, holes bridged to their outer loop first.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gk {

struct P2 {
  double x = 0, y = 0;
};

struct FillStats {
  size_t outers = 0;  // loops with positive area (outer boundaries)
  size_t holes = 0;   // loops with negative area, each bridged into its outer loop
  size_t triangles = 0;
  size_t dropped = 0;  // loops left unfilled: zero area, or a hole inside no outer loop
  size_t forced = 0;   // ears cut without a clean test (no clean ear was left): the fill may
                       // overlap itself there
  size_t tests = 0;    // edges and points looked at by bridge searches and ear tests (the
                       // work: about proportional to the vertices when the grid does its job)
};

// Triangulates the region bounded by loops (indices into pts). Outer loops run counter-clockwise
// (positive area), holes clockwise; a hole belongs to the smallest outer loop that holds it, so
// islands inside holes work. Loops may touch at vertices (the same index, or the same point), but
// must not cross. Every loop vertex is used and every loop edge is an edge of exactly one
// triangle, so the fill stitches to the loops' surroundings without T-junctions (where loops touch
// through different indices of one point, a triangle's corner there may take either). Triangles are
// counter-clockwise, appended to tris. Near-linear in the vertices: bridges and ear tests look
// only at a grid cell neighbourhood.
void fillPolygons(const std::vector<P2>& pts, const std::vector<std::vector<uint32_t>>& loops,
                  std::vector<std::array<uint32_t, 3>>& tris, FillStats* stats = nullptr);

// Twice the signed area of a loop (positive counter-clockwise).
double loopArea2(const std::vector<P2>& pts, const std::vector<uint32_t>& loop);

}  // namespace gk
