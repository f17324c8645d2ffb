// solidify.h: a frame's segments as one watertight, 2-manifold solid per connected piece (struts
// joined at node hulls, dangling ends capped), and the removal of pieces cut loose from a frame.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geom.h"

namespace gk {

// How solidify joins struts at their nodes (see solidify).
enum class SolidifyJoints {
  exact,  // the exact union of the pieces meeting at each node (or cluster), sleeves between
  hull,   // the convex hull of the struts' rings at each node (fills the crotches between struts)
};

struct SolidifyOptions {
  double radius = 0;                             // strut radius (mm) wherever a segment's ra/rb is 0 (unset)
  int sides = 8;                                 // sides of each strut's polygon, 3..64
  double nodeTolerance = 0;                      // points closer than this are one node; <= 0: 1e-6 x the diagonal
  const Plane* flushPlane = nullptr;             // ends on this plane (within nodeTolerance) end flat on it
  double minFlushAngle = 15;                     // degrees: a strut closer than this to the plane is not cut flat
  double ringMargin = 0.02;                      // gap kept between neighbouring rings at a node, x the radius
  bool hullClusters = true;                      // nodes joined across short struts are one hull, as before,
                                                 // while the cluster holds at most 8 junctions; false: always
                                                 // the union of the cluster's pieces (see solidify)
  bool exactUnion = false;                       // the whole graph as the exact union of its segments' frustums
                                                 // (solidify_exact.h; small graphs, ~2 ms for 5 struts): no nodes,
                                                 // no bounds needed; flushPlane, nodeTolerance, maxWork unused
  double maxWork = 0;                            // > 0: stop with WorkLimitError once SolidifyStats::work passes
                                                 // it (polled while working, for --max-steps)
  SolidifyJoints joints = SolidifyJoints::hull;  // exact: each node (or cluster) the exact union of
                                                 // its pieces (solidify_joints.cpp); hullClusters
                                                 // and the hull counters are the hull path's
};

// A ball that holds one piece of the solid that is not a sleeve or a cap: a node hull (of one
// node, or of several nodes merged across short struts or joined dangling ends).
struct NodeBound {
  V3 c;          // centre: the node, or for a merged hull the centre of its vertices' box
  double R = 0;  // radius: the hull's farthest vertex from c, enlarged by a relative 1e-9
};

struct SolidifyStats {
  size_t nodes = 0;                   // junctions: nodes where two or more struts meet
  size_t ends = 0;                    // dangling ends (one strut), each capped
  size_t flushEnds = 0;               // dangling ends cut flat on the flush plane (counted in ends too)
  size_t flushNodes = 0;              // junctions on the flush plane whose hull ends flat on it
  size_t struts = 0;                  // node-to-node pieces, after splitting at crossings
  size_t crossings = 0;               // nodes made by splitting segments where they cross or touch
  size_t mergedNodes = 0;             // nodes (junctions and ends) hulled together with a neighbour
                                      // because the strut between them was too short for two rings
  size_t fallbackNodes = 0;           // hulls that could not join every strut cleanly: those struts
                                      // are closed by their own cap there (closed, but overlapping)
  size_t joinedEnds = 0;              // dangling ends that touched another strut near one of its nodes,
                                      // hulled together with that node (see solidify)
  size_t detachedStruts = 0;          // struts too short for rings between two clusters too big to
                                      // merge (over 8 junctions together): each is its own closed
                                      // prism, overlapping the hulls at its ends (closed, overlapping)
  size_t clashes = 0;                 // dangling ends touching a strut far from its nodes: left as they
                                      // are, so those shells overlap there
  size_t pieces = 0;                  // connected pieces of the frame = closed shells in the mesh (plus
                                      // one shell per detached strut)
  size_t unionClusters = 0;           // clusters of several nodes joined by the union of their pieces
                                      // (node hulls, struts), meshed on a grid (joint_union.h)
  size_t unionTriangles = 0;          // triangles of those unions
  size_t exactContacts = 0;           // exactUnion: edges and vertices where frustums only touch
                                      // (non-manifold; reported, not repaired)
  size_t jointUnions = 0;             // exact joints: unions of a node's (or cluster's) pieces made
  size_t jointCacheHits = 0;          // of those, served by the cache (an identical node seen before)
  size_t hulls = 0;                   // convex hulls computed
  size_t hullsReused = 0;             // node hulls copied from an identical node (same strut layout)
  double work = 0;                    // inner steps in node offsets and hulls, ~ns each (for --max-steps)
  double tolerance = 0;               // node tolerance used
  std::vector<NodeBound> nodeBounds;  // one per emitted node hull (see solidify's guarantee)
};

// Solidifies a frame.
//   segs   the frame's segments; each end's radius is ra/rb when > 0, else opt.radius. Radii
//          vary linearly along a segment (a frustum when they differ).
//   opt    see SolidifyOptions
//   stats  optional counters (see SolidifyStats)
// Returns one closed, outward-oriented, 2-manifold shell per connected piece of the frame (all
// in one mesh), with no intersecting triangles where the frame's struts only meet at nodes.
// Method:
//   - nodes are shared ends and crossings within the tolerance (buildLatticeGraph); segments
//     are split there into struts;
//   - at each junction every strut gets a ring (its regular polygon, in a frame shared by both
//     ends so the sleeve is straight), placed along the strut far enough from the node that
//     every other ring, and every strut's polygon at the node, lies strictly behind the ring's
//     plane by a margin (a per-ring offset found by iterating exact bounds on circles; for two
//     struts at angle t about r / tan(t/2)). The node is the exact convex hull of the rings and
//     of the struts' polygons at the node (so it contains every strut up to its ring); each
//     ring is then a face of it, which is removed, and the strut's sleeve (2n triangles) is
//     stitched to the two rings, sharing their vertices;
//   - a dangling end is capped flat;
//   - a strut too short for the rings at its two ends joins its nodes into a cluster (and a
//     dangling end that comes closer to another strut's axis than the sum of their radii joins
//     that strut's nearer node). While a cluster holds at most 8 junctions (opt.hullClusters)
//     it is one hull, as before. A cluster that would pass that is the union of its pieces (node
//     fillers, its struts whole, its outgoing struts to their rings), meshed by joint_union.h
//     on a grid of radius/4 (then /8, /12) with its vertices on the exact union, cut open at
//     each ring, where the sleeve is lofted onto the cut's loop; a union's rings clear only the
//     pieces that reach past them, so a cluster grows only through short struts and pieces
//     that overlap its struts. A cluster whose rings do not settle (struts overlapping along
//     their length) is one hull, up to 8 junctions, past which a too-short strut is its own
//     closed prism (detachedStruts); a union that no grid cuts cleanly is one hull too
//     (fallbackNodes);
//   - with opt.flushPlane, strut ends whose polygon crosses the plane (ends cut by split, and
//     junctions on the plane) use the strut clipped to the frame's side of the plane (its
//     section in the plane where it crosses, never past the strut's own extent): the node, or
//     the dangling end, ends flat on the plane, so split halves sit flush. Struts closer than
//     opt.minFlushAngle to the plane are not clipped (they cross it as they are).
// Every vertex lies on the boundary of some strut's prism, within the strut's extent (up to
// the hulls' snapping, ~1e-7 of a node's size), so the solid never reaches farther from the
// axes than the prisms do; a union's triangles lie on chords of its surface.
// Clearance guarantee (stats->nodeBounds): every point of the output solid (surface and
// inside) either lies within radius of a point of the input centre lines (sleeves, caps, flat
// ends: the radius at that point, ra..rb interpolated, within the hulls' snapping) or lies
// inside one of the balls B(c, R) in stats->nodeBounds, one per node hull emitted (single
// nodes, merged and joined clusters, fallback nodes; a flat hull is not emitted, so it has
// none) and one per convex piece of a union (about the piece's box centre, half its diagonal
// plus the grid cube's: every vertex lies on a piece and every triangle, like the solid's part
// of every grid tetrahedron, within one cube; a union's cut loops lie on their rings' planes
// inside the struts' polygons, joined to the sleeves' rings by flat collars within them). A hull is convex, so its
// ball is the one about c through its farthest vertex. So the solid keeps a clearance d from a
// surface when the centre lines do (distance >= radius + d) and every ball does (distance from
// c >= R + d). Throws GeomError unless 3 <= sides <= 64, or when an end radius would be <= 0,
// or when a union cluster past one hull's size cannot be meshed (no grid within its limit
// gives one clean loop at each ring).
Mesh solidify(const Lines& segs, const SolidifyOptions& opt, SolidifyStats* stats = nullptr);

// One connected piece of a frame (connected through shared ends and crossings).
struct PieceInfo {
  size_t segments = 0;      // input segments in it
  size_t struts = 0;        // node-to-node struts in it
  Box bounds;               // of its nodes
  bool touchesBox = false;  // a segment end lies within tol of a face of the box
};

// The connected pieces of segs.
//   box              the frame's bounding box (the box the lattice was clipped to)
//   tol              node tolerance, as for buildLatticeGraph (<= 0: automatic)
//   pieceOfSegment   optional: per input segment, its piece index (0xFFFFFFFF for dropped
//                    degenerate segments)
//   maxWork          > 0: WorkLimitError past that many pair tests (as buildLatticeGraph)
std::vector<PieceInfo> framePieces(const Lines& segs, const Box& box, double tol,
                                   std::vector<uint32_t>* pieceOfSegment = nullptr, double maxWork = 0);

// segs without the pieces that do not touch the box boundary (loose pieces that would fall out
// of a print), in input order; degenerate segments are dropped too. removedPieces and
// removedStruts (optional) count what was dropped. Pieces are connected through shared ends and
// crossings only (not through the near contacts that solidify joins), so run this first.
Lines keepConnected(const Lines& segs, const Box& box, double tol, size_t* removedPieces = nullptr,
                    size_t* removedStruts = nullptr, double maxWork = 0);

}  // namespace gk
