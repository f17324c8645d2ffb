// pack.cpp: the packaging operators (issue 21): turnmesh turnof footprint pinsites nodeson
// coverage coveragebands unsupported feelers bedsize addpin. Kernels in ops/kernel/orient.cpp, pins.cpp
// and coverage.cpp; bodies pop, call and push.
#include <cstdlib>
#include <unordered_map>

#include "coverage.h"
#include "geomvalues.h"
#include "lattice.h"
#include "orient.h"
#include "pins.h"

namespace gml {
namespace {

const Value& need(const Value& d, const char* key, uint32_t types, const char* what) {
  const Value* v = d.dict()->findName(intern(key));
  if (!v) raise(Err::undefined, std::string(what) + ": the options have no /" + key);
  if (!(typeBit(*v) & types))
    raise(Err::typecheck, std::string(what) + ": /" + key + " has the wrong type: " + typeWord(*v));
  return *v;
}
double num(const Value& d, const char* key, const char* what) { return need(d, key, tm::NUM, what).num(); }
gk::V3 vec(const Value& d, const char* key, const char* what) { return toV3(need(d, key, tm::VEC3, what)); }

// The lattice options pinsites and feelers share: /lo /hi (the box), /step (its grid), /keep.
void latticeOpts(const Value& o, const char* what, gk::Box& box, double& step, double& keep) {
  box.add(vec(o, "lo", what));
  box.add(vec(o, "hi", what));
  step = num(o, "step", what);
  keep = num(o, "keep", what);
}

std::string upWord(const Value& v) { return std::string(v.type == T::String ? v.sv() : nameStr(v.name)); }

// mesh up turnmesh → mesh: turned so that its axis up (x y z -x -y -z) points along +z.
void op_turnmesh(Interp& I) {
  gk::Turn t = kernel(Err::rangecheck, [&] { return gk::turnFor(upWord(I.top())); });
  gk::tick(Cost::Probe, meshOf(I.top(1))->mesh.V.size());
  Value m = newMesh(I, gk::turnMesh(meshOf(I.top(1))->mesh, t));
  I.pop();
  I.top() = m;
}

// up turnof → [(row) (row) (row)]: the rotation turnmesh applies, for the report.
void op_turnof(Interp& I) {
  gk::Turn t = kernel(Err::rangecheck, [&] { return gk::turnFor(upWord(I.top())); });
  Value a = I.newArray(3);
  for (int k = 0; k < 3; k++) a.elems()[k] = fromV3(t[size_t(k)]);
  I.top() = a;
}

// mesh band footprint → mm2: the convex hull of the vertices within band of the lowest z.
void op_footprint(Interp& I) {
  double band = I.top().num();
  if (!(band >= 0) || !std::isfinite(band)) raise(Err::rangecheck, "footprint: the band must be 0 or more mm");
  gk::tick(Cost::Item, meshOf(I.top(1))->mesh.V.size());
  double a = gk::footprintArea(meshOf(I.top(1))->mesh, band);
  I.pop();
  I.top() = Value::Real(a);
}

// below above artefact options pinsites → [[q below above blocker] ...]
void op_pinsites(Interp& I) {
  const Value& o = I.top();
  const char* what = "pinsites";
  const Value& pl = need(o, "plane", tm::PLANE, what);
  gk::PinSiteOptions opt;
  latticeOpts(o, what, opt.box, opt.h, opt.keep);
  opt.minRun = num(o, "minrun", what);
  opt.minPin = o.dict()->findName(intern("minpin")) ? num(o, "minpin", what) : opt.minRun;
  opt.count = int(num(o, "count", what));
  opt.block = num(o, "block", what);
  opt.pad = num(o, "pad", what);
  opt.pin = num(o, "pin", what);
  if (const Value* pa = o.dict()->findName(intern("pull"))) {
    // [axis lo hi run]: see PinSiteOptions
    if (pa->type != T::Array || pa->len != 4) raise(Err::typecheck, "pinsites: /pull must be [axis lo hi run]");
    for (uint32_t k = 0; k < 4; k++)
      if (!pa->elems()[k].isNum()) raise(Err::typecheck, "pinsites: /pull must be [axis lo hi run]");
    opt.pullAxis = int(pa->elems()[0].num());
    if (opt.pullAxis < 0 || opt.pullAxis > 2) raise(Err::rangecheck, "pinsites: /pull's axis must be 0, 1 or 2");
    opt.pullLo = pa->elems()[1].num();
    opt.pullHi = pa->elems()[2].num();
    opt.pullRun = pa->elems()[3].num();
  }
  const gk::Scene& sc = sceneOf(I, I.top(1));
  const gk::Lines &below = linesOf(I.top(3))->lines, &above = linesOf(I.top(2))->lines;
  gk::tick(Cost::Walk, below.size() + above.size());
  std::vector<gk::PinSite> s = kernel(
      Err::rangecheck, [&] { return gk::pinSites(below, above, sc, static_cast<PlaneObj*>(pl.ref.obj)->plane, opt); });
  Value out = I.newArray(s.size());
  for (size_t k = 0; k < s.size(); k++) {
    Value e = I.newArray(4);
    e.elems()[0] = fromV3(s[k].q);
    e.elems()[1] = fromV3(s[k].below);
    e.elems()[2] = fromV3(s[k].above);
    e.elems()[3] = Value::Bool(s[k].blocker);
    out.elems()[k] = e;
  }
  I.pop(3);
  I.top() = out;
}

// 1e-6 of the lines' extent (at least of 1 mm): how near a point or pad counts as on them.
double extentTolerance(const gk::Lines& l) {
  const gk::Box b = gk::bounds(l);
  return b.empty() ? 0 : 1e-6 * std::max(1.0, gk::norm(b.max - b.min));
}

// lines [pad ...] gap padclear → lines: the lines with what comes nearer a pad than its radius,
// their own and gap cut out, but for lines that join the pad at one of its ends (gk::clearOfPads).
void op_padclear(Interp& I) {
  const double gap = I.top().num();
  if (!(gap >= 0) || !std::isfinite(gap)) raise(Err::rangecheck, "padclear: the gap must be 0 or more mm");
  const Value& pv = I.top(1);
  std::vector<gk::Lines> pads;
  for (uint32_t k = 0; k < pv.len; k++) {
    if (pv.elems()[k].type != T::Lines) raise(Err::typecheck, "padclear: each pad must be a lines value");
    pads.push_back(linesOf(pv.elems()[k])->lines);
  }
  const gk::Lines& l = linesOf(I.top(2))->lines;
  const double tol = extentTolerance(l);
  gk::tick(Cost::Probe, gk::units(double(l.size()) * double(pads.size() + 1)));
  Value out = newLines(I, gk::clearOfPads(l, pads, gap, tol));
  I.pop(2);
  I.top() = out;
}

// half options addpin → half' info: a pin (or with /socket true a socket) built into the half's
// flat face in the plane. Options: /point /out /axis /centre /apothem /height /chamfer /sides
// /socket /margin.
void op_addpin(Interp& I) {
  const Value& o = I.top();
  const char* what = "addpin";
  const bool socket = need(o, "socket", tm::BOOL, what).b;
  gk::PinStats st;
  const gk::Mesh& half = meshOf(I.top(1))->mesh;
  gk::tick(Cost::Walk, half.F.size());
  gk::Mesh m = kernel(Err::rangecheck, [&] {
    return gk::addPin(half, vec(o, "point", what), vec(o, "out", what), vec(o, "axis", what), vec(o, "centre", what),
                      num(o, "apothem", what), num(o, "height", what), num(o, "chamfer", what),
                      int(num(o, "sides", what)), socket, num(o, "margin", what), &st);
  });
  Value info = newReport(I, 6,
                         {{"volume_mm3", st.volume},
                          {"room_mm", st.room},
                          {"cap_triangles", st.capTriangles},
                          {"fill_triangles", st.fillTriangles}});
  I.top(1) = newMesh(I, std::move(m));
  I.top() = info;
}

// lines [p ...] nodeson → [bool ...]: which points lie on a segment (within 1e-6 of the lines'
// extent), e.g. which lattice nodes a half still has.
void op_nodeson(Interp& I) {
  const gk::Lines& l = linesOf(I.top(1))->lines;
  const Value& pts = I.top();
  const double tol = extentTolerance(l);
  gk::tick(Cost::Probe, gk::units(double(l.size()) * double(pts.len)));
  Value out = I.newArray(pts.len);
  for (uint32_t k = 0; k < pts.len; k++) {
    const Value& p = pts.elems()[k];
    if (p.type != T::Vec3) raise(Err::typecheck, "nodeson: point " + std::to_string(k) + " must be a 3D vector");
    out.elems()[k] = Value::Bool(gk::onLines(toV3(p), l, tol));
  }
  I.pop();
  I.top() = out;
}

// The artefact's faces that look into its capped solid (a vessel's inside) are left out of the
// coverage: an outer face's centre moved this far along its normal is outside the solid.
constexpr double kInnerOffset = 0.2;

const gk::Scene* solidOpt(Interp& I, const Value& o) {
  const Value* v = o.dict()->findName(intern("solid"));
  if (!v) return nullptr;
  if (v->type != T::Mesh) raise(Err::typecheck, "coverage: /solid must be a mesh");
  return &sceneOf(I, *v);
}

// lines mesh << /reach /cap (/solid) >> coverage → << /share /max_mm /worst /area_mm2
// /covered_mm2 /inner_mm2 >>
void op_coverage(Interp& I) {
  const Value& o = I.top();
  const double reach = num(o, "reach", "coverage"), cap = num(o, "cap", "coverage");
  if (!(reach > 0) || !(cap > 0)) raise(Err::rangecheck, "coverage: /reach and /cap must be positive");
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  const gk::Lines& l = linesOf(I.top(2))->lines;
  const gk::Scene* solid = solidOpt(I, o);
  gk::tick(Cost::Walk, m.F.size() + m.V.size());
  gk::tick(Cost::Item, l.size());
  gk::Coverage cv = kernel(Err::rangecheck, [&] { return gk::coverage(l, m, reach, cap, solid, kInnerOffset); });
  Value d = I.newDict(8);
  auto put = [&](const char* k, Value v) { d.dict()->put(Value::Name(intern(k)), v); };
  put("share", Value::Real(cv.area > 0 ? cv.coveredArea / cv.area : 0));
  put("max_mm", Value::Real(cv.maxDistance));
  put("worst", fromV3(cv.worst));
  put("area_mm2", Value::Real(cv.area));
  put("covered_mm2", Value::Real(cv.coveredArea));
  put("inner_mm2", Value::Real(cv.innerArea));
  I.pop(2);
  I.top() = d;
}

// lines mesh << /limits [l ...] (/solid) >> coveragebands → [mesh ...]: the mesh's triangles by
// the distance from their centre to the nearest centre line: band k holds those up to limit k
// (and past the previous one), the next band those past every limit, the last the inner faces.
void op_coveragebands(Interp& I) {
  const Value& lim = need(I.top(), "limits", tm::ARR, "coveragebands");
  std::vector<double> limits;
  for (uint32_t k = 0; k < lim.len; k++) {
    if (!lim.elems()[k].isNum()) raise(Err::typecheck, "coveragebands: the limits must be numbers");
    limits.push_back(lim.elems()[k].num());
  }
  if (limits.empty()) raise(Err::rangecheck, "coveragebands: give at least one limit");
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  const gk::Lines& l = linesOf(I.top(2))->lines;
  const gk::Scene* solid = solidOpt(I, I.top());
  gk::tick(Cost::Walk, m.F.size() + m.V.size());
  gk::tick(Cost::Item, l.size());
  const double cap = 2 * *std::max_element(limits.begin(), limits.end()) + 1;
  gk::Coverage cv = kernel(Err::rangecheck, [&] { return gk::coverage(l, m, limits[0], cap, solid, kInnerOffset); });
  std::vector<gk::Mesh> bands(limits.size() + 2);
  std::vector<std::unordered_map<uint32_t, uint32_t>> maps(bands.size());
  for (size_t f = 0; f < m.F.size(); f++) {
    size_t b = 0;
    if (cv.faceDistance[f] < 0)
      b = limits.size() + 1;
    else
      while (b < limits.size() && cv.faceDistance[f] > limits[b]) b++;
    std::array<uint32_t, 3> t{};
    for (int c = 0; c < 3; c++) {
      auto [it, fresh] = maps[b].try_emplace(m.F[f][c], uint32_t(bands[b].V.size()));
      if (fresh) bands[b].V.push_back(m.V[m.F[f][c]]);
      t[c] = it->second;
    }
    bands[b].F.push_back(t);
  }
  Value out = I.newArray(bands.size());
  for (size_t b = 0; b < bands.size(); b++) out.elems()[b] = newMesh(I, std::move(bands[b]));
  I.pop(2);
  I.top() = out;
}

// lines mesh << /limit /most (/solid /mm) >> unsupported → [p ...]: centres of outer faces farther
// than limit from every segment, farthest first, no two within limit/2, at most most; with
// /mm true each is [p d], d its distance from the nearest segment.
void op_unsupported(Interp& I) {
  const Value& o = I.top();
  const double limit = num(o, "limit", "unsupported"), most = num(o, "most", "unsupported");
  if (!(limit > 0) || !(most >= 1)) raise(Err::rangecheck, "unsupported: /limit must be positive, /most at least 1");
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  const gk::Lines& l = linesOf(I.top(2))->lines;
  const gk::Scene* solid = solidOpt(I, o);
  gk::tick(Cost::Walk, m.F.size() + m.V.size());
  gk::tick(Cost::Item, l.size());
  const Value* mm = o.dict()->findName(intern("mm"));
  if (mm && mm->type != T::Bool) raise(Err::typecheck, "unsupported: /mm must be true or false");
  const bool withMm = mm && mm->b;
  std::vector<double> dist;
  std::vector<gk::V3> pts = kernel(Err::rangecheck, [&] {
    return gk::unsupportedPoints(l, m, limit, 0.5 * limit, size_t(most), solid, kInnerOffset, &dist);
  });
  Value out = I.newArray(pts.size());
  for (size_t k = 0; k < pts.size(); k++) {
    if (!withMm) {
      out.elems()[k] = fromV3(pts[k]);
      continue;
    }
    Value pair = I.newArray(2);  // with /mm true: [p d]
    pair.elems()[0] = fromV3(pts[k]);
    pair.elems()[1] = Value::Real(dist[k]);
    out.elems()[k] = pair;
  }
  I.pop(2);
  I.top() = out;
}

// lines artefact [p ...] options feelers → lines info: struts from the half's nodes towards the
// points (options /lo /hi /step /keep /radius /reach /within, /goal /pull /side /bends); see gk::feelers.
void op_feelers(Interp& I) {
  const Value& o = I.top();
  const char* what = "feelers";
  gk::FeelerOptions opt;
  latticeOpts(o, what, opt.box, opt.h, opt.keep);
  opt.radius = num(o, "radius", what);
  opt.reach = num(o, "reach", what);
  opt.within = num(o, "within", what);
  if (o.dict()->findName(intern("goal"))) opt.goal = num(o, "goal", what);
  if (o.dict()->findName(intern("bends"))) opt.bends = need(o, "bends", tm::BOOL, what).b;
  std::vector<gk::V3> pts;
  const Value& pv = I.top(1);
  for (uint32_t k = 0; k < pv.len; k++) {
    if (pv.elems()[k].type != T::Vec3) raise(Err::typecheck, "feelers: the points must be 3D vectors");
    pts.push_back(toV3(pv.elems()[k]));
  }
  if (const Value* pu = o.dict()->findName(intern("pull"))) {
    // [solid dir d]: the half's demoulding, as demould takes it
    if (pu->type != T::Array || pu->len != 3 || pu->elems()[0].type != T::Mesh || pu->elems()[1].type != T::Vec3 ||
        !pu->elems()[2].isNum())
      raise(Err::typecheck, "feelers: /pull must be [solid dir d]");
    const double d = pu->elems()[2].num();
    if (!(d > 0) || !std::isfinite(d)) raise(Err::rangecheck, "feelers: /pull's d must be a positive number of mm");
    opt.pull = &shadowOf(I, pu->elems()[0], gk::normalized(toV3(pu->elems()[1])), d);
    opt.other = &shadowOf(I, pu->elems()[0], -gk::normalized(toV3(pu->elems()[1])), d);
  }
  if (const Value* sd = o.dict()->findName(intern("side"))) {
    // [point normal]: the half lies where dot(x - point, normal) <= 0
    if (sd->type != T::Array || sd->len != 2 || sd->elems()[0].type != T::Vec3 || sd->elems()[1].type != T::Vec3)
      raise(Err::typecheck, "feelers: /side must be [point normal]");
    opt.sided = true;
    opt.sidePoint = toV3(sd->elems()[0]);
    opt.sideNormal = toV3(sd->elems()[1]);
    if (!(gk::norm(opt.sideNormal) > 0) || !std::isfinite(gk::norm(opt.sideNormal)))
      raise(Err::rangecheck, "feelers: /side's normal must be a non-zero vector");
    opt.sideNormal = gk::normalized(opt.sideNormal);
  }
  if (const Value* ac = o.dict()->findName(intern("across"))) {
    // [[p ...] r]: across the plane, keeping r off each p seen along the normal
    if (!opt.sided) raise(Err::rangecheck, "feelers: /across needs /side (the parting plane they may cross)");
    if (ac->type != T::Array || ac->len != 2 || ac->elems()[0].type != T::Array || !ac->elems()[1].isNum())
      raise(Err::typecheck,
            "feelers: /across must be [[p ...] r] (the pins' sites and the distance to keep from them)");
    opt.across = true;
    opt.avoidRadius = ac->elems()[1].num();
    if (!(opt.avoidRadius >= 0) || !std::isfinite(opt.avoidRadius))
      raise(Err::rangecheck, "feelers: /across's r must be 0 or more mm");
    const Value& av = ac->elems()[0];
    for (uint32_t k = 0; k < av.len; k++) {
      if (av.elems()[k].type != T::Vec3) raise(Err::typecheck, "feelers: /across's points must be 3D vectors");
      opt.avoid.push_back(toV3(av.elems()[k]));
    }
  }
  const gk::Scene& sc = sceneOf(I, I.top(2));
  const gk::Lines& l = linesOf(I.top(3))->lines;
  gk::tick(Cost::Item, l.size());
  gk::tick(Cost::Heavy, 2 * pts.size());
  gk::FeelerStats st;
  gk::Lines f = kernel(Err::rangecheck, [&] { return gk::feelers(l, sc, pts, opt, &st); });
  Value info = newReport(I, 10,
                         {{"points", st.points},
                          {"added", st.added},
                          {"near", st.near},
                          {"bent", st.bent},
                          {"no_node", st.noNode},
                          {"blocked", st.blocked},
                          {"undercut", st.undercut},
                          {"across", st.across},
                          {"enclosed", st.enclosed}});
  // per point, what came of it
  static const char* const kOutcome[] = {"reached",  "near",   "no start", "no straight feeler",
                                         "undercut", "across", "enclosed"};
  Value why = I.newArray(st.outcome.size());
  for (size_t k = 0; k < st.outcome.size(); k++) why.elems()[k] = I.newString(kOutcome[st.outcome[k]]);
  info.dict()->put(Value::Name(intern("outcomes")), why);
  I.pop(2);
  I.top(1) = newLines(I, std::move(f));
  I.top() = info;
}

// string bedsize → [x y z]: a printer's bed as "250x210x210" (mm), each a positive number.
void op_bedsize(Interp& I) {
  std::string t(I.top().sv());
  double v[3];
  size_t pos = 0;
  for (int k = 0; k < 3; k++) {
    size_t end = k < 2 ? t.find('x', pos) : t.size();
    if (end == std::string::npos) raise(Err::rangecheck, "a bed is three sizes in mm as 250x210x210, not '" + t + "'");
    std::string part = t.substr(pos, end - pos);
    char* stop = nullptr;
    v[k] = part.empty() ? 0 : std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop || !(v[k] > 0) || !std::isfinite(v[k]) || v[k] > 1e5)
      raise(Err::rangecheck, "a bed is three sizes in mm as 250x210x210, not '" + t + "'");
    pos = end + 1;
  }
  Value a = I.newArray(3);
  for (int k = 0; k < 3; k++) a.elems()[k] = Value::Real(v[k]);
  I.top() = a;
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(packOps, "packaging",
  {"turnmesh", "mesh up → mesh",
   "Turns the mesh so that its axis up (x, y, z, -x, -y or -z) points along +z (a proper rotation about the origin).",
   op_turnmesh, 2, 1, {tm::MESH, tm::STRNAME}, Cost::Item},
  {"turnof", "up → [row row row]", "The rotation turnmesh applies for up, as three rows.", op_turnof, 1, 1,
   {tm::STRNAME}, Cost::Call},
  {"footprint", "mesh band → mm2",
   "Area of the convex hull (in xy) of the vertices within band mm of the lowest z: what the mesh stands on.",
   op_footprint, 2, 1, {tm::MESH, tm::NUM}, Cost::Item},
  {"pinsites", "below above artefact options → [[q below above blocker] ...]",
   "Registration pin places on the parting plane (options /plane /lo /hi /step /keep /minrun /minpin /count /block "
     "/pad /pin, /pull for a bed's cut), keyed, and the summit's blocking pads: no turn of the summit seats but one.",
   op_pinsites, 4, 1, {tm::LINES, tm::LINES, tm::MESH, tm::DICT}, Cost::Walk},
  {"nodeson", "lines [p ...] → [bool ...]",
   "Which points lie on a segment of the lines (within 1e-6 of their extent): which lattice nodes a half still has.",
   op_nodeson, 2, 1, {tm::LINES, tm::ARR}, Cost::Probe},
  {"coverage", "lines mesh options → dict",
   "How the struts cover the mesh (options /reach /cap, /solid to leave out faces looking into it): /share of the "
     "outer area within reach of a centre line, /max_mm the largest distance (capped), /worst where.",
   op_coverage, 3, 1, {tm::LINES, tm::MESH, tm::DICT}, Cost::Walk},
  {"coveragebands", "lines mesh options → [mesh ...]",
   "The mesh's triangles in bands by the distance from their centre to the nearest centre line (options /limits [l "
     "...], /solid): up to each limit, past them all, inner faces.",
   op_coveragebands, 3, 1, {tm::LINES, tm::MESH, tm::DICT}, Cost::Walk},
  {"unsupported", "lines mesh options → [p ...]",
   "Centres of outer faces farther than /limit from every centre line, farthest first, thinned to limit/2 apart, at "
     "most /most (options, /solid as coverage; /mm true: each [p d], with its distance).",
   op_unsupported, 3, 1, {tm::LINES, tm::MESH, tm::DICT}, Cost::Walk},
  {"feelers", "lines artefact [p ...] options → lines info",
   "Extra struts from the half's nodes towards unsupported points, stopping radius + clearance off the artefact, "
     "clear of other struts (options /lo /hi /step /keep /radius /reach /within, /goal: failing one within reach, one "
     "whose axis comes within goal of the point; /pull [solid dir d] to end them where demould would cut them; /side "
     "[point normal] to keep them where dot(x - point, normal) <= 0; with /pull, where no straight one holds a point, one "
     "with a bend may, /bends false for none; /across [[p ...] r] with /side: they may reach past the plane, from starts "
     "2 radius + 0.05 on its side, passing no p nearer than r seen along the normal).",
   op_feelers, 4, 2, {tm::LINES, tm::MESH, tm::ARR, tm::DICT}, Cost::Heavy},
  {"bedsize", "string → [x y z]", "A printer's bed given as 250x210x210 (mm): three positive sizes.", op_bedsize, 1, 1,
   {tm::STR}, Cost::Call},
  {"padclear", "lines [pad ...] gap → lines",
   "Cuts out of the lines what comes nearer a pad (a lines value) than its radius, their own and gap, but for lines "
     "that join the pad at one of its ends.",
   op_padclear, 3, 1, {tm::LINES, tm::ARR, tm::NUM}, Cost::Probe},
  {"addpin", "half options → half info",
   "Builds a pin (or with /socket true a socket) into a half's flat face in the plane; options /point /out /axis "
     "/centre /apothem /height /chamfer /sides /margin.",
   op_addpin, 2, 2, {tm::MESH, tm::DICT}, Cost::Walk},
);
// clang-format on

}  // namespace gml
