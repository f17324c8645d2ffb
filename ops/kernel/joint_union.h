// joint_union.h: the union of a few convex pieces (a cluster of strut joints) as one closed,
// oriented 2-manifold, opened at given cut discs where sleeves continue it. solidify uses it
// where node hulls cannot serve: nodes joined by struts too short for two rings.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geom.h"

namespace gk {

// A convex polytope: the points with n . p <= w for every plane (nx, ny, nz, w), n unit; box
// holds it.
struct ConvexPiece {
  std::vector<std::array<double, 4>> planes;
  Box box;
};

// A cut: the plane through c with unit normal d (pointing out of the cluster, along the strut
// whose sleeve continues the surface), and the cylinder of radius R about the axis through c
// along d from that plane to len beyond it. The cylinder is taken out of the union (its face on
// the plane, the strut's cross-section there, is exact) and that face is then removed, which
// leaves the cut's loop on the plane.
struct UnionCut {
  V3 c, d;
  double R, len;
};

struct UnionResult {
  std::vector<std::vector<uint32_t>> loops;  // per cut: its boundary loop (vertex indices into
                                             // the output mesh), in boundary half-edge order
  size_t cells = 0;                          // grid points evaluated
};

// Meshes the union of pieces less the cuts' cylinders on a grid of step h: the surface between
// the grid's inside and outside points on the grid's tetrahedra (six a cube, along its main
// diagonal), a closed 2-manifold without self-intersections, oriented outward. Each vertex lies
// on its grid edge where the edge leaves that solid (each piece meets the edge in one interval,
// each cylinder in one), so on its exact surface. Then each cut's face is removed: the
// triangles whose corners all lie on that cut's cylinder. Appends to out and returns true when
// every cut leaves exactly one simple boundary loop made of its own vertices; returns false (out
// unchanged) otherwise, or when the grid would evaluate more than maxCells points. The grid is walked in blocks of 16
// cubes a side, only those some piece's box reaches, so its cost follows the pieces, not
// their box.
bool unionOfPieces(const std::vector<ConvexPiece>& pieces, const std::vector<UnionCut>& cuts, double h, double maxCells,
                   Mesh& out, UnionResult& res);

// min over pieces of max over planes (n . p - w) at p: the signed distance to the union of the
// pieces (exact inside, a lower bound outside), without the cuts.
double unionField(const std::vector<ConvexPiece>& pieces, V3 p);

// Triangulates the plane polygon between outer (counter-clockwise) and the hole (clockwise,
// inside it) with n + m counter-clockwise triangles over their corners (outer's numbered first,
// then the hole's); false where it finds no such triangulation.
bool triangulateAnnulus(const std::vector<std::array<double, 2>>& outer, const std::vector<std::array<double, 2>>& hole,
                        std::vector<std::array<uint32_t, 3>>& tris);

}  // namespace gk
