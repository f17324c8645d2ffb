// fit.cpp: the operators that make a frame fit and open (DESIGN section 6): closeholes demould
// pullblocked support partingplanes. The geometry is in ops/kernel/fit.cpp.
#include "fit.h"
#include "geomvalues.h"
#include "worklimits.h"

namespace gml {
namespace {

void putNum(Value& d, const char* k, double v) { d.dict()->put(Value::Name(intern(k)), Value::Real(v)); }
void putInt(Value& d, const char* k, size_t v) { d.dict()->put(Value::Name(intern(k)), Value::Int(int64_t(v))); }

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
  chargeWork(I, 64.0 * double(meshOf(I.top())->mesh.F.size()));  // edges matched and loops walked, as meshinfo
  gk::Mesh m;
  const bool capped = gk::capHolesInto(meshOf(I.top())->mesh, m, &hi);
  Value d = I.newDict(12);
  putInt(d, "loops", hi.loops);
  putInt(d, "boundary_edges", hi.boundaryEdges);
  putInt(d, "cap_triangles", hi.capTriangles);
  putInt(d, "open_chains", hi.openChains);
  putInt(d, "cracks", hi.cracks);
  putNum(d, "surface_area_mm2", hi.surfaceArea);
  putNum(d, "cap_area_mm2", hi.capArea);
  putNum(d, "largest_cap_area_mm2", hi.largestCapArea);
  putNum(d, "cap_flatness_mm", hi.capFlatness);
  d.dict()->put(Value::Name(intern("ambiguous")), Value::Bool(hi.ambiguous()));
  if (capped) I.top() = newMesh(I, std::move(m));  // else the mesh is its own solid (meshes never change)
  I.push(d);
}

// lines mesh dir d demould → lines info: removes what the artefact, moving along -dir, would
// sweep within d of.
void op_demould(Interp& I) {
  double d = distanceArg(I.top(), "the demoulding distance");
  gk::V3 dir = directionArg(I.top(1));
  gk::DemouldStats st;
  WorkMeter w(I);
  const gk::Shadow& sh = kernel(Err::rangecheck, [&]() -> const gk::Shadow& { return w.shadow(I.top(2), dir, d); });
  const gk::Lines& in = linesOf(I.top(3))->lines;
  w.prepay(4 * gk::pieceCount(in, sh.cell()));  // a shadow test ~60 ns
  gk::Lines out = kernel(Err::rangecheck, [&] { return gk::demould(in, sh, &st); });
  w.done();
  Value info = I.newDict(6);
  putInt(info, "segments", st.segments);
  putInt(info, "trimmed", st.trimmed);
  putInt(info, "removed", st.removed);
  putNum(info, "length_removed_mm", st.lengthRemoved);
  Value l = newLines(I, std::move(out));
  I.pop(2);
  I.top(1) = l;
  I.top() = info;
}

// part artefact dir pullblocked → n: artefact vertices whose ray along dir hits the part.
void op_pullblocked(Interp& I) {
  gk::V3 dir = directionArg(I.top());
  double work = 0;
  size_t n = kernel(Err::rangecheck, [&] { return gk::blockedVertices(meshOf(I.top(2))->mesh, meshOf(I.top(1))->mesh, dir, &work); });
  chargeWork(I, 4 * work);
  I.pop(2);
  I.top() = Value::Int(int64_t(n));
}

// lines mesh reach support → length: centre line within reach of the mesh's surface.
void op_support(Interp& I) {
  double reach = distanceArg(I.top(), "the support reach");
  WorkMeter w(I);
  const gk::Scene& sc = w.scene(I.top(1));
  const gk::Lines& in = linesOf(I.top(2))->lines;
  w.prepay(gk::pieceCount(in, reach / 8));  // the pieces walked; the queries are charged after
  double s = kernel(Err::rangecheck, [&] { return gk::supportLength(in, sc, reach); });
  w.done();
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
  WorkMeter w(I);
  auto shadow = [&](int axis, bool up) -> const gk::Shadow& {
    gk::V3 n{0, 0, 0};
    n[axis] = up ? 1 : -1;
    return w.shadow(I.top(2), n, d);
  };
  // The shadows first, then the pieces they cut the lines into, charged before the search.
  double cell = INFINITY;
  for (int axis = 0; axis < 3; axis++)
    cell = std::min(cell, kernel(Err::rangecheck, [&] { return shadow(axis, false).cell(); }));
  const gk::Lines& in = linesOf(I.top(3))->lines;
  w.prepay(16 * gk::pieceCount(in, cell));  // a piece: its test against six shadows and its copy
  const gk::Scene& sc = w.scene(I.top(2));
  std::vector<gk::PartingCandidate> cs = kernel(Err::rangecheck, [&] {
    return gk::partingCandidates(in, sc, 7u, reach, b.min, b.max, shadow);
  });
  w.done();
  Value out = I.newArray(cs.size());
  static const char* names[] = {"x", "y", "z"};
  for (size_t k = 0; k < cs.size(); k++) {
    Value c = I.newDict(6);
    c.dict()->put(Value::Name(intern("axis")), I.newString(names[cs[k].axis]));
    putNum(c, "at", cs[k].at);
    c.dict()->put(Value::Name(intern("point")), fromV3(cs[k].plane.point));
    c.dict()->put(Value::Name(intern("normal")), fromV3(cs[k].plane.normal));
    putNum(c, "support", cs[k].support);
    out.elems()[k] = c;
  }
  I.pop(3);
  I.top() = out;
}

// balls mesh clearance failingballs → balls: the node balls closer than R + clearance to the mesh.
void op_failingballs(Interp& I) {
  double c = distanceArg(I.top(), "the clearance");
  WorkMeter w(I);
  const gk::Scene& sc = w.scene(I.top(1));
  gk::Lines f = gk::failingBalls(linesOf(I.top(2))->lines, sc, c);
  w.done();
  Value v = newLines(I, std::move(f));
  I.pop(2);
  I.top() = v;
}

// lines balls extra cutballs → lines: the parts of the lines within R + extra of a ball's centre removed.
void op_cutballs(Interp& I) {
  double extra = distanceArg(I.top(), "the extra distance");
  double work = 0;
  gk::Lines l = gk::cutBalls(linesOf(I.top(2))->lines, linesOf(I.top(1))->lines, extra, &work);
  chargeWork(I, 4 * work);
  Value v = newLines(I, std::move(l));
  I.pop(2);
  I.top() = v;
}

// part artefact clearance clearanceof → dict: the certified lower bound and the measured
// minimum of the distance from the part's surface to the artefact (see certifyClearance).
void op_clearanceof(Interp& I) {
  double c = distanceArg(I.top(), "the clearance");
  WorkMeter w(I);
  const gk::Scene& sc = w.scene(I.top(1));
  gk::ClearanceCert cert = gk::certifyClearance(meshOf(I.top(2))->mesh, sc, c);
  w.done();
  gk::Lines pts;
  pts.reserve(cert.failing.size());
  for (gk::V3 p : cert.failing) pts.push_back({p, p, 0, 0});
  Value d = I.newDict(8);
  putNum(d, "lower_bound_mm", cert.lowerBound);
  putNum(d, "measured_mm", cert.measured);
  d.dict()->put(Value::Name(intern("certified")), Value::Bool(cert.certified));
  putInt(d, "queries", cert.queries);
  d.dict()->put(Value::Name(intern("failing")), newLines(I, std::move(pts)));
  I.pop(2);
  I.top() = d;
}

// balls points ballsholding → balls: the balls holding at least one of the points (zero-length lines).
void op_ballsholding(Interp& I) {
  std::vector<gk::V3> pts;
  for (const gk::Seg& s : linesOf(I.top())->lines) pts.push_back(s.a);
  chargeWork(I, 2 * double(linesOf(I.top(1))->lines.size()) * double(pts.size()));  // each ball against each point, first
  gk::Lines b = gk::ballsHolding(linesOf(I.top(1))->lines, pts);
  Value v = newLines(I, std::move(b));
  I.pop();
  I.top() = v;
}

// lines maxradius → r: the largest end radius in the set (0 when none is set).
void op_maxradius(Interp& I) {
  chargeWork(I, 16.0 * double(linesOf(I.top())->lines.size()));
  double r = 0;
  for (const gk::Seg& g : linesOf(I.top())->lines) r = std::max({r, g.ra, g.rb});
  I.top() = Value::Real(r);
}

// maxstruts → n: the --max-struts limit that clip enforces, so a script can refuse early.
void op_maxstruts(Interp& I) { I.push(Value::Int(int64_t(workLimits().maxStruts))); }

}  // namespace

GML_TABLE(fitOps, "fit",
  {"closeholes", "mesh → solid info", "Caps every hole (boundary loop) with a fan from its centroid; info counts loops and cap area, ambiguous when caps exceed 1/4 of the surface.", op_closeholes, 1, 2, {tm::MESH}},
  {"demould", "lines mesh dir d → lines info", "Removes the parts from which the half-line along dir passes within d of the mesh: base dir -n, summit +n.", op_demould, 4, 2, {tm::LINES, tm::MESH, tm::VEC3, tm::NUM}},
  {"pullblocked", "part artefact dir → n", "How many artefact vertices cast a ray along dir that hits the part (0: nothing in the way).", op_pullblocked, 3, 1, {tm::MESH, tm::MESH, tm::VEC3}},
  {"support", "lines mesh reach → length", "Length of centre line within reach of the mesh's surface.", op_support, 3, 1, {tm::LINES, tm::MESH, tm::NUM}},
  {"failingballs", "balls mesh clearance → balls", "The balls (zero-length lines, radius R) whose centre is nearer than R + clearance to the mesh.", op_failingballs, 3, 1, {tm::LINES, tm::MESH, tm::NUM}},
  {"cutballs", "lines balls extra → lines", "Removes the parts of the lines within R + extra of each ball's centre.", op_cutballs, 3, 1, {tm::LINES, tm::LINES, tm::NUM}},
  {"clearanceof", "part artefact clearance → dict", "Certified lower bound and measured minimum of the distance from the part's surface to the artefact; failing points.", op_clearanceof, 3, 1, {tm::MESH, tm::MESH, tm::NUM}},
  {"ballsholding", "balls points → balls", "The balls (zero-length lines, radius R) that hold at least one of the points.", op_ballsholding, 2, 1, {tm::LINES, tm::LINES}},
  {"maxradius", "lines → r", "The largest end radius in the set (0 when none is set).", op_maxradius, 1, 1, {tm::LINES}},
  {"maxstruts", "→ n", "The --max-struts limit: the most lattice lines clip will make.", op_maxstruts, 0, 1, {}},
  {"partingplanes", "lines mesh d reach → [dict ...]", "Candidate parting planes (x, y, z at 5..95% of the extent) by estimated support after demoulding, best first.", op_partingplanes, 4, 1, {tm::LINES, tm::MESH, tm::NUM, tm::NUM}},
);

}  // namespace gml
