// modeling.cpp: GML's modelling words on the B-rep, under GML's own names: a polygon made a
// double face, a face extruded, two faces bridged, and the projections GML's models use. Each is
// a sequence of Euler operators, so the B-rep stays valid whatever the geometry.
#include "brepvalues.h"

namespace gml {
namespace {

// A polygon operand: an array of at least three distinct 2D or 3D points.
std::vector<gk::V3> polygonArg(const Value& a) {
  std::vector<gk::V3> pts;
  for (uint32_t i = 0; i < a.len; i++) pts.push_back(pointArg(a.elems()[i], "a polygon's point"));
  return pts;
}

void checkPolygon(const std::vector<gk::V3>& pts) {
  if (pts.size() < 3)
    raise(Err::rangecheck, "the polygon has " + std::to_string(pts.size()) + " points; it needs at least 3");
  for (size_t i = 0; i < pts.size(); i++)
    for (size_t j = i + 1; j < pts.size(); j++)
      if (pts[i].x == pts[j].x && pts[i].y == pts[j].y && pts[i].z == pts[j].z)
        raise(Err::rangecheck,
              "points " + std::to_string(i) + " and " + std::to_string(j) + " of the polygon are the same");
}

// [p0 .. pn-1] mode → e: a face on each side of the polygon; e is on the one the points run
// counter-clockwise round (its normal is the polygon's, right-handed), starting at p0.
void op_poly2doubleface(Interp& I) {
  std::vector<gk::V3> pts = polygonArg(I.top(1));
  double mode = I.top().num();
  if (mode != std::floor(mode) || mode < 0 || mode > 7) raise(Err::rangecheck, "the sharpness mode is 0 to 7");
  checkPolygon(pts);
  BrepObj* o = currentBrep(I);
  for (size_t i = 0; i < pts.size(); i++) chargeMake(I);
  gk::Brep& b = o->b;
  int n = kernel(Err::rangecheck, [&] {
    int e = b.makeVEFS(pts[0], pts[1]);
    int first = b.mate(e);
    for (size_t i = 2; i < pts.size(); i++) e = b.makeEVone(e, pts[i]);
    return b.faceCCW(b.makeEF(first, e));
  });
  chargeWalk(b);
  I.pop();
  I.top() = edgeValue(o, n);
}

// e dist sharp → e': a prism on e's face, dist along its normal; e' is on the far face.
void op_extrude(Interp& I) {
  BrepObj* o = brepOf(I.top(2));
  int edge = edgeArg(I.top(2));
  double dist = I.top(1).num();
  gk::Brep& b = o->b;
  gk::V3 vec = kernel(Err::undefinedresult, [&] { return b.faceNormal(edge); }) * dist;
  if (b.faceDegree(edge) < 2) raise(Err::rangecheck, "the face has fewer than two edges");
  for (int i = b.faceDegree(edge); i > 0; i--) chargeMake(I), chargeMake(I);
  int eEnd = kernel(Err::rangecheck, [&] {
    int e0 = b.makeEVone(edge, b.vertexPos(edge) + vec);
    int end = b.mate(e0);
    edge = b.faceCCW(edge);
    int left = b.faceDegree(end) + 1;  // a guard: the walk visits each edge of the face once
    do {
      if (--left < 0) throw gk::GeomError("the face's loop did not come round (extrude-simple)");
      int e1 = b.makeEVone(edge, b.vertexPos(edge) + vec);
      b.makeEF(e0, e1);
      e0 = e1;
      edge = b.faceCCW(edge);
    } while (edge != end);
    end = b.faceCCW(end);
    b.makeEF(e0, end);
    return end;
  });
  chargeWalk(b);
  I.pop(2);
  I.top() = edgeValue(o, eEnd);
}

// e1 e2 sharp → e: e1's face becomes a ring of e2's, and the ring is joined to it by a face per
// edge (a tube between two faces of equal degree, e1's vertex to e2's).
void op_bridgerings(Interp& I) {
  BrepObj* o = brepOf(I.top(2));
  int e1 = edgeArg(I.top(2)), e2 = edgeIn(I.top(1), o);
  gk::Brep& b = o->b;
  const auto& he = b.halfedges();
  int f1 = he[e1].face, f2 = he[e2].face;
  if (f1 == f2) raise(Err::rangecheck, "the two edges are on the same face");
  if (!b.isBaseface(e1) || !b.isBaseface(e2)) raise(Err::rangecheck, "an edge is on a ring, not a face");
  if (b.faceTable()[f1].nextRing >= 0 || b.faceTable()[f2].nextRing >= 0) raise(Err::rangecheck, "a face has rings");
  int d1 = b.faceDegree(e1), d2 = b.faceDegree(e2);
  if (d1 != d2)
    raise(Err::rangecheck, "the faces have " + std::to_string(d1) + " and " + std::to_string(d2) + " edges");
  for (int i = 0; i < d1; i++) chargeMake(I);
  int eb = kernel(Err::rangecheck, [&] {
    b.killFmakeRH(e1, e2);
    int ea = b.faceCW(b.makeEkillR(e1, e2));
    int x = b.faceCCW(e2);
    for (int left = d1; ea != e1; left--) {  // a guard: one face per edge of the ring
      if (left < 0) throw gk::GeomError("the ring did not come round (bridgerings-simple)");
      ea = b.faceCW(b.mate(b.makeEF(ea, x)));
      x = b.faceCCW(x);
    }
    return x;
  });
  chargeWalk(b);
  I.pop(2);
  I.top() = edgeValue(o, eb);
}

gk::V3 ptPlane(gk::V3 p, gk::V3 dir, gk::V3 n, double d) {
  double den = gk::dot(dir, n);
  if (den == 0) raise(Err::undefinedresult, "project_ptplane: the direction is parallel to the plane");
  return p + dir * ((-d - gk::dot(n, p)) / den);
}

void op_project_ptline(Interp& I) {
  gk::V3 p = toV3(I.top(2)), p0 = toV3(I.top(1)), p1 = toV3(I.top());
  gk::V3 t = p1 - p0;
  double l = gk::dot(t, t);
  if (l == 0) raise(Err::undefinedresult, "the line's two points are the same");
  I.pop(2);
  I.top() = fromV3(p0 + t * (gk::dot(p - p0, t) / l));
}

void op_project_ptplane(Interp& I) {
  gk::V3 q = ptPlane(toV3(I.top(3)), toV3(I.top(2)), toV3(I.top(1)), I.top().num());
  I.pop(3);
  I.top() = fromV3(q);
}

void op_project_polyplane(Interp& I) {
  std::vector<gk::V3> pts = polygonArg(I.top(3));
  gk::V3 dir = toV3(I.top(2)), n = toV3(I.top(1));
  double d = I.top().num();
  gk::tick(pts.size());
  I.checkAlloc(pts.size() * sizeof(Value));
  Value out = I.newArray(pts.size());
  for (size_t i = 0; i < pts.size(); i++) out.elems()[i] = fromV3(ptPlane(pts[i], dir, n, d));
  I.pop(3);
  I.top() = out;
}

// brep|edge n → brep': a new B-rep, n Catmull-Clark steps of the given one (OpenMesh).
void op_catmullclark(Interp& I) {
  const gk::Brep& b = brepOf(I.top(1))->b;
  int64_t n = I.top().i;
  if (n < 0 || n > 6) raise(Err::rangecheck, "the number of steps is 0 to 6");
  double faces = double(b.faces());
  for (int64_t k = 0; k < n; k++) faces *= 4;
  I.checkAlloc(size_t(faces) * 160);
  gk::tick(gk::units(faces));
  gk::Brep out = kernel(Err::rangecheck, [&] { return gk::catmullClark(b, int(n)); });
  BrepObj* o = newBrepObj(I);
  o->b = std::move(out);
  I.heap.account(o->bytes());
  I.pop();
  I.top() = Value::Ref(T::Brep, o);
}

// mesh n → mesh': OpenMesh's quadric decimater, down to about n triangles.
void op_decimate(Interp& I) {
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  int64_t n = I.top().i;
  if (n < 0) raise(Err::rangecheck, "the triangle count must not be negative");
  gk::tick(m.F.size());
  gk::Mesh out = kernel(Err::rangecheck, [&] { return gk::decimate(m, size_t(n)); });
  I.pop();
  I.top() = newMesh(I, std::move(out));
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(modelOps, "B-rep modelling",
  {"poly2doubleface", "[p] mode → e",
   "A polygon (3 or more distinct points) as a new shell of two faces back to back in the current B-rep; e starts at "
     "p0 on the face whose normal is the polygon's (right-handed). mode is GML's sharpness mode, 0 to 7 (sharpness does "
     "not change the shape here).",
   op_poly2doubleface, 2, 1, {tm::ARR, tm::NUM}, Cost::Probe},
  {"extrude-simple", "e dist sharp → e'",
   "Extrudes e's face by dist along its normal: a new face per edge round it; e' is on the moved face.", op_extrude, 3,
   1, {tm::EDGE, tm::NUM, tm::NUM | tm::BOOL}, Cost::Probe},
  {"bridgerings-simple", "e1 e2 sharp → e",
   "Joins two faces of equal degree by a tube: e1's face becomes a ring of e2's, joined to it by a face per edge, "
     "e1's vertex to e2's.",
   op_bridgerings, 3, 1, {tm::EDGE, tm::EDGE, tm::NUM | tm::BOOL}, Cost::Probe},
  {"catmullclark", "brep|edge n → brep'",
   "A new B-rep: n steps (0 to 6) of Catmull-Clark subdivision by OpenMesh, of a closed B-rep without rings.",
   op_catmullclark, 2, 1, {tm::BREP | tm::EDGE, tm::INT}, Cost::Node},
  {"decimate", "mesh n → mesh'",
   "OpenMesh's quadric decimater: the mesh simplified to about n triangles (it must be manifold).", op_decimate, 2, 1,
   {tm::MESH, tm::INT}, Cost::Heavy},
  {"project_ptline", "p p0 p1 → q", "The point of the line through p0 and p1 nearest p.", op_project_ptline, 3, 1,
   {tm::VEC, tm::VEC, tm::VEC}, Cost::Call},
  {"project_ptplane", "p dir n d → q", "Where the line from p along dir meets the plane n·x + d = 0.",
   op_project_ptplane, 4, 1, {tm::VEC, tm::VEC, tm::VEC, tm::NUM}, Cost::Call},
  {"project_polyplane", "[p] dir n d → [q]", "project_ptplane for every point of a polygon.", op_project_polyplane, 4, 1,
   {tm::ARR, tm::VEC, tm::VEC, tm::NUM}, Cost::Test},
);
// clang-format on

}  // namespace gml
