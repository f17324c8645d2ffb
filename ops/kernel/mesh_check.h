// mesh_check.h: topological and metric invariants of a triangle mesh, for reports, warnings and tests.
#pragma once
#include "geom.h"

namespace gk {

struct MeshStats {
  size_t vertices = 0, triangles = 0;
  size_t boundary_edges = 0;        // edges used by exactly one triangle
  size_t nonmanifold_edges = 0;     // edges used by three or more triangles
  size_t nonmanifold_vertices = 0;  // vertices whose triangle fan is not a single disc/half-disc
  size_t components = 0;            // connected by shared edges
  size_t degenerate = 0;            // zero-area triangles or repeated indices
  bool oriented = true;             // every interior edge is used once in each direction
  double volume = 0;                // signed enclosed volume (meaningful when closed)
  double area = 0;
  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
  bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
};

// Computes all of MeshStats in O(F log F).
MeshStats analyze(const Mesh& m);

// Signed volume (divergence theorem); positive for a closed outward-oriented mesh.
double signedVolume(const Mesh& m);

}  // namespace gk
