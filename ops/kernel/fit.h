// fit.h: what makes a frame fit the artefact and open around it (DESIGN section 6): the
// artefact taken as a solid (holes capped), demoulding (struts that would block lifting the
// artefact out are removed), the support a frame gives near the artefact, and the choice of
// the parting plane. Kernels: holes.cpp, shadow.cpp, pull_test.cpp, clearance.cpp, parting.cpp.
#pragma once
#include "geom.h"
#include "scene.h"

#include <functional>
#include <vector>

namespace gk {

// --- the artefact as a solid
// The rule: the artefact is the solid bounded by its surface with every hole capped. Each
// boundary loop (an edge used by one triangle, after welding) is closed by a fan of triangles
// from the loop's centroid. A bust's open base becomes a flat-ish lid, a scanner's small holes
// are plugged, and a line can no longer slip through a hole into a hollow. Carving (first to
// last hit) and demoulding then see a closed surface. The caps are used for fitting only;
// what the frame is measured against and shown with is still the scan.
// The rule is ambiguous when the caps are large against the scan (a single range scan, a
// shell with a wide mouth): then the cap decides what is "inside". capHoles reports the
// figures so the caller can warn.
struct HoleInfo {
  size_t loops = 0;          // boundary loops capped
  size_t boundaryEdges = 0;  // edges used by one triangle
  size_t capTriangles = 0;
  size_t cracks = 0;       // loops enclosing next to no area (seams), left uncapped
  size_t openChains = 0;   // boundary walks that did not close (left uncapped)
  double surfaceArea = 0;  // of the scan
  double capArea = 0;      // of all caps
  double largestCapArea = 0;
  double capFlatness = 0;  // largest distance of a loop vertex from its cap's best plane, mm
  // caps are "large" when capArea > 0.25 x surfaceArea: the solid is then a guess
  bool ambiguous() const { return capArea > 0.25 * surfaceArea; }
};
Mesh capHoles(const Mesh& mesh, HoleInfo* info = nullptr);
// The same into out, which is left alone (no copy of the mesh) when nothing is capped: then
// it returns false and the mesh itself is the solid.
bool capHolesInto(const Mesh& mesh, Mesh& out, HoleInfo* info = nullptr);

// --- shadows: the artefact seen along a direction
// For the unit direction w, a grid over the plane perpendicular to w (coordinates u, v) holds,
// per cell, the largest a.w over the surface points a that project into it, then dilated by a
// disk. blocked(p) is then a conservative test for: "some surface point lies within `radius`
// of the half-line from p along w". Precisely, with reach = radius + cell/2, blocked(p) is true
// whenever there is a surface point a with |uv(a) - uv(p)| < reach and (a - p).w > -reach; it
// may also be true somewhat beyond that (by up to about 1.5 cells), never less. The extra
// half cell lets one test stand for every point within half a cell of p.
class Shadow {
 public:
  // cell <= 0 chooses radius / 8 or 1/1500 of the extent, whichever is larger (and coarsens
  // it so the grid stays under about 16 M cells). With
  // `opposite`, that shadow is made too, for -dir on the same grid, from the same raster pass.
  Shadow(const Mesh& mesh, V3 dir, double radius, double cell = 0, Shadow* opposite = nullptr);
  Shadow() = default;
  bool blocked(V3 p) const;
  double cell() const { return cell_; }
  size_t cells() const { return top_.size(); }  // the grid, 4 bytes a cell
  V3 dir() const { return w_; }

 private:
  V3 u_, v_, w_;
  double u0_ = 0, v0_ = 0, cell_ = 1, reach_ = 0;
  int nu_ = 0, nv_ = 0;
  std::vector<float> top_;  // dilated max of a.w per cell, -inf where nothing is near
};

// --- demould: removes the parts of the segments from which the half-line along `dir` comes
// within d of the artefact, i.e. the parts the artefact, moving along -dir, would sweep through
// within d. For the base (the artefact lifts out along +n) pass dir = -n: what has the
// artefact below it goes. For the summit (lifted off along +n) pass dir = +n.
// Guarantee: every kept point p has no surface point a with |uv(a) - uv(p)| < d and
// (a - p).dir > -d: the half-line from p along dir, thickened to a cylinder of radius d (and
// reaching d behind p), is clear of the artefact. Segments are sampled at the shadow's cell
// size, each sample certifying the half-cell around it.
struct DemouldStats {
  size_t segments = 0;       // in
  size_t trimmed = 0;        // segments that lost some part
  size_t removed = 0;        // segments that lost everything
  double lengthRemoved = 0;  // mm of centre line
};
Lines demould(const Lines& segs, const Shadow& shadow, DemouldStats* stats = nullptr);
Lines demould(const Lines& segs, const Mesh& mesh, V3 dir, double d, DemouldStats* stats = nullptr);

// --- removable: casts a ray from every vertex of `artefact` along `dir` against `part`; returns
// how many hit it (0 means the part does not stand in the way of that motion). Exact in double;
// a ray through a triangle's edge or vertex counts as blocked, an edge-on triangle blocks
// nothing (its neighbours do).
// work, when given, gets the number of grid cells and vertex tests visited (for --max-steps).
size_t blockedVertices(const Mesh& part, const Mesh& artefact, V3 dir, double* work = nullptr);

// --- support: the length of centre line within distance `reach` of the artefact's surface.
// Pieces no longer than `piece` are classified by their midpoint (piece <= 0: reach / 8).
double supportLength(const Lines& segs, const Scene& scene, double reach, double piece = 0);

// --- node balls: solidify reports, for each node hull, a ball B(c, R) that holds it (as a
// zero-length segment at c with radius R). A hull keeps `clearance` from the artefact when its
// ball does: distance(c) >= R + clearance.
// failingBalls: the balls that do not.
Lines failingBalls(const Lines& balls, const Scene& scene, double clearance);
// cutBalls: removes the parts of the segments within R + extra of each ball's centre, so the
// node they met at is gone and their ends are capped apart (extra keeps the caps from touching).
Lines cutBalls(const Lines& segs, const Lines& balls, double extra, double* work = nullptr);  // work: ball tests made

// --- certified clearance of a solid: a lower bound on the distance from every point of the
// part's surface to the scene, by the distance's Lipschitz bound: for a triangle with centroid
// m and circumradius-like reach R_t (farthest vertex from m), every point x of it has
// distance(x) >= distance(m) - R_t. Triangles that do not clear `clearance` this way are split in
// four, down to `depth` levels, or until a centroid itself is too near. Also the smallest distance seen at any sample
// (an upper bound on the true minimum, and within the leaves' R_t of it).
struct ClearanceCert {
  double lowerBound = INFINITY;  // min over leaves of distance(m) - R_t: <= the true minimum
  double measured = INFINITY;    // min distance at any centroid or vertex sampled: >= the true minimum
  bool certified = false;        // lowerBound >= clearance
  std::vector<V3> failing;       // centroids of leaves that could not be certified
  size_t queries = 0;
};
ClearanceCert certifyClearance(const Mesh& part, const Scene& scene, double clearance, int depth = 16);
// The balls that hold at least one of the points.
Lines ballsHolding(const Lines& balls, const std::vector<V3>& points);

// --- the parting plane
// Candidates: planes normal to each box axis (mask bit k for axis k), at fractions 0.05, 0.06,
// ..., 0.95 of the artefact's extent [lo, hi] along it. The support of a candidate is
// estimated on the eroded lines before splitting: the centre line within `reach` of the
// artefact that demoulding would keep (below the plane: nothing of the artefact below it
// along -n, within d; above: nothing above along +n). Loose pieces are not taken into account
// here; the caller evaluates the best candidates fully.
struct PartingCandidate {
  int axis = 2;
  double at = 0.5;  // fraction of the artefact's extent
  Plane plane;
  double support = 0;  // estimated, mm of centre line
};
// shadow(axis, up) gives the demoulding shadow for the plane normal to that axis: up = false
// for the base (direction -axis), true for the summit (+axis), all with the same distance d.
// Sorted by support, best first (ties: nearer the middle first).
using ShadowFor = std::function<const Shadow&(int axis, bool up)>;
std::vector<PartingCandidate> partingCandidates(const Lines& eroded, const Scene& scene, unsigned axisMask,
                                                double reach, V3 lo, V3 hi, const ShadowFor& shadow);

// How many pieces of at most `piece` the segments make (support, partingplanes and demould
// test one point a piece), so an operator can charge --max-steps before it starts.
double pieceCount(const Lines& segs, double piece);

}  // namespace gk
