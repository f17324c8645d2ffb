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

// A cut disc: the plane through c with unit normal d (pointing out of the cluster, along the
// strut whose sleeve continues the surface), radius R about the axis through c along d. The
// surface beyond the plane within R of the axis is removed.
struct UnionCut {
  V3 c, d;
  double R;
};

struct UnionResult {
  std::vector<std::vector<uint32_t>> loops;  // per cut: its boundary loop (vertex indices into
                                             // the output mesh), in boundary half-edge order
  size_t cells = 0;                          // grid points evaluated
};

// Meshes the union of pieces on a grid of step h: the zero set of the piecewise-linear
// interpolant of f = min over pieces of max over planes (n . p - w) on the grid's tetrahedra
// (six a cube, along its main diagonal), no grid value being exactly 0, so the surface is a
// closed 2-manifold without self-intersections, oriented outward. Each vertex lies on its grid
// edge where f itself is 0 (found by regula falsi on f, piecewise linear along the edge), so on
// the surface of the exact union. Then the mesh is cut open at every cut (triangles crossing the
// plane are split there). Appends to out and returns true when every cut leaves exactly one
// simple boundary loop made of its own vertices; returns false (out unchanged) otherwise, or
// when the grid would evaluate more than maxCells points. The grid is walked in blocks of 16
// cubes a side, only those some piece's box reaches, so its cost follows the pieces, not
// their box.
bool unionOfPieces(const std::vector<ConvexPiece>& pieces, const std::vector<UnionCut>& cuts, double h, double maxCells,
                   Mesh& out, UnionResult& res);

// f above at p (the signed distance, exact inside and a lower bound outside the union).
double unionField(const std::vector<ConvexPiece>& pieces, V3 p);

}  // namespace gk
