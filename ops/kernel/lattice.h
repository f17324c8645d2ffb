// lattice.h: whole-set operations on gk::Lines for building frames (Sa et al., VAST 2012):
// clip to a box, carve out the artefact, erode to a clearance, split by a plane, make prisms.
// Kernels: lattice.cpp (clip, split, transforms), lattice_carve.cpp, lattice_erode.cpp,
// lattice_prism.cpp, lattice_union_volume.cpp, lattice_cells.cpp (tile, gabriel).
#pragma once
#include "geom.h"
#include "scene.h"

#include <utility>
#include <vector>

namespace gk {

// Conventions for every function here:
// - a Seg runs from a to b; pieces cut from it keep that orientation, and radii ra/rb are
//   interpolated linearly along it (0 stays "unset");
// - pieces shorter than the stated tolerance are dropped, so no zero-length piece survives;
// - segments with a non-finite coordinate are dropped;
// - the output order follows the input order.

// --- clip: keeps the parts inside the closed axis-aligned box with corners lo and hi
// (reordered per axis if given the wrong way round). Slab method in double. A ray becomes the
// segment from where it enters the box to where it leaves. Pieces shorter than
// 1e-9 x the box diagonal are dropped; a zero-direction ray is dropped.
Lines clip(const std::vector<Ray>& rays, V3 lo, V3 hi);
Lines clip(const Lines& segs, V3 lo, V3 hi);

// --- carve: removes the parts of each segment that are inside the artefact.
enum class CarveMode {
  // The paper's rule: cast along the segment's whole supporting line (both directions, so the
  // result does not depend on where the segment starts) and remove everything between the
  // first and the last hit; keep start..first and last..end. Works by construction on open,
  // holed and multi-part scans (for several parts, the gaps between them go too). A line
  // that meets the surface only once (through a hole of an open scan) keeps everything;
  // erode() still clears it from the surface.
  Outer,
  // Remove the parts with an odd number of crossings before them along the line, keeping
  // the gaps between the parts of a multi-part scan. When the line meets an odd number of
  // crossings (a hole, or a tangency), each interval is instead classified by
  // Scene::inside() at its midpoint.
  Parity,
};
// minLength: pieces shorter than this are dropped; <= 0 means 1e-6 x the scene diagonal.
// Runs on up to two threads for large sets.
Lines carve(const Lines& segs, const Scene& scene, CarveMode mode = CarveMode::Outer, double minLength = 0);

// --- erode: trims so that no point of any remaining segment is closer than d to the
// surface. A guarantee for the whole segment, not only its cut ends: a segment that passes
// closer than d without crossing is split into the parts that keep their distance.
// Method: the distance f(t) along a segment is 1-Lipschitz, so a point with f > d certifies
// the interval of radius f - d around it; the segment is sphere-traced, and the kept set is
// the union of those certified intervals. Consequently:
//   every kept point has distance >= d (to double rounding), and
//   every point with distance >= d + 2*resolution is kept.
// resolution <= 0 means 5e-3 x d (and at least 1e-9 x the scene diagonal); pieces shorter
// than resolution are dropped. d <= 0 returns the input (minus degenerate segments).
// ownRadius: each segment keeps d plus its own radius instead, ra at a to rb at b (linear, so
// the distance to keep is Lipschitz too and the same certificate holds); struts of different
// thickness then clear the surface by the same d.
Lines erode(const Lines& segs, const Scene& scene, double d, double resolution = 0, bool ownRadius = false);

// --- tile: a unit cell's struts (pairs of points in cell coordinates, [0,1]^3 for a cell that
// fills space) copied into each of the n.x x n.y x n.z cells of size `cell` from lo. A strut
// two cells share (on a common face or edge) is made once. Radii are copied.
Lines tile(const Lines& cellStruts, V3 lo, int nx, int ny, int nz, double cell);

// --- keepLargest: only the connected piece with the most struts (through shared ends and
// crossings, as framePieces in solidify.h), in input order; removedPieces and removedStruts
// count what went. For lattices of bonds, where a fragment cut off near the artefact may still
// touch the box and so pass keepConnected.
Lines keepLargest(const Lines& segs, const Box& box, size_t* removedPieces = nullptr, size_t* removedStruts = nullptr,
                  double maxWork = 0);

// --- gabriel: the Gabriel graph of the points (the Delaunay edges whose diametral ball holds no
// other point), as index pairs i < j. Candidate pairs are the points within `reach` of each
// other (a grid of that size), so edges longer than reach are missed: pass about twice the
// points' spacing.
std::vector<std::pair<uint32_t, uint32_t>> gabriel(const std::vector<V3>& pts, double reach);

// --- split by a plane: returns (below, above), below being the side opposite to the normal.
// A crossing segment is cut at the plane; both cut ends are the same point, projected onto
// the plane. A segment touching the plane at one end goes wholly to the side of its other
// end. A segment lying in the plane (both ends within 1e-12 x scale of it) goes to ABOVE.
// Throws GeomError for a zero or non-finite normal.
std::pair<Lines, Lines> split(const Lines& segs, const Plane& plane);

// --- prism: one closed, outward-oriented, manifold n-sided prism per segment, with
// 2*sides vertices and 4*sides - 4 triangles each. End radii are the segment's ra/rb when
// > 0, else `radius` (the two ends may differ: a frustum). The polygon's frame is built from
// the coordinate axis least aligned with the segment, so any direction works. Prisms of
// different segments overlap; nothing is joined. Zero-length segments are skipped.
// Throws GeomError unless 3 <= sides <= 64, or when an end radius would be <= 0.
Mesh prism(const Lines& segs, double radius, int sides);

// Exact volume of one prism (a frustum with regular n-gon ends) as built by prism().
double prismVolume(const Seg& s, double radius, int sides);

// --- unionVolume: the enclosed volume of the UNION of the prisms that prism() builds.
// Method: union = sum of the exact prism volumes - overlap. The overlap (sum of per-ray
// lengths minus the length of their union) is integrated by casting parallel rays on a
// square grid with the given spacing, in a fixed generic direction (no strut is parallel to
// it); each prism meets a ray in one interval, computed analytically from its face planes.
// Rays through a single prism contribute nothing, so error comes only from where prisms
// overlap. The same sum over every other row and column (spacing 2h) gives a second estimate;
// their difference is reported as an error estimate.
struct UnionVolumeInfo {
  double volume = 0;         // the estimate of the union's volume
  double sumVolume = 0;      // exact sum of the individual prism volumes
  double overlap = 0;        // sumVolume - volume
  double spacing = 0;        // ray spacing actually used
  double errorEstimate = 0;  // |overlap(h) - overlap(2h)|, a practical error bar on volume
  size_t rays = 0;           // rays with at least one prism interval
  size_t prisms = 0;         // non-degenerate prisms counted
  double work = 0;           // ray-prism intervals, about: footprint area / spacing^2
};
// spacing <= 0 means auto: the smallest end radius / 8, coarsened if needed so that the
// ray-prism work stays under ~1e7 interval computations, ~0.3 s on one core (the value used
// is reported). Multi-threaded (see setLatticeThreads). Throws like prism().
// With `below`, the volume of the union's part on the side of that plane opposite its normal (the
// prisms cut by the plane, as clipBelow cuts their mesh): the crossing prisms' exact volumes are
// those of their clipped meshes, and the plane bounds every ray interval.
UnionVolumeInfo unionVolume(const Lines& segs, double radius, int sides, double spacing = 0,
                            const Plane* below = nullptr);

// --- minSurfaceDistance: the smallest distance from part's surface to the scene's, sampled at
// part's vertices, edge midpoints and face centres (each sample exact in double, so the result
// does not depend on the thread count). +inf when part or the scene is empty. Multi-threaded.
double minSurfaceDistance(const Mesh& part, const Scene& scene);

// --- threads: carve, erode, minSurfaceDistance and unionVolume use up to this many threads (0, the default,
// means std::thread::hardware_concurrency(), at most 8). Results do not depend on it.
void setLatticeThreads(unsigned n);

// --- helpers
Box bounds(const Lines& segs);  // of the end points (radii not included)
double totalLength(const Lines& segs);
Lines translate(const Lines& segs, V3 offset);
// Scales about `center`; radii scale by |s|.
Lines scale(const Lines& segs, double s, V3 center = {0, 0, 0});
// Non-uniform scale about the origin; radii scale by the geometric mean cbrt(|sx sy sz|).
Lines scale(const Lines& segs, V3 s);

}  // namespace gk
