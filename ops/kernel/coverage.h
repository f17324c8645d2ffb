// coverage.h: how well a frame's struts cover the artefact (issue 21.4): the distance from points
// of the artefact's surface to the nearest strut centre line, on a grid of segment samples.
#pragma once
#include <vector>

#include "geom.h"

namespace gk {

// Nearest-segment distances: the segments are sampled every cell/2 into a grid of `cell`; a
// query searches rings of cells outwards until no unvisited cell can hold a nearer segment
// (one ring more than the samples' spacing needs), so each answer is exact.
class SegmentGrid {
 public:
  SegmentGrid(const Lines& segs, double cell);
  // The distance from p to the nearest segment's centre line; maxDist when none is nearer. With
  // hint (a segment index, or any larger number for none), that segment is tried first, and the
  // nearest one found is left there for the next point: a bound from the start.
  double distance(V3 p, double maxDist, uint32_t* hint = nullptr) const;
  // The indices of the segments within r of p, in order.
  void near(V3 p, double r, std::vector<uint32_t>& out) const;
  bool empty() const { return segs_.empty(); }

 private:
  const Lines& segs_;
  double g_;
  V3 lo_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<uint32_t> start_, items_;  // CSR: cell -> segment indices
  long cellOf(int i, int j, int k) const { return (long(k) * ny_ + j) * nx_ + i; }
};

struct Coverage {
  double area = 0;                     // the outer surface's area, mm2 (faces not looking into the solid)
  double innerArea = 0;                // faces whose outside lies inside the solid (a vessel's inside,
                                       // behind a capped hole): no strut can reach them, they count nowhere
  double coveredArea = 0;              // of which, faces whose centre is within reach of a strut
  double maxDistance = 0;              // the largest distance from a vertex or face centre to a strut's axis
  V3 worst;                            // where it is
  std::vector<double> faceDistance;    // per face: the distance from its centre (-1: inner)
  std::vector<double> vertexDistance;  // per vertex: its distance (-1: on no outer face)
};

class Scene;

// The coverage of mesh by segs: per face, the distance from its centre to the nearest centre
// line; the vertices of outer faces count for the maximum too. Distances are capped at cap (> 0).
// With solid (the artefact with its holes capped), a face whose centre moved `offset` along its
// normal lies inside the solid (odd crossings of a ray) is inner.
Coverage coverage(const Lines& segs, const Mesh& mesh, double reach, double cap, const Scene* solid = nullptr,
                  double offset = 0);

struct FeelerOptions {
  Box box;                              // the lattice's grid: box.min + h * (i, j, k)
  double h = 0;                         // its step
  double keep = 0;                      // radius + clearance: how near the artefact a centre line may come
  double radius = 0;                    // strut radius (the clash test keeps 2 radius + 0.2 mm between axes)
  double reach = 0;                     // a feeler must end within this of its point (it then supports it)
  double within = 0;                    // look for nodes within this of the point
  double goal = 0;                      // when no feeler ends within reach: one whose axis comes within goal of the
                                        // point (the nearest such) will do
  const class Shadow* pull = nullptr;   // when set, the half's demoulding shadow (see demould): a
                                        // feeler ends before the first place the artefact's way out sweeps through
  const class Shadow* other = nullptr;  // with pull, the other half's (the opposite way), to say why a point is left
  bool bends = true;                    // with pull: where no straight feeler holds a point, one with a bend may
  bool sided = false;                   // when set, the half lies where dot(x - sidePoint, sideNormal) <= 0 (the
  V3 sidePoint, sideNormal;             // parting plane): feelers keep radius + 0.05 off it, free places count
                                        // for this half on that side only, for the other half on the other
  // with sided, "across" feelers: they may reach past the plane into the other half's side (its
  // struts are then cut back out of their swept path, see pack_support) from starts at least
  // 2 radius + 0.05 on the half's side, so solidify's tube crosses the plane alone; none passes,
  // seen along the plane's normal, within avoidRadius of an avoid point (the pins' sites)
  bool across = false;
  std::vector<V3> avoid;
  double avoidRadius = 0;
};

struct FeelerStats {
  size_t points = 0;    // points asked for
  size_t added = 0;     // feelers made
  size_t near = 0;      // of those, feelers that end farther than reach but come within goal of their point
  size_t bent = 0;      // of those, feelers with a bend (two segments)
  size_t noNode = 0;    // points with no node of the half near enough
  size_t blocked = 0;   // points every candidate feeler of which met the artefact, ended too far, or clashed
  size_t undercut = 0;  // of those, points that a candidate would have reached but for the half's
                        // way off (the demoulding shadow): an undercut for that half
  // with opt.other, of the blocked points: those with no place within goal (keep off the
  // artefact, on the half's side) from which either half could come off (enclosed), and those
  // with such places only on the wrong side of the parting plane for their half (across: another
  // plane may let a half hold them); the rest have a place but no straight way to it
  size_t across = 0, enclosed = 0;
  // per point, in order, what came of it (for a blocked point the first reason that holds, in
  // the order enclosed, across, undercut, no straight feeler)
  enum Outcome : uint8_t { kMade, kNear, kNoStart, kNoStraight, kUndercut, kAcross, kEnclosed };
  std::vector<Outcome> outcome;
};

// Extra struts for points of the artefact far from any strut ("feelers"): for each point, from
// the nearest start (a grid node on segs, or a place on a segment, a T-junction) whose straight
// way towards the point stays keep from the artefact up to within reach of the point, and passes
// no strut and no other feeler nearer than 2 radius + 0.2 mm beyond 4 radius from its start (so
// no shells overlap). Each is cut where it would come nearer than keep, and with opt.pull where
// demoulding would cut it. Failing one within reach, the feeler whose axis comes nearest the
// point, if within opt.goal; failing that (with opt.pull and opt.bends), one with a bend whose
// second leg ends at a place the half could come off from (two segments joined at the bend).
// Returns the feelers only (segments at opt.radius).
Lines feelers(const Lines& segs, const Scene& artefact, const std::vector<V3>& points, const FeelerOptions& opt,
              FeelerStats* stats = nullptr);

// The points of the mesh (centres and corners of outer faces, see coverage) farther than limit from every segment,
// thinned so that no two lie within spacing of each other, farthest first, at most `most`.
// With dist, each point's distance from the nearest segment goes there (capped at 4 limit + 1).
std::vector<V3> unsupportedPoints(const Lines& segs, const Mesh& mesh, double limit, double spacing, size_t most,
                                  const Scene* solid = nullptr, double offset = 0, std::vector<double>* dist = nullptr);

}  // namespace gk
