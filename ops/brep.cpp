// brep.cpp: GML's B-rep words: Euler operators, navigation and queries on half-edges (GML's
// "edges"), brepinfo, and brep2mesh for the mesh operators. As in GML, the words that make a new
// shell from points (makeVEFS, poly2doubleface) build into the current B-rep; every other word
// works on the B-rep its edges belong to. Edges are values holding their B-rep, so the collector
// keeps a B-rep while any of its edges is reachable.
#include "brepvalues.h"

namespace gml {

std::string BrepObj::describe() const {
  return "-brep" + std::to_string(id) + ":" + std::to_string(b.faces()) + " faces-";
}

// print.cpp's form of an edge: its half-edge number and its B-rep's.
std::string describeEdge(const Value& v) {
  return "-edge:" + std::to_string(v.ref.off) + "@brep" + std::to_string(brepOf(v)->id) + "-";
}

BrepObj* newBrepObj(Interp& I) {
  static uint32_t counter = 0;
  BrepObj* o = I.make<BrepObj>();
  o->id = ++counter;
  return o;
}

BrepObj* currentBrep(Interp& I) {
  for (const Value& r : I.roots)
    if (r.type == T::Brep) return brepOf(r);
  BrepObj* o = newBrepObj(I);
  I.roots.push_back(Value::Ref(T::Brep, o));
  return o;
}

void setCurrentBrep(Interp& I, BrepObj* o) {
  for (Value& r : I.roots)
    if (r.type == T::Brep) {
      r = Value::Ref(T::Brep, o);
      return;
    }
  I.roots.push_back(Value::Ref(T::Brep, o));
}

int edgeArg(const Value& v) {
  int e = int(v.ref.off);
  kernel(Err::rangecheck, [&] { brepOf(v)->b.check(e); });
  return e;
}

int edgeIn(const Value& v, const BrepObj* o) {
  if (brepOf(v) != o) raise(Err::rangecheck, "the edges belong to different B-reps");
  return edgeArg(v);
}

gk::V3 pointArg(const Value& v, const char* what) {
  if (!v.isVec()) raise(Err::typecheck, std::string(what) + " must be a vector, not " + typeWord(v));
  gk::V3 p = toV3(v);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    raise(Err::rangecheck, std::string(what) + " is not finite");
  return p;
}

// Growth of a B-rep: a make adds a few dozen bytes; charged so --max-memory and the collector see it.
void chargeMake(Interp& I) {
  I.checkAlloc(128);
  I.heap.account(128);
}

namespace {

// ---------------------------------------------------------------- B-reps

void op_newbrep(Interp& I) {
  BrepObj* o = newBrepObj(I);
  setCurrentBrep(I, o);
  I.push(Value::Ref(T::Brep, o));
}

void op_currentbrep(Interp& I) { I.push(Value::Ref(T::Brep, currentBrep(I))); }

void op_setbrep(Interp& I) {
  setCurrentBrep(I, brepOf(I.top()));
  I.pop();
}

void op_brepinfo(Interp& I) {
  const gk::Brep& b = brepOf(I.top())->b;
  gk::tick(b.slots());
  std::string why;
  bool ok = b.valid(&why);
  Value d = I.newDict(12);
  auto put = [&](const char* k, Value v) { d.dict()->put(Value::Name(intern(k)), v); };
  put("faces", Value::Int(int64_t(b.faces())));
  put("rings", Value::Int(int64_t(b.rings())));
  put("vertices", Value::Int(int64_t(b.vertices())));
  put("edges", Value::Int(int64_t(b.edges())));
  put("halfedges", Value::Int(int64_t(2 * b.edges())));
  put("shells", Value::Int(int64_t(b.shells())));
  put("genus", Value::Int(ok ? int64_t(b.genus()) : -1));
  put("valid", Value::Bool(ok));
  if (!ok) put("problem", I.newString(why));
  I.top() = d;
}

void op_brep2mesh(Interp& I) {
  const gk::Brep& b = brepOf(I.top())->b;
  gk::tick(b.slots());
  gk::Mesh m = b.toMesh();
  I.top() = newMesh(I, std::move(m));
}

// ---------------------------------------------------------------- Euler operators

void op_makeVEFS(Interp& I) {
  gk::V3 p0 = pointArg(I.top(1), "the first point"), p1 = pointArg(I.top(), "the second point");
  chargeMake(I);
  BrepObj* o = currentBrep(I);
  int e = o->b.makeVEFS(p0, p1);
  I.pop();
  I.top() = edgeValue(o, e);
}

void op_makeEVone(Interp& I) {
  BrepObj* o = brepOf(I.top(1));
  int e = edgeArg(I.top(1));
  gk::V3 p = pointArg(I.top(), "the point");
  chargeMake(I);
  int n = kernel(Err::rangecheck, [&] { return o->b.makeEVone(e, p); });
  chargeWalk(o->b);
  I.pop();
  I.top() = edgeValue(o, n);
}

void op_makeEV(Interp& I) {
  BrepObj* o = brepOf(I.top(2));
  int e0 = edgeArg(I.top(2)), e1 = edgeIn(I.top(1), o);
  gk::V3 p = pointArg(I.top(), "the point");
  chargeMake(I);
  int n = kernel(Err::rangecheck, [&] { return o->b.makeEV(e0, e1, p); });
  chargeWalk(o->b);
  I.pop(2);
  I.top() = edgeValue(o, n);
}

// e0 e1 → e, for the operators taking two edges of one B-rep and giving one.
template <int (gk::Brep::*F)(int, int)>
void twoEdges(Interp& I) {
  BrepObj* o = brepOf(I.top(1));
  int e0 = edgeArg(I.top(1)), e1 = edgeIn(I.top(), o);
  chargeMake(I);
  int n = kernel(Err::rangecheck, [&] { return (o->b.*F)(e0, e1); });
  chargeWalk(o->b);
  I.pop();
  I.top() = edgeValue(o, n);
}

template <void (gk::Brep::*F)(int)>
void oneEdgeKill(Interp& I) {
  BrepObj* o = brepOf(I.top());
  int e = edgeArg(I.top());
  kernel(Err::rangecheck, [&] { (o->b.*F)(e); });
  chargeWalk(o->b);
  I.pop();
}

void op_killEmakeR(Interp& I) {
  BrepObj* o = brepOf(I.top());
  int e = edgeArg(I.top());
  chargeMake(I);
  int r = kernel(Err::rangecheck, [&] { return o->b.killEmakeR(e); });
  chargeWalk(o->b);
  I.top() = edgeValue(o, r);
}

void op_killFmakeRH(Interp& I) {
  BrepObj* o = brepOf(I.top(1));
  int e0 = edgeArg(I.top(1)), e1 = edgeIn(I.top(), o);
  kernel(Err::rangecheck, [&] { o->b.killFmakeRH(e0, e1); });
  chargeWalk(o->b);
  I.pop(2);
}

template <void (gk::Brep::*F)(int, gk::V3)>
void moveOp(Interp& I) {
  BrepObj* o = brepOf(I.top(1));
  int e = edgeArg(I.top(1));
  gk::V3 p = pointArg(I.top(), "the point or offset");
  kernel(Err::rangecheck, [&] { (o->b.*F)(e, p); });
  chargeWalk(o->b);
  I.pop(2);
}

// ---------------------------------------------------------------- navigation and queries

template <int (gk::Brep::*F)(int) const>
void navigate(Interp& I) {
  BrepObj* o = brepOf(I.top());
  int e = edgeArg(I.top());
  int n = kernel(Err::rangecheck, [&] { return (o->b.*F)(e); });
  chargeWalk(o->b);
  I.top() = edgeValue(o, n);
}

void op_edgemate(Interp& I) { I.top() = edgeValue(brepOf(I.top()), edgeArg(I.top()) ^ 1); }

void op_faceplane(Interp& I) {
  const gk::Brep& b = brepOf(I.top())->b;
  int e = edgeArg(I.top());
  gk::V3 n = kernel(Err::undefinedresult, [&] { return b.faceNormal(e); });
  chargeWalk(b);
  I.top() = fromV3(n);
  I.push(Value::Real(-gk::dot(n, b.vertexPos(e))));
}

// A query that walks the B-rep from the edge on top and replaces it with the answer, f(b, e).
template <class F>
void walkQuery(Interp& I, F f) {
  const gk::Brep& b = brepOf(I.top())->b;
  Value r = f(b, edgeArg(I.top()));
  chargeWalk(b);
  I.top() = r;
}

void op_facemidpoint(Interp& I) {
  walkQuery(I, [](const gk::Brep& b, int e) { return fromV3(b.faceMidpoint(e)); });
}

void op_facedegree(Interp& I) {
  walkQuery(I, [](const gk::Brep& b, int e) { return Value::Int(b.faceDegree(e)); });
}

void op_facenormal(Interp& I) {
  walkQuery(I, [](const gk::Brep& b, int e) {
    return fromV3(kernel(Err::undefinedresult, [&] { return b.faceNormal(e); }));
  });
}

void op_vertexpos(Interp& I) {
  const gk::Brep& b = brepOf(I.top())->b;
  I.top() = fromV3(b.vertexPos(edgeArg(I.top())));
}

void op_valence(Interp& I) {
  walkQuery(I, [](const gk::Brep& b, int e) { return Value::Int(b.valence(e)); });
}

void op_isBaseface(Interp& I) {
  const gk::Brep& b = brepOf(I.top())->b;
  I.top() = Value::Bool(b.isBaseface(edgeArg(I.top())));
}

void op_isValidEdge(Interp& I) {
  const Value& v = I.top();
  I.top() = Value::Bool(brepOf(v)->b.alive(int(v.ref.off)));
}

void op_sameFace(Interp& I) {
  const gk::Brep& b = brepOf(I.top(1))->b;
  int e0 = edgeArg(I.top(1)), e1 = edgeIn(I.top(), brepOf(I.top(1)));
  I.pop();
  I.top() = Value::Bool(b.halfedges()[e0].face == b.halfedges()[e1].face);
}

void op_sameVertex(Interp& I) {
  const gk::Brep& b = brepOf(I.top(1))->b;
  int e0 = edgeArg(I.top(1)), e1 = edgeIn(I.top(), brepOf(I.top(1)));
  I.pop();
  I.top() = Value::Bool(b.halfedges()[e0].vert == b.halfedges()[e1].vert);
}

void op_sameEdge(Interp& I) {
  int e0 = edgeArg(I.top(1)), e1 = edgeIn(I.top(), brepOf(I.top(1)));
  I.pop();
  I.top() = Value::Bool((e0 >> 1) == (e1 >> 1));
}

}  // namespace

constexpr uint32_t PT = tm::VEC;

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(brepOps, "B-rep (Euler operators)",
  {"newbrep", "→ brep",
   "Makes a new, empty B-rep and makes it current (makeVEFS and poly2doubleface build into the current one).",
   op_newbrep, 0, 1, {}, Cost::Call},
  {"currentbrep", "→ brep", "The current B-rep (one is made on first use).", op_currentbrep, 0, 1, {}, Cost::Call},
  {"setbrep", "brep →", "Makes a B-rep current.", op_setbrep, 1, 0, {tm::BREP}, Cost::Call},
  {"brepinfo", "brep|edge → dict",
   "Counts and checks: faces (base faces), rings, vertices, edges, halfedges, shells, genus, valid (every link, loop, "
     "ring and Euler-Poincaré per shell).",
   op_brepinfo, 1, 1, {tm::BREP | tm::EDGE}, Cost::Probe},
  {"brep2mesh", "brep|edge → mesh",
   "Triangulates every face with its rings (holes) into a mesh, sharing vertices: savemesh, meshinfo and the frame "
     "stages take it.",
   op_brep2mesh, 1, 1, {tm::BREP | tm::EDGE}, Cost::Walk},
  {"makeVEFS", "p0 p1 → e",
   "Make vertex, edge, face, shell: a new shell of one edge from p0 to p1 in the current B-rep; e runs from p1 to p0.",
   op_makeVEFS, 2, 1, {PT, PT}, Cost::Probe},
  {"makeEVone", "e p → e'",
   "Make edge and vertex: a new vertex at p joined to e's vertex inside e's face; e' runs from p to e's vertex.",
   op_makeEVone, 2, 1, {tm::EDGE, PT}, Cost::Probe},
  {"makeEV", "e0 e1 p → e'",
   "Make edge and vertex: splits the vertex e0 and e1 start at; e0 up to e1 (round the vertex) move to a new vertex "
     "at p, joined by e'.",
   op_makeEV, 3, 1, {tm::EDGE, tm::EDGE, PT}, Cost::Probe},
  {"makeEF", "e0 e1 → e",
   "Make edge and face: joins the vertices of e0 and e1 (on one face) by an edge, splitting the face; e is on the new "
     "face, from e1's vertex to e0's.",
   twoEdges<&gk::Brep::makeEF>, 2, 1, {tm::EDGE, tm::EDGE}, Cost::Probe},
  {"makeEkillR", "ering eface → e",
   "Make edge, kill ring: joins a ring to its face by an edge from ering's vertex to eface's.",
   twoEdges<&gk::Brep::makeEkillR>, 2, 1, {tm::EDGE, tm::EDGE}, Cost::Probe},
  {"makeFkillRH", "ering →", "Make face, kill ring and hole: the ring becomes a face of its own.",
   oneEdgeKill<&gk::Brep::makeFkillRH>, 1, 0, {tm::EDGE}, Cost::Probe},
  {"killVEFS", "e →", "Kills a shell of one edge, its two vertices and its face (undoes makeVEFS).",
   oneEdgeKill<&gk::Brep::killVEFS>, 1, 0, {tm::EDGE}, Cost::Probe},
  {"killEV", "e →", "Kills e's edge and e's vertex, joining the vertex to e's other end (undoes makeEV).",
   oneEdgeKill<&gk::Brep::killEV>, 1, 0, {tm::EDGE}, Cost::Probe},
  {"killEF", "e →", "Kills e's edge and e's face, joining the face to the one on the other side (undoes makeEF).",
   oneEdgeKill<&gk::Brep::killEF>, 1, 0, {tm::EDGE}, Cost::Probe},
  {"killEmakeR", "e → ering",
   "Kills an edge with one face on both sides, splitting its loop into the face and a ring (undoes makeEkillR).",
   op_killEmakeR, 1, 1, {tm::EDGE}, Cost::Probe},
  {"killFmakeRH", "eface ebase →", "Kills eface's face, making it a ring (a hole) of ebase's face (undoes makeFkillRH).",
   op_killFmakeRH, 2, 0, {tm::EDGE, tm::EDGE}, Cost::Probe},
  {"moveV", "e p →", "Moves e's vertex to p.", moveOp<&gk::Brep::moveV>, 2, 0, {tm::EDGE, PT}, Cost::Probe},
  {"moveE", "e v →", "Moves both vertices of e's edge by v.", moveOp<&gk::Brep::moveE>, 2, 0, {tm::EDGE, PT},
   Cost::Probe},
  {"moveF", "e v →", "Moves every vertex of e's face by v.", moveOp<&gk::Brep::moveF>, 2, 0, {tm::EDGE, PT},
   Cost::Probe},
  {"edgemate", "e → e'", "The other half-edge of e's edge (on the face across it).", op_edgemate, 1, 1, {tm::EDGE},
   Cost::Probe},
  {"faceCCW", "e → e'", "The next edge round e's face, counter-clockwise seen from outside.",
   navigate<&gk::Brep::faceCCW>, 1, 1, {tm::EDGE}, Cost::Probe},
  {"faceCW", "e → e'", "The previous edge round e's face.", navigate<&gk::Brep::faceCW>, 1, 1, {tm::EDGE}, Cost::Probe},
  {"vertexCW", "e → e'", "The next edge leaving e's vertex, clockwise seen from outside (edgemate faceCCW).",
   navigate<&gk::Brep::vertexCW>, 1, 1, {tm::EDGE}, Cost::Probe},
  {"vertexCCW", "e → e'", "The previous edge leaving e's vertex (faceCW edgemate).", navigate<&gk::Brep::vertexCCW>, 1,
   1, {tm::EDGE}, Cost::Probe},
  {"baseface", "e → e'", "An edge of the base face of e's loop (e's own face unless e is on a ring).",
   navigate<&gk::Brep::baseface>, 1, 1, {tm::EDGE}, Cost::Probe},
  {"nextring", "e → e'", "An edge of the next ring of e's base face, or of the base face after the last ring.",
   navigate<&gk::Brep::nextring>, 1, 1, {tm::EDGE}, Cost::Probe},
  {"isBaseface", "e → bool", "Whether e's loop is a face rather than a ring.", op_isBaseface, 1, 1, {tm::EDGE},
   Cost::Probe},
  {"isValidEdge", "e → bool", "Whether e is still an edge of its B-rep (not killed).", op_isValidEdge, 1, 1, {tm::EDGE},
   Cost::Probe},
  {"sameFace", "e0 e1 → bool", "Whether the two edges are on one loop.", op_sameFace, 2, 1, {tm::EDGE, tm::EDGE},
   Cost::Probe},
  {"sameVertex", "e0 e1 → bool", "Whether the two edges start at one vertex.", op_sameVertex, 2, 1, {tm::EDGE, tm::EDGE},
   Cost::Probe},
  {"sameEdge", "e0 e1 → bool", "Whether the two are halves of one edge.", op_sameEdge, 2, 1, {tm::EDGE, tm::EDGE},
   Cost::Probe},
  {"facenormal", "e → n", "The unit normal of e's face (Newell's, right-handed round the loop).", op_facenormal, 1, 1,
   {tm::EDGE}, Cost::Probe},
  {"faceplane", "e → n d", "The plane of e's face: points x on it have n·x + d = 0.", op_faceplane, 1, 2, {tm::EDGE},
   Cost::Probe},
  {"facemidpoint", "e → p", "The mean of the vertices of e's face.", op_facemidpoint, 1, 1, {tm::EDGE}, Cost::Probe},
  {"facedegree", "e → int", "The number of edges round e's face.", op_facedegree, 1, 1, {tm::EDGE}, Cost::Probe},
  {"vertexpos", "e → p", "The position of e's vertex (where e starts).", op_vertexpos, 1, 1, {tm::EDGE}, Cost::Probe},
  {"valence", "e → int", "The number of edges at e's vertex.", op_valence, 1, 1, {tm::EDGE}, Cost::Probe},
);
// clang-format on

}  // namespace gml
