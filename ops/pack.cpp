// pack.cpp: the packaging operators (issue 21): turnmesh turnof footprint pinsites nodeson addpin. Kernels in
// ops/kernel/orient.cpp and ops/kernel/pins.cpp; bodies pop, call and push.
#include "geomvalues.h"
#include "orient.h"
#include "pins.h"

namespace gml {
namespace {

const Value& need(const Value& d, const char* key, uint32_t types, const char* what) {
  const Value* v = d.dict()->findName(intern(key));
  if (!v) raise(Err::undefined, std::string(what) + ": the options have no /" + key);
  if (!(typeBit(*v) & types)) raise(Err::typecheck, std::string(what) + ": /" + key + " has the wrong type: " + typeWord(*v));
  return *v;
}
double num(const Value& d, const char* key, const char* what) { return need(d, key, tm::NUM, what).num(); }
gk::V3 vec(const Value& d, const char* key, const char* what) { return toV3(need(d, key, tm::VEC3, what)); }

std::string upWord(const Value& v) { return std::string(v.type == T::String ? v.sv() : nameStr(v.name)); }

// mesh up turnmesh → mesh: turned so that its axis up (x y z -x -y -z) points along +z.
void op_turnmesh(Interp& I) {
  gk::Turn t = kernel(Err::rangecheck, [&] { return gk::turnFor(upWord(I.top())); });
  chargeWork(I, 4.0 * double(meshOf(I.top(1))->mesh.V.size()));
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
  chargeWork(I, 16.0 * double(meshOf(I.top(1))->mesh.V.size()));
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
  opt.box.add(vec(o, "lo", what));
  opt.box.add(vec(o, "hi", what));
  opt.h = num(o, "step", what);
  opt.keep = num(o, "keep", what);
  opt.minRun = num(o, "minrun", what);
  opt.count = int(num(o, "count", what));
  WorkMeter w(I);
  const gk::Scene& sc = w.scene(I.top(1));
  const gk::Lines &below = linesOf(I.top(3))->lines, &above = linesOf(I.top(2))->lines;
  w.prepay(double(below.size() + above.size()) * 64.0);
  std::vector<gk::PinSite> s = kernel(Err::rangecheck, [&] {
    return gk::pinSites(below, above, sc, static_cast<PlaneObj*>(pl.ref.obj)->plane, opt);
  });
  w.done();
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

// half options addpin → half' info: a pin (or with /socket true a socket) built into the half's
// flat face in the plane. Options: /point /out /axis /centre /apothem /height /chamfer /sides
// /socket /margin.
void op_addpin(Interp& I) {
  const Value& o = I.top();
  const char* what = "addpin";
  const bool socket = need(o, "socket", tm::BOOL, what).b;
  gk::PinStats st;
  const gk::Mesh& half = meshOf(I.top(1))->mesh;
  chargeWork(I, 64.0 * double(half.F.size()));
  gk::Mesh m = kernel(Err::rangecheck, [&] {
    return gk::addPin(half, vec(o, "point", what), vec(o, "out", what), vec(o, "axis", what), vec(o, "centre", what),
                      num(o, "apothem", what), num(o, "height", what), num(o, "chamfer", what), int(num(o, "sides", what)),
                      socket, num(o, "margin", what), &st);
  });
  Value info = I.newDict(6);
  auto put = [&](const char* k, double v) { info.dict()->put(Value::Name(intern(k)), Value::Real(v)); };
  put("volume_mm3", st.volume);
  put("room_mm", st.room);
  info.dict()->put(Value::Name(intern("cap_triangles")), Value::Int(int64_t(st.capTriangles)));
  info.dict()->put(Value::Name(intern("fill_triangles")), Value::Int(int64_t(st.fillTriangles)));
  I.top(1) = newMesh(I, std::move(m));
  I.top() = info;
}

// lines [p ...] nodeson → [bool ...]: which points lie on a segment (within 1e-6 of the lines'
// extent), e.g. which lattice nodes a half still has.
void op_nodeson(Interp& I) {
  const gk::Lines& l = linesOf(I.top(1))->lines;
  const Value& pts = I.top();
  gk::Box b;
  for (auto& s : l) { b.add(s.a); b.add(s.b); }
  const double tol = b.empty() ? 0 : 1e-6 * std::max(1.0, gk::norm(b.max - b.min));
  chargeWork(I, 4.0 * double(l.size()) * double(pts.len));
  Value out = I.newArray(pts.len);
  for (uint32_t k = 0; k < pts.len; k++) {
    const Value& p = pts.elems()[k];
    if (p.type != T::Vec3) raise(Err::typecheck, "nodeson: point " + std::to_string(k) + " must be a 3D vector");
    out.elems()[k] = Value::Bool(gk::onLines(toV3(p), l, tol));
  }
  I.pop();
  I.top() = out;
}

}  // namespace

GML_TABLE(packOps, "packaging",
  {"turnmesh", "mesh up → mesh", "Turns the mesh so that its axis up (x, y, z, -x, -y or -z) points along +z (a proper rotation about the origin).", op_turnmesh, 2, 1, {tm::MESH, tm::STRNAME}},
  {"turnof", "up → [row row row]", "The rotation turnmesh applies for up, as three rows.", op_turnof, 1, 1, {tm::STRNAME}},
  {"footprint", "mesh band → mm2", "Area of the convex hull (in xy) of the vertices within band mm of the lowest z: what the mesh stands on.", op_footprint, 2, 1, {tm::MESH, tm::NUM}},
  {"pinsites", "below above artefact options → [[q below above blocker] ...]", "Registration pin places on the parting plane (options /plane /lo /hi /step /keep /minrun /count), keyed, and the summit's blocking pads: no turn of the summit seats but one.", op_pinsites, 4, 1, {tm::LINES, tm::LINES, tm::MESH, tm::DICT}},
  {"nodeson", "lines [p ...] → [bool ...]", "Which points lie on a segment of the lines (within 1e-6 of their extent): which lattice nodes a half still has.", op_nodeson, 2, 1, {tm::LINES, tm::ARR}},
  {"addpin", "half options → half info", "Builds a pin (or with /socket true a socket) into a half's flat face in the plane; options /point /out /axis /centre /apothem /height /chamfer /sides /margin.", op_addpin, 2, 2, {tm::MESH, tm::DICT}},
);

}  // namespace gml
