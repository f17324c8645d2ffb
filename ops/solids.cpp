// solids.cpp: the lattice family's operators that make or sort solids: solidify solidifyat keepconnected
// keeplargest, and a mesh cut by a plane: clipmesh pastplane (their rows are in lattice.cpp's table).
#include "geomvalues.h"
#include "lattice.h"
#include "lattice_ops.h"
#include "meshclip.h"
#include "solidify.h"

namespace gml {
namespace {
Value solidifyStats(Interp& I, const gk::SolidifyStats& st, const gk::Mesh& m) {
  Value d = newReport(I, 16,
                      {{"nodes", st.nodes},
                       {"ends", st.ends},
                       {"flush_ends", st.flushEnds},
                       {"struts", st.struts},
                       {"crossings", st.crossings},
                       {"merged_nodes", st.mergedNodes},
                       {"fallback_nodes", st.fallbackNodes},
                       {"joined_ends", st.joinedEnds},
                       {"clashes", st.clashes},
                       {"detached_struts", st.detachedStruts},
                       {"union_clusters", st.unionClusters},
                       {"union_triangles", st.unionTriangles},
                       {"pieces", st.pieces},
                       {"vertices", m.V.size()}});  // with the part's triangles: the solid's size in memory
  // node_bounds: a ball B(c, R) per node hull, which the hull lies inside; the rest of the solid
  // is within radius of the centre lines.
  gk::Lines nb;
  nb.reserve(st.nodeBounds.size());
  for (const gk::NodeBound& b : st.nodeBounds) nb.push_back({b.c, b.c, b.R, b.R});
  d.dict()->put(Value::Name(intern("node_bounds")), newBalls(I, std::move(nb)));
  return d;
}

// The inner steps of offsets and hulls (tests), and a walk a strut (~1 us each): a block of
// parallel struts closer than their radii took ~250 us a strut in the offsets.
void chargeSolidify(const gk::SolidifyStats& st) {
  gk::tick(gk::units(st.work));
  gk::tick(Cost::Walk, st.struts);
}

// solidify with its work polled against the steps left (a star of 10,000 struts at one node ran
// minutes before its steps were charged): past them, limitcheck.
gk::Mesh solidifyLimited(Interp& I, const gk::Lines& segs, gk::SolidifyOptions& opt, gk::SolidifyStats& st) {
  const uint64_t left = I.stepsLeft();
  if (left != UINT64_MAX) opt.maxWork = std::max(1.0, 64.0 * double(left) - 64.0 * double(segs.size()));
  return kernel(Err::rangecheck, [&] {
    try {
      return gk::solidify(segs, opt, &st);
    } catch (const gk::WorkLimitError&) {
      I.chargeSteps(left + 1);  // all that is left and one more: limitcheck
      throw;
    }
  });
}

}  // namespace

// lines radius sides solidify: struts joined at their nodes into closed, manifold shells.
void op_solidify(Interp& I) {
  double r = I.top(1).num();
  int64_t sides = I.top().i;
  checkStrut(r, sides);
  gk::SolidifyOptions opt;
  opt.radius = r;
  opt.sides = int(sides);
  // solidify leaves only the mesh (solidifyat also gives the stats and node_bounds).
  gk::SolidifyStats st;
  gk::Mesh m = solidifyLimited(I, linesOf(I.top(2))->lines, opt, st);
  chargeSolidify(st);
  I.pop(2);
  I.top() = newMesh(I, std::move(m));
}

// lines radius sides plane solidifyat: as solidify, with ends on the plane cut flat on it, and
// a dictionary of counts (nodes, struts, ends, fallback_nodes, pieces...).
void op_solidifyat(Interp& I) {
  double r = I.top(2).num();
  int64_t sides = I.top(1).i;
  checkStrut(r, sides);
  gk::SolidifyOptions opt;
  opt.radius = r;
  opt.sides = int(sides);
  gk::Plane plane = static_cast<PlaneObj*>(I.top().ref.obj)->plane;
  opt.flushPlane = &plane;
  gk::SolidifyStats st;
  gk::Mesh m = solidifyLimited(I, linesOf(I.top(3))->lines, opt, st);
  chargeSolidify(st);
  Value stats = solidifyStats(I, st, m);
  I.pop(2);
  I.top(1) = newMesh(I, std::move(m));
  I.top() = stats;
}

// lines min max keepconnected: drops the pieces that touch no face of the box; keeplargest:
// keeps only the piece with the most struts. The pair tests are polled against the steps left,
// as solidify's (a star of segments through one cell is quadratic); past them, limitcheck.
static void pieceFilterOp(Interp& I, bool largest) {
  gk::Box box;
  box.add(toV3(I.top(1)));
  box.add(toV3(I.top()));
  size_t pieces = 0, struts = 0;
  const uint64_t left = I.stepsLeft();
  const double maxWork = left == UINT64_MAX ? 0 : std::max(1.0, 64.0 * double(left));
  const gk::Lines& in = linesOf(I.top(2))->lines;
  gk::Lines kept = kernel(Err::rangecheck, [&] {
    try {
      return largest ? gk::keepLargest(in, box, &pieces, &struts, maxWork)
                     : gk::keepConnected(in, box, 0, &pieces, &struts, maxWork);
    } catch (const gk::WorkLimitError&) {
      I.chargeSteps(left + 1);  // limitcheck
      throw;
    }
  });
  gk::tick(in.size());  // nodes merged, crossings found
  I.top(2) = newLines(I, std::move(kept));
  I.top(1) = Value::Int(int64_t(pieces));
  I.top() = Value::Int(int64_t(struts));
}
void op_keepconnected(Interp& I) { pieceFilterOp(I, false); }
void op_keeplargest(Interp& I) { pieceFilterOp(I, true); }

// mesh plane [lines] clipmesh(keep) → mesh info: the part of a closed mesh below the plane, capped
// in it; with keep, the struts of keep's lines kept past it (gk::clipBelow).
namespace {
void clipOp(Interp& I, const gk::Lines* keep, int meshAt) {
  const gk::Mesh& m = meshOf(I.top(meshAt))->mesh;
  gk::tick(m.F.size());  // sides classified, cut edges hashed
  const gk::Plane plane = static_cast<PlaneObj*>(I.top(meshAt - 1).ref.obj)->plane;
  gk::ClipStats st;
  gk::Mesh out = kernel(Err::rangecheck, [&] { return gk::clipBelow(m, plane, 0, &st, keep); });
  Value info = newReport(I, 14,
                         {{"kept", st.kept},
                          {"cut", st.cut},
                          {"dropped", st.dropped},
                          {"snapped", st.snapped},
                          {"cap_loops", st.capLoops},
                          {"cap_holes", st.capHoles},
                          {"cap_triangles", st.capTriangles},
                          {"cap_dropped", st.capDropped},
                          {"cap_forced", st.capForced},
                          {"open_edges", st.openEdges},
                          {"unchanged", st.unchanged}});
  if (keep) {
    info.dict()->put(Value::Name(intern("kept_past")), Value::Int(int64_t(st.keptPast)));
    info.dict()->put(Value::Name(intern("keep_failed")), Value::Bool(st.keepFailed));
  }
  if (!st.unchanged) I.top(meshAt) = newMesh(I, std::move(out));  // else the mesh as it was (meshes never change)
  if (keep) I.pop();
  I.top() = info;
}
}  // namespace
void op_clipmesh(Interp& I) { clipOp(I, nullptr, 1); }
void op_clipmeshkeep(Interp& I) {
  const gk::Lines& keep = linesOf(I.top())->lines;
  for (const gk::Seg& g : keep)
    if (!(g.ra > 0 && g.rb > 0)) raise(Err::rangecheck, "clipmeshkeep: every kept strut needs its radius at both ends");
  clipOp(I, &keep, 2);
}

// mesh plane pastplane → dict: how far, and how much of, the mesh lies on the normal's side.
void op_pastplane(Interp& I) {
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  gk::tick(m.F.size());
  const gk::Plane plane = static_cast<PlaneObj*>(I.top().ref.obj)->plane;
  const gk::PastPlane r = kernel(Err::rangecheck, [&] { return gk::pastPlane(m, plane); });
  Value d = newReport(I, 4, {{"distance_mm", r.distance}, {"volume_mm3", r.volume}, {"vertices", r.vertices}});
  I.pop();
  I.top() = d;
}
}  // namespace gml
