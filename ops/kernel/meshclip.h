// meshclip.h: a closed triangle mesh cut by a plane, the cut capped, and the part of a mesh past
// a plane measured (how far it reaches, how much volume lies there).
#pragma once
#include <cstddef>

#include "geom.h"

namespace gk {

struct ClipStats {
  size_t kept = 0;      // input triangles kept whole
  size_t cut = 0;       // input triangles cut by the plane
  size_t dropped = 0;   // input triangles on the far side or lying in the plane
  size_t snapped = 0;   // vertices within the tolerance moved onto the plane
  size_t capLoops = 0;  // boundary loops of the cut, in the plane
  size_t capHoles = 0;  // of those, holes inside another loop
  size_t capTriangles = 0;
  size_t capDropped = 0;    // loops left unfilled (zero area, or a hole in no outer loop)
  size_t capForced = 0;     // ears cut without a clean test (see FillStats::forced)
  size_t capTests = 0;      // the fill's work (see FillStats::tests)
  size_t openEdges = 0;     // cut edges that chained into no loop (an open or non-manifold input)
  bool unchanged = false;   // nothing lay past the tolerance: the input is returned as it is
  size_t keptPast = 0;      // with keep: vertices past the plane kept, within a kept strut
  bool keepFailed = false;  // with keep: the surface left a kept strut past the plane (a piece of another
                            // strut met it there), so the mesh was cut at the plane as without keep
};

// The part of m on the side of the plane opposite its normal (h(p) = (p - point).n <= 0), closed
// by caps in the plane. m should be closed, outward-oriented and 2-manifold; then so is the
// result (one shell per piece the cut leaves; an empty mesh when nothing is below), a subset of
// m's solid. Vertices within tol of the plane are moved onto it (tol <= 0: 1e-9 x m's bounding
// box diagonal), cut edges get one new vertex each, shared by both sides, and every vertex ends
// on the kept side: h <= 0, exactly 0 on the plane when the normal is a coordinate axis. Each
// connected shell of m is capped on its own, so overlapping shells (the paper's prisms) stay
// separate closed shells. Faces lying in the plane are replaced by the cap. When no vertex lies
// more than tol past the plane, m is returned unchanged. Throws GeomError for a zero normal.
// With keep, what lies past the plane within 0.15 mm past the radius of a keep segment's centre
// line (a strut an "across" feeler put there, see feelers) is kept and not cut: the strut's tube
// runs through the plane uncut, the rest is capped as without it. Where the mesh leaves that zone
// past the plane (another strut's surface in it), nothing is kept (stats->keepFailed).
Mesh clipBelow(const Mesh& m, const Plane& plane, double tol = 0, ClipStats* stats = nullptr,
               const Lines* keep = nullptr);

struct PastPlane {
  double distance = 0;  // the largest h over the vertices, 0 when none is past the plane
  double volume = 0;    // volume of m's solid where h > 0 (exact for a closed, outward mesh; for
                        // overlapping shells, their sum)
  size_t vertices = 0;  // vertices with h > 0
};

// How far m reaches past the plane, to the side its normal points to. The volume is the sum,
// over the triangles clipped to h >= 0, of the signed tetrahedra with their apex on the plane:
// the cap a cut would add lies in the plane and adds nothing. O(F).
PastPlane pastPlane(const Mesh& m, const Plane& plane);

}  // namespace gk
