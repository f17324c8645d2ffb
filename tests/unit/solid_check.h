// solid_check.h: checks of a solid mesh for the solidify property tests, independent of the
// kernel's own mesh checks: closed, 2-manifold (edges and vertex fans), oriented, shells,
// self-intersections by exact predicates (exact.h), distance of the surface from strut axes,
// strut axis points inside (winding number), and an outside union volume (Manifold, through
// tests/node/union_oracle.mjs).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "geom.h"
#include "solidify.h"

namespace solidcheck {

struct Topology {
  size_t badTriangles = 0;   // an index out of range or repeated in one triangle
  size_t boundaryEdges = 0;  // undirected edges used by one triangle
  size_t overusedEdges = 0;  // undirected edges used by more than two triangles
  size_t sameWayEdges = 0;   // edges used twice in the same direction (inconsistent orientation)
  size_t fanVertices = 0;    // vertices whose triangles form more than one fan (or an open one)
  size_t shells = 0;         // edge-connected components of triangles
  size_t inwardShells = 0;   // shells with signed volume <= 0
  double volume = 0;         // signed volume of the whole mesh
  bool closed() const { return boundaryEdges == 0 && badTriangles == 0; }
  bool manifold() const { return badTriangles == 0 && overusedEdges == 0 && fanVertices == 0; }
  bool oriented() const { return sameWayEdges == 0 && inwardShells == 0; }
};
Topology topology(const gk::Mesh& m);

struct Intersections {
  size_t degenerate = 0;          // triangles whose corners are exactly collinear (skipped below)
  size_t pairs = 0;               // triangle pairs that intersect beyond what they share by index
  size_t tested = 0;              // pairs whose boxes overlap (tested exactly)
  long firstA = -1, firstB = -1;  // the first intersecting pair found
};
// Exact: two triangles may meet only in the vertex or edge they share by index; any other
// contact (crossing, touching, a vertex of one on the other, coincident corners under two
// indices, coplanar overlap, a fold over a shared edge) is an intersection.
Intersections selfIntersections(const gk::Mesh& m);

// Triangles T1, T2 (corner positions and indices) intersect beyond their shared indices (exact).
bool trianglesClash(const gk::V3* p, const uint32_t* ip, const gk::V3* q, const uint32_t* iq);

// The worst ratio, over the points probed, of the distance to the nearest strut axis over the
// strut radius there (the radius interpolated at the nearest axis point): 1 on a strut's corner.
struct Reach {
  double vertexWorst = 0;  // over the vertices
  double sampleWorst = 0;  // over points inside the triangles (a barycentric grid a triangle,
                           // samples at most half the thinnest radius apart) and the vertices
  gk::V3 where;            // the worst sample point
  size_t unbounded = 0;    // points beyond r(1 + tol) of every axis and outside every node bound
  gk::V3 unboundedAt;      // the first of them
};
// bounds (optional): solidify's node bounds, each point beyond r(1 + tol) must lie in one of them
// (its clearance guarantee, solidify.h).
Reach surfaceReach(const gk::Mesh& m, const gk::Lines& struts, const std::vector<gk::NodeBound>* bounds = nullptr,
                   double tol = 0);

// Generalized winding number of the closed mesh about p (1 inside, 0 outside; reliable when p
// is not within ~1e-9 of the surface).
double winding(const gk::Mesh& m, const gk::V3& p);

// p lies on a triangle of m: within tol of it, or with tol = 0 exactly (exact predicates).
bool onSurface(const gk::Mesh& m, const gk::V3& p, double tol);

// Axis sample points (4 inside each strut of positive length, and every end shared by two or
// more struts) outside the closed solid: winding number below 0.5 and not on the surface
// within 1e-9 (1 + |p|) (two struts leaving an end the same way end on a cap through it).
size_t axisPointsOutside(const gk::Mesh& m, const gk::Lines& struts, gk::V3* first = nullptr);

// The checks' controls, for a run to prove its checks before their verdicts count: a closed
// cube (and open, and with a face flipped), winding numbers about it, triangles crossing or
// missing by one ulp, touching at a corner under two indices or sharing it. Returns what
// failed, empty when all pass.
std::string selfTest();

// The corners of the strut's shape: its regular n-gons at both ends (radius ra at a, rb at b),
// in the frame solidify uses (gk::perpendicularFrame of the axis), 2n points; none when a == b.
std::vector<gk::V3> strutCorners(const gk::Seg& s, int sides);

// Volume of the union of the graph's strut shapes (each the convex hull of strutCorners) by
// parallel rays in a generic direction on a square grid of pitch h (mm): each shape gives an
// exact chord per ray, the chords are merged, and the merged length times h^2 summed (the
// midpoint rule). Its error against Manifold is measured in the sweep (see
// test_solidify_props.cpp).
double rayUnionVolume(const gk::Lines& struts, int sides, double h);

// Union volumes of graphs of struts (each strut the convex hull of strutCorners) by Manifold in
// one node process (tests/node/union_oracle.mjs). Also runs the oracle's controls. Returns
// false with why set when node or manifold-3d is missing or the oracle failed (a control
// included).
struct UnionAnswer {
  std::vector<double> volumes;  // per graph
  std::string controls;         // the controls' report line
};
bool unionVolumes(const std::vector<gk::Lines>& graphs, int sides, UnionAnswer& out, std::string& why);

}  // namespace solidcheck
