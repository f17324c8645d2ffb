// fit.cpp: the operators that make a frame fit and open (DESIGN section 6): closeholes demould
// pullblocked support partingplanes. The geometry is in ops/kernel/fit.cpp.
#include "fit.h"
#include "geomvalues.h"

namespace gml {
namespace {

double distanceArg(const Value& v, const char* what) {
  double d = v.num();
  if (!(d >= 0) || !std::isfinite(d)) raise(Err::rangecheck, std::string(what) + " must be 0 or more");
  return d;
}

gk::V3 directionArg(const Value& v) {
  gk::V3 d = toV3(v);
  if (!(gk::norm(d) > 0) || !std::isfinite(gk::norm(d))) raise(Err::rangecheck, "the direction must be non-zero");
  return d;
}

// mesh closeholes → solid info: every boundary loop capped by a fan from its centroid.
void op_closeholes(Interp& I) {
  gk::HoleInfo hi;
  gk::tick(meshOf(I.top())->mesh.F.size());  // edges matched and loops walked, as meshinfo
  gk::Mesh m;
  const bool capped = gk::capHolesInto(meshOf(I.top())->mesh, m, &hi);
  Value d = newReport(I, 12,
                      {{"loops", hi.loops},
                       {"boundary_edges", hi.boundaryEdges},
                       {"cap_triangles", hi.capTriangles},
                       {"open_chains", hi.openChains},
                       {"cracks", hi.cracks},
                       {"surface_area_mm2", hi.surfaceArea},
                       {"cap_area_mm2", hi.capArea},
                       {"largest_cap_area_mm2", hi.largestCapArea},
                       {"cap_flatness_mm", hi.capFlatness},
                       {"ambiguous", hi.ambiguous()}});
  if (capped) I.top() = newMesh(I, std::move(m));  // else the mesh is its own solid (meshes never change)
  I.push(d);
}

// lines mesh dir d demould → lines info: removes what the artefact, moving along -dir, would
// sweep within d of.
void op_demould(Interp& I) {
  double d = distanceArg(I.top(), "the demoulding distance");
  gk::V3 dir = directionArg(I.top(1));
  gk::DemouldStats st;
  const gk::Shadow& sh = shadowOf(I, I.top(2), dir, d);
  const gk::Lines& in = linesOf(I.top(3))->lines;
  gk::tick(gk::units(gk::pieceCount(in, sh.cell())));  // a shadow test a piece, known before
  gk::Lines out = kernel(Err::rangecheck, [&] { return gk::demould(in, sh, &st); });
  Value info = newReport(I, 6,
                         {{"segments", st.segments},
                          {"trimmed", st.trimmed},
                          {"removed", st.removed},
                          {"length_removed_mm", st.lengthRemoved}});
  Value l = newLines(I, std::move(out));
  I.pop(2);
  I.top(1) = l;
  I.top() = info;
}

// part artefact dir pullblocked → n: artefact vertices whose ray along dir hits the part.
void op_pullblocked(Interp& I) {
  gk::V3 dir = directionArg(I.top());
  size_t n = kernel(Err::rangecheck, [&] {
    return gk::blockedVertices(meshOf(I.top(2))->mesh, meshOf(I.top(1))->mesh, dir);
  });  // it ticks its work
  I.pop(2);
  I.top() = Value::Int(int64_t(n));
}

// lines mesh reach support → length: centre line within reach of the mesh's surface.
void op_support(Interp& I) {
  double reach = distanceArg(I.top(), "the support reach");
  const gk::Scene& sc = sceneOf(I, I.top(1));
  const gk::Lines& in = linesOf(I.top(2))->lines;
  gk::tick(Cost::Test, gk::units(gk::pieceCount(in, reach / 8)));  // the pieces walked; the queries tick their own
  double s = kernel(Err::rangecheck, [&] { return gk::supportLength(in, sc, reach); });
  I.pop(2);
  I.top() = Value::Real(s);
}

// lines mesh d reach partingplanes → [<< /axis /at /point /normal /support >> ...], best first.
void op_partingplanes(Interp& I) {
  double reach = distanceArg(I.top(), "the support reach");
  double d = distanceArg(I.top(1), "the demoulding distance");
  MeshObj* m = meshOf(I.top(2));
  gk::Box b = m->mesh.bbox();
  if (b.empty()) raise(Err::rangecheck, "the mesh is empty");
  auto shadow = [&](int axis, bool up) -> const gk::Shadow& {
    gk::V3 n{0, 0, 0};
    n[axis] = up ? 1 : -1;
    return shadowOf(I, I.top(2), n, d);
  };
  // The shadows first, then the pieces they cut the lines into, charged before the search.
  double cell = INFINITY;
  for (int axis = 0; axis < 3; axis++) cell = std::min(cell, shadow(axis, false).cell());
  const gk::Lines& in = linesOf(I.top(3))->lines;
  gk::tick(gk::units(gk::pieceCount(in, cell)));  // a piece: its test against six shadows and its copy
  const gk::Scene& sc = sceneOf(I, I.top(2));
  std::vector<gk::PartingCandidate> cs =
      kernel(Err::rangecheck, [&] { return gk::partingCandidates(in, sc, 7u, reach, b.min, b.max, shadow); });
  Value out = I.newArray(cs.size());
  static const char* names[] = {"x", "y", "z"};
  for (size_t k = 0; k < cs.size(); k++) {
    Value c = I.newDict(6);
    putAll(c, {{"axis", I.newString(names[cs[k].axis])},
               {"at", cs[k].at},
               {"point", fromV3(cs[k].plane.point)},
               {"normal", fromV3(cs[k].plane.normal)},
               {"support", cs[k].support}});
    out.elems()[k] = c;
  }
  I.pop(3);
  I.top() = out;
}

// balls mesh clearance failingballs → balls: the node balls closer than R + clearance to the mesh.
void op_failingballs(Interp& I) {
  double c = distanceArg(I.top(), "the clearance");
  const gk::Scene& sc = sceneOf(I, I.top(1));
  gk::Lines f = kernel(Err::rangecheck, [&] { return gk::failingBalls(ballsOf(I.top(2)), sc, c); });
  Value v = newBalls(I, std::move(f));
  I.pop(2);
  I.top() = v;
}

// lines balls extra cutballs → lines: the parts of the lines within R + extra of a ball's centre removed.
void op_cutballs(Interp& I) {
  double extra = distanceArg(I.top(), "the extra distance");
  gk::Lines l = kernel(Err::rangecheck, [&] {
    return gk::cutBalls(linesOf(I.top(2))->lines, ballsOf(I.top(1)), extra);
  });  // it ticks its work
  Value v = newLines(I, std::move(l));
  I.pop(2);
  I.top() = v;
}

// part artefact clearance clearanceof → dict: the certified lower bound and the measured
// minimum of the distance from the part's surface to the artefact (see certifyClearance).
void op_clearanceof(Interp& I) {
  double c = distanceArg(I.top(), "the clearance");
  const gk::Scene& sc = sceneOf(I, I.top(1));
  gk::ClearanceCert cert = kernel(Err::rangecheck, [&] { return gk::certifyClearance(meshOf(I.top(2))->mesh, sc, c); });
  Value d = newReport(I, 8,
                      {{"lower_bound_mm", cert.lowerBound},
                       {"measured_mm", cert.measured},
                       {"certified", cert.certified},
                       {"queries", cert.queries}});
  putAll(d, {{"failing", newPoints(I, std::move(cert.failing))}});  // after the dict, as it allocates
  I.pop(2);
  I.top() = d;
}

// balls points ballsholding → balls: the balls holding at least one of the points.
void op_ballsholding(Interp& I) {
  const gk::Lines& balls = ballsOf(I.top(1));
  const std::vector<gk::V3>& pts = pointsOf(I.top());
  gk::tick(gk::units(double(balls.size()) * double(pts.size())));  // each ball against each point, first
  Value v = newBalls(I, gk::ballsHolding(balls, pts));
  I.pop();
  I.top() = v;
}

// lines|balls maxradius → r: the largest end radius in the set (0 when none is set).
void op_maxradius(Interp& I) {
  const gk::Lines& l = I.top().type == T::Balls ? ballsOf(I.top()) : linesOf(I.top())->lines;
  gk::tick(l.size());
  double r = 0;
  for (const gk::Seg& g : l) r = std::max({r, g.ra, g.rb});
  I.top() = Value::Real(r);
}

// A point given as (x,y,z), with the element's index for messages.
gk::V3 pointAt(const Value& p, uint32_t k) {
  if (p.type != T::Vec3)
    raise(Err::typecheck, "element " + std::to_string(k) + " must be a point (x,y,z), got " + typeWord(p));
  const gk::V3 v = toV3(p);
  if (!std::isfinite(v.x + v.y + v.z))
    raise(Err::rangecheck, "element " + std::to_string(k) + ": a point must be finite");
  return v;
}

// A ball given as [(x,y,z) radius], as a zero-length segment with both radii R.
gk::Seg ballAt(const Value& e, uint32_t k) {
  if (e.type != T::Array || e.len != 2 || !e.elems()[1].isNum())
    raise(Err::typecheck, "element " + std::to_string(k) + " must be [(x,y,z) radius]");
  const gk::V3 c = pointAt(e.elems()[0], k);
  const double r = e.elems()[1].num();
  if (!(r >= 0) || !std::isfinite(r))
    raise(Err::rangecheck, "element " + std::to_string(k) + ": a radius must be 0 or more");
  return {c, c, r, r};
}

// [[c R] ...] balls → balls: node balls from centres and radii.
void op_balls(Interp& I) {
  gk::tick(I.top().len);
  gk::Lines b(I.top().len);
  for (uint32_t k = 0; k < b.size(); k++) b[k] = ballAt(I.top().elems()[k], k);
  I.top() = newBalls(I, std::move(b));
}

// [c ...] points → points.
void op_points(Interp& I) {
  const Value& a = I.top();
  gk::tick(a.len);
  std::vector<gk::V3> p;
  p.reserve(a.len);
  for (uint32_t k = 0; k < a.len; k++) p.push_back(pointAt(a.elems()[k], k));
  I.top() = newPoints(I, std::move(p));
}

// balls|points unpack → [[c R] ...]|[c ...]: the elements as arrays, as segments does for lines.
void op_unpack(Interp& I) {
  if (I.top().type == T::Points) {
    const std::vector<gk::V3>& p = pointsOf(I.top());
    gk::tick(p.size());
    Value out = I.newArray(p.size());
    for (size_t k = 0; k < p.size(); k++) out.elems()[k] = fromV3(p[k]);
    I.top() = out;
    return;
  }
  const gk::Lines& b = ballsOf(I.top());
  gk::tick(b.size());
  Value out = I.newArray(b.size());
  for (size_t k = 0; k < b.size(); k++) {
    Value pair = I.newArray(2);
    pair.elems()[0] = fromV3(b[k].a);
    pair.elems()[1] = Value::Real(b[k].ra);
    out.elems()[k] = pair;
  }
  I.top() = out;
}

// maxstruts → n: the --max-struts limit that clip enforces, so a script can refuse early.
void op_maxstruts(Interp& I) { I.push(Value::Int(int64_t(I.limits.maxStruts))); }

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(fitOps, "fit",
  {"closeholes", "mesh → solid info",
   "Caps every hole (boundary loop) with a fan from its centroid; info counts loops and cap area, ambiguous when caps "
     "exceed 1/4 of the surface.",
   op_closeholes, 1, 2, {tm::MESH}, Cost::Walk},
  {"demould", "lines mesh dir d → lines info",
   "Removes the parts from which the half-line along dir passes within d of the mesh: base dir -n, summit +n.",
   op_demould, 4, 2, {tm::LINES, tm::MESH, tm::VEC3, tm::NUM}, Cost::Probe},
  {"pullblocked", "part artefact dir → n",
   "How many artefact vertices cast a ray along dir that hits the part (0: nothing in the way).", op_pullblocked, 3, 1,
   {tm::MESH, tm::MESH, tm::VEC3}, Cost::Probe},
  {"support", "lines mesh reach → length", "Length of centre line within reach of the mesh's surface.", op_support, 3, 1,
   {tm::LINES, tm::MESH, tm::NUM}, Cost::Probe},
  {"failingballs", "balls mesh clearance → balls", "The balls whose centre is nearer than R + clearance to the mesh.",
   op_failingballs, 3, 1, {tm::BALLS, tm::MESH, tm::NUM}, Cost::Probe},
  {"cutballs", "lines balls extra → lines", "Removes the parts of the lines within R + extra of each ball's centre.",
   op_cutballs, 3, 1, {tm::LINES, tm::BALLS, tm::NUM}, Cost::Probe},
  {"clearanceof", "part artefact clearance → dict",
   "Certified lower bound and measured minimum of the distance from the part's surface to the artefact; /failing: the "
     "points where it may be less.",
   op_clearanceof, 3, 1, {tm::MESH, tm::MESH, tm::NUM}, Cost::Probe},
  {"ballsholding", "balls points → balls", "The balls that hold at least one of the points.", op_ballsholding, 2, 1,
   {tm::BALLS, tm::POINTS}, Cost::Test},
  {"maxradius", "lines|balls → r", "The largest end radius or ball radius in the set (0 when none is set).",
   op_maxradius, 1, 1, {tm::LINES | tm::BALLS}, Cost::Item},
  {"balls", "[[c R] ...] → balls", "Node balls from (x,y,z) centres and radii.", op_balls, 1, 1, {tm::ARR}, Cost::Item},
  {"points", "[c ...] → points", "A set of (x,y,z) points.", op_points, 1, 1, {tm::ARR}, Cost::Item},
  {"unpack", "balls|points → [[c R] ...]|[c ...]", "The balls or points as arrays, as segments unpacks lines.",
   op_unpack, 1, 1, {tm::BALLS | tm::POINTS}, Cost::Item},
  {"maxstruts", "→ n", "The --max-struts limit: the most lattice lines clip will make.", op_maxstruts, 0, 1, {},
   Cost::Call},
  {"partingplanes", "lines mesh d reach → [dict ...]",
   "Candidate parting planes (x, y, z at 5..95% of the extent) by estimated support after demoulding, best first.",
   op_partingplanes, 4, 1, {tm::LINES, tm::MESH, tm::NUM, tm::NUM}, Cost::Item},
);
// clang-format on

}  // namespace gml
