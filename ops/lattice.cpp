// lattice.cpp: the mission's operators on rays and lines: ray plane lines segments joinlines clip
// carve carvesegs erode erodestruts distanceto radii withradius fillradius tile gabriel split prism cast unionvolume
// unionvolumeat, and the table of the family, which also lists solids.cpp's solidify solidifyat keepconnected
// keeplargest clipmesh pastplane. Each works on the whole set at once in C++.
#include "geomvalues.h"
#include "lattice.h"
#include "lattice_ops.h"
#include "parallel.h"

namespace gml {
namespace {

// point vector → a ray or a plane (Obj's one field, {point, vector}); a zero vector is refused.
template <class Obj, T type, auto field>
void pointAndVector(Interp& I, const char* refusal) {
  gk::V3 p = toV3(I.top(1)), v = toV3(I.top());
  if (gk::norm(v) == 0) raise(Err::rangecheck, refusal);
  Obj* o = I.make<Obj>();
  o->*field = {p, v};
  I.pop();
  I.top() = Value::Ref(type, o);
}

void op_ray(Interp& I) { pointAndVector<RayObj, T::Ray, &RayObj::ray>(I, "a ray needs a non-zero direction"); }

void op_plane(Interp& I) { pointAndVector<PlaneObj, T::Plane, &PlaneObj::plane>(I, "a plane needs a non-zero normal"); }

// [[p q] ...] lines: segments from point pairs.
void op_lines(Interp& I) {
  const Value& a = I.top();
  gk::tick(a.len);
  gk::Lines l;
  l.reserve(a.len);
  for (uint32_t k = 0; k < a.len; k++) {
    const Value& p = a.elems()[k];
    if (p.type != T::Array || p.len < 2 || p.len > 4 || p.elems()[0].type != T::Vec3 || p.elems()[1].type != T::Vec3)
      raise(Err::typecheck,
            "element " + std::to_string(k) + " must be [(x,y,z) (x,y,z)], optionally with a radius or two");
    double r[2] = {0, 0};
    for (uint32_t j = 2; j < p.len; j++) {
      const Value& q = p.elems()[j];
      if (!q.isNum()) raise(Err::typecheck, "element " + std::to_string(k) + ": a radius must be a number");
      r[j - 2] = q.num();
      if (!(r[j - 2] >= 0) || !std::isfinite(r[j - 2]))
        raise(Err::rangecheck, "element " + std::to_string(k) + ": a radius must be 0 or more");
    }
    if (p.len == 3) r[1] = r[0];
    l.push_back({toV3(p.elems()[0]), toV3(p.elems()[1]), r[0], r[1]});
  }
  I.top() = newLines(I, std::move(l));
}

// The lines on top replaced by an array of pairs, [first(seg) second(seg)] for each segment
// (segments, radii).
template <class First, class Second>
void pairsOfLines(Interp& I, First first, Second second) {
  const gk::Lines& l = linesOf(I.top())->lines;
  gk::tick(l.size());
  Value out = I.newArray(l.size());
  for (size_t k = 0; k < l.size(); k++) {
    Value pair = I.newArray(2);
    pair.elems()[0] = first(l[k]);
    pair.elems()[1] = second(l[k]);
    out.elems()[k] = pair;
  }
  I.top() = out;
}

void op_segments(Interp& I) {
  pairsOfLines(
      I, [](const gk::Seg& s) { return fromV3(s.a); }, [](const gk::Seg& s) { return fromV3(s.b); });
}

void op_joinlines(Interp& I) {
  gk::Lines l = linesOf(I.top(1))->lines;
  const gk::Lines& b = linesOf(I.top())->lines;
  gk::tick(l.size() + b.size());
  l.insert(l.end(), b.begin(), b.end());
  I.pop();
  I.top() = newLines(I, std::move(l));
}

// With thousands-separators, for messages about big counts.
std::string grouped(uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(size_t(i), ",");
  return s;
}

void op_clip(Interp& I) {
  const Value& src = I.top(2);
  gk::V3 lo = toV3(I.top(1)), hi = toV3(I.top());
  // Each ray or line gives at most one segment: refuse a lattice over --max-struts (or one whose
  // lines alone would pass --max-memory) before clipping it, let alone carving or meshing it.
  const uint64_t projected = src.type == T::Lines ? linesOf(src)->lines.size() : src.len;
  const uint64_t limit = I.limits.maxStruts;
  if (projected > limit)
    throw Error{Err::limitcheck,
                "the lattice would have " + grouped(projected) + " struts, over the limit of " + grouped(limit) +
                    ": use a larger cell (-D cell=...) or fewer cells, or raise the limit with --max-struts N",
                true};
  const uint64_t bytes = projected * sizeof(gk::Seg);
  if (I.limits.maxMemory && I.memoryInUse() + bytes > I.limits.maxMemory)
    throw Error{Err::VMerror,
                "the lattice's " + grouped(projected) + " struts would take " + grouped(bytes >> 20) +
                    " MB, past --max-memory (" + grouped(I.limits.maxMemory >> 20) +
                    " MB): use a larger cell (-D cell=...)",
                true};
  gk::tick(projected);
  gk::Lines out;
  if (src.type == T::Lines) {
    out = gk::clip(linesOf(src)->lines, lo, hi);
  } else {
    std::vector<gk::Ray> rays;
    rays.reserve(src.len);
    for (uint32_t k = 0; k < src.len; k++) {
      const Value& r = src.elems()[k];
      if (r.type != T::Ray)
        raise(Err::typecheck, "element " + std::to_string(k) + " of the array must be a ray, got " + typeWord(r));
      rays.push_back(static_cast<RayObj*>(r.ref.obj)->ray);
    }
    out = gk::clip(rays, lo, hi);
  }
  I.pop(2);
  I.top() = newLines(I, std::move(out));
}

// carve (the paper's rule for whole lines: first to last hit) and carvesegs (per segment: the
// parts inside the closed mesh go, the crossings along its line counted and an odd count settled
// by inside tests, so a bond stands for itself and not for its whole grid line).
void carveOp(Interp& I, gk::CarveMode mode) {
  const gk::Scene& sc = sceneOf(I, I.top());
  gk::Lines out = kernel(Err::rangecheck, [&] { return gk::carve(linesOf(I.top(1))->lines, sc, mode); });
  I.pop();
  I.top() = newLines(I, std::move(out));
}
void op_carve(Interp& I) { carveOp(I, gk::CarveMode::Outer); }
void op_carvesegs(Interp& I) { carveOp(I, gk::CarveMode::Parity); }

// erode (lines mesh d: every point d from the surface) and erodestruts (lines mesh clearance:
// each segment clearance plus its own radius, ra at a to rb at b).
void erodeOp(Interp& I, bool ownRadius) {
  double d = I.top().num();
  if (!(d >= 0) || !std::isfinite(d))
    raise(Err::rangecheck, ownRadius ? "the clearance must be 0 or more" : "the erosion distance must be 0 or more");
  const gk::Scene& sc = sceneOf(I, I.top(1));
  gk::Lines out = kernel(Err::rangecheck, [&] { return gk::erode(linesOf(I.top(2))->lines, sc, d, 0, ownRadius); });
  I.pop(2);
  I.top() = newLines(I, std::move(out));
}
void op_erode(Interp& I) { erodeOp(I, false); }
void op_erodestruts(Interp& I) { erodeOp(I, true); }

// mesh point distanceto → d, mesh [points] distanceto → [d ...]: unsigned distance to the surface.
void op_distanceto(Interp& I) {
  const Value& q = I.top();
  if (q.type == T::Array)
    for (uint32_t k = 0; k < q.len; k++)
      if (q.elems()[k].type != T::Vec3)
        raise(Err::typecheck,
              "element " + std::to_string(k) + " must be a point (x,y,z), got " + typeWord(q.elems()[k]));
  const gk::Scene& sc = sceneOf(I, I.top(1));
  Value out;
  if (q.type == T::Vec3) {
    out = Value::Real(sc.distance(toV3(q)));  // the queries tick their own work
  } else {
    out = I.newArray(q.len);
    std::vector<double> d(q.len);
    gk::parallelFor(q.len, 256, [&](size_t lo, size_t hi, unsigned) {
      for (size_t k = lo; k < hi; k++) d[k] = sc.distance(toV3(q.elems()[k]));
    });
    for (uint32_t k = 0; k < q.len; k++) out.elems()[k] = Value::Real(d[k]);
  }
  I.pop();
  I.top() = out;
}

// lines radii → [[ra rb] ...]: each segment's end radii (0: unset).
void op_radii(Interp& I) {
  pairsOfLines(
      I, [](const gk::Seg& s) { return Value::Real(s.ra); }, [](const gk::Seg& s) { return Value::Real(s.rb); });
}

// lines r withradius → lines: every end's radius r (0 unsets them).
void op_withradius(Interp& I) {
  double r = I.top().num();
  if (!(r >= 0) || !std::isfinite(r)) raise(Err::rangecheck, "a radius must be 0 or more");
  gk::tick(linesOf(I.top(1))->lines.size());
  gk::Lines l = linesOf(I.top(1))->lines;
  for (gk::Seg& g : l) g.ra = g.rb = r;
  I.pop();
  I.top() = newLines(I, std::move(l));
}

// lines r fillradius → lines: every unset end's radius (0) becomes r; set ones stay.
void op_fillradius(Interp& I) {
  double r = I.top().num();
  if (!(r >= 0) || !std::isfinite(r)) raise(Err::rangecheck, "a radius must be 0 or more");
  gk::tick(linesOf(I.top(1))->lines.size());
  gk::Lines l = linesOf(I.top(1))->lines;
  for (gk::Seg& g : l) {
    if (g.ra == 0) g.ra = r;
    if (g.rb == 0) g.rb = r;
  }
  I.pop();
  I.top() = newLines(I, std::move(l));
}

// cell lo counts size tile → lines: the unit cell's struts in each cell of the box.
void op_tile(Interp& I) {
  const gk::Lines& cellStruts = linesOf(I.top(3))->lines;
  const gk::V3 lo = toV3(I.top(2)), n = toV3(I.top(1));
  const double c = I.top().num();
  if (!(c > 0) || !std::isfinite(c)) raise(Err::rangecheck, "the cell size must be a positive number");
  for (double v : {n.x, n.y, n.z})
    if (!(v >= 1) || v != std::floor(v) || v > 1e6)
      raise(Err::rangecheck, "the cell counts must be whole numbers from 1");
  const uint64_t projected = uint64_t(n.x) * uint64_t(n.y) * uint64_t(n.z) * cellStruts.size(),
                 limit = I.limits.maxStruts;
  if (projected > limit)
    throw Error{Err::limitcheck,
                "the lattice would have " + grouped(projected) + " struts, over the limit of " + grouped(limit) +
                    ": use a larger cell (-D cell=...) or fewer cells, or raise the limit with --max-struts N",
                true};
  I.checkMemory(size_t(projected * (sizeof(gk::Seg) + 64)));
  gk::tick(projected);  // a strut copied and deduplicated, charged before the work
  gk::Lines out = gk::tile(cellStruts, lo, int(n.x), int(n.y), int(n.z), c);
  I.pop(3);
  I.top() = newLines(I, std::move(out));
}

// [points] reach gabriel → lines: the Gabriel graph's edges (empty diametral ball) up to reach long.
void op_gabriel(Interp& I) {
  const Value& a = I.top(1);
  const double reach = I.top().num();
  if (!(reach > 0) || !std::isfinite(reach)) raise(Err::rangecheck, "the reach must be a positive number");
  std::vector<gk::V3> pts(a.len);
  for (uint32_t k = 0; k < a.len; k++) {
    if (a.elems()[k].type != T::Vec3)
      raise(Err::typecheck, "element " + std::to_string(k) + " must be a point (x,y,z), got " + typeWord(a.elems()[k]));
    pts[k] = toV3(a.elems()[k]);
  }
  gk::Box b;
  for (const gk::V3& p : pts) b.add(p);
  // Candidate pairs: about (4/3 pi reach^3 x density)^2 tests a point, charged before the work
  // so that an absurd reach stops at once.
  if (!pts.empty()) {
    const gk::V3 e = b.size();
    const double vol = std::max(e.x, reach) * std::max(e.y, reach) * std::max(e.z, reach);
    const double per = std::min(double(pts.size()), 4.2 * reach * reach * reach * double(pts.size()) / vol + 1);
    gk::tick(gk::units(double(pts.size()) * per * per));
  }
  auto edges = gk::gabriel(pts, reach);
  gk::Lines l;
  l.reserve(edges.size());
  for (auto [i, j] : edges) l.push_back({pts[i], pts[j], 0, 0});
  I.pop();
  I.top() = newLines(I, std::move(l));
}

void op_split(Interp& I) {
  gk::tick(linesOf(I.top(1))->lines.size());
  auto halves = kernel(Err::rangecheck, [&] {
    return gk::split(linesOf(I.top(1))->lines, static_cast<PlaneObj*>(I.top().ref.obj)->plane);
  });
  Value below = newLines(I, std::move(halves.first)), above = newLines(I, std::move(halves.second));
  I.top(1) = below;
  I.top() = above;
}

}  // namespace

// The strut operands every prism-making operator checks (declared in lattice_ops.h).
void checkStrut(double r, int64_t sides) {
  if (!(r > 0) || !std::isfinite(r)) raise(Err::rangecheck, "the strut radius must be positive");
  if (sides < 3 || sides > 64) raise(Err::rangecheck, "sides must be 3 to 64, got " + std::to_string(sides));
}

namespace {

void op_prism(Interp& I) {
  double r = I.top(1).num();
  int64_t sides = I.top().i;
  checkStrut(r, sides);
  // 2 sides vertices (24 bytes) and 4 sides - 4 triangles (12 bytes) a segment: known up front.
  const double n = double(sides), segs = double(linesOf(I.top(2))->lines.size());
  I.checkMemory(size_t(std::min(segs * (2 * n * 24 + (4 * n - 4) * 12), 1e18)));
  gk::tick(linesOf(I.top(2))->lines.size());
  gk::Mesh m = kernel(Err::rangecheck, [&] { return gk::prism(linesOf(I.top(2))->lines, r, int(sides)); });
  I.pop(2);
  I.top() = newMesh(I, std::move(m));
}

void op_cast(Interp& I) {
  const gk::Ray& r = static_cast<RayObj*>(I.top().ref.obj)->ray;
  std::vector<double> h = sceneOf(I, I.top(1)).hits(r.origin, r.dir, 0, INFINITY);
  Value out = I.newArray(h.size());
  for (size_t k = 0; k < h.size(); k++) out.elems()[k] = Value::Real(h[k]);
  I.pop();
  I.top() = out;
}

// unionvolume and unionvolumeat: the prisms' union volume, of all of it or of its part below a
// plane, as a dict (volume, sum, overlap, spacing, error). lines radius sides are the operands
// below `extra` (1 for the plane, 0 without).
void unionVolumeOp(Interp& I, int extra, const gk::Plane* plane) {
  double r = I.top(1 + extra).num();
  int64_t sides = I.top(extra).i;
  checkStrut(r, sides);
  gk::UnionVolumeInfo info = kernel(
      Err::rangecheck, [&] { return gk::unionVolume(linesOf(I.top(2 + extra))->lines, r, int(sides), 0, plane); });
  // The kernel ticked its ray-prism intervals (each ~30 ns) before its sweep: up to ~0.3 s a
  // call, so a loop of unionvolume ran minutes within 100 000 steps (fuzz_eval) uncounted.
  Value d = newReport(I, 8,
                      {{"volume", info.volume},
                       {"sum", info.sumVolume},
                       {"overlap", info.overlap},
                       {"spacing", info.spacing},
                       {"error", info.errorEstimate}});
  I.pop(2 + extra);
  I.top() = d;
}

// lines radius sides unionvolume → dict: how the report's volume of overlapping prisms is estimated.
void op_unionvolume(Interp& I) { unionVolumeOp(I, 0, nullptr); }

// lines radius sides plane unionvolumeat → dict: as unionvolume, of the union's part below the
// plane (the prisms cut there, as clipmesh cuts their mesh).
void op_unionvolumeat(Interp& I) {
  const gk::Plane plane = static_cast<PlaneObj*>(I.top().ref.obj)->plane;
  unionVolumeOp(I, 1, &plane);
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(latticeOps, "lattice",
  {"ray", "origin dir → ray", "A half-line from origin along dir.", op_ray, 2, 1, {tm::VEC3, tm::VEC3}, Cost::Call},
  {"plane", "point normal → plane", "The plane through point with that normal.", op_plane, 2, 1, {tm::VEC3, tm::VEC3},
   Cost::Call},
  {"lines", "[[p q (r) (rb)] ...] → lines",
   "Packs point pairs, each with an optional radius or pair of end radii, into a lines set.", op_lines, 1, 1, {tm::ARR},
   Cost::Item},
  {"segments", "lines → [[p q] ...]", "Unpacks a lines set into point pairs.", op_segments, 1, 1, {tm::LINES},
   Cost::Item},
  {"joinlines", "lines1 lines2 → lines", "Both sets of segments as one.", op_joinlines, 2, 1, {tm::LINES, tm::LINES},
   Cost::Test},
  {"clip", "rays|lines min max → lines", "Keeps the parts inside the box [min,max]; a ray becomes a segment.", op_clip,
   3, 1, {tm::ARR | tm::LINES, tm::VEC3, tm::VEC3}, Cost::Probe},
  {"carve", "lines mesh → lines", "Removes the part of each line between its first and last hit on the mesh (Embree).",
   op_carve, 2, 1, {tm::LINES, tm::MESH}, Cost::Probe},
  {"erode", "lines mesh d → lines", "Trims lines so that no point is closer than d to the mesh surface.", op_erode, 3, 1,
   {tm::LINES, tm::MESH, tm::NUM}, Cost::Probe},
  {"carvesegs", "lines mesh → lines",
   "Per segment, removes the parts inside the closed mesh: one inside goes, one that crosses is cut at the surface.",
   op_carvesegs, 2, 1, {tm::LINES, tm::MESH}, Cost::Probe},
  {"erodestruts", "lines mesh clearance → lines",
   "As erode, each segment kept clearance plus its own radius (ra to rb along it) from the mesh surface.",
   op_erodestruts, 3, 1, {tm::LINES, tm::MESH, tm::NUM}, Cost::Probe},
  {"distanceto", "mesh point|[points] → d|[d ...]", "Unsigned distance from each point to the mesh surface.",
   op_distanceto, 2, 1, {tm::MESH, tm::VEC3 | tm::ARR}, Cost::Probe},
  {"radii", "lines → [[ra rb] ...]", "Each segment's end radii (0 where unset).", op_radii, 1, 1, {tm::LINES},
   Cost::Item},
  {"withradius", "lines r → lines", "The segments with radius r at every end (0 unsets them).", op_withradius, 2, 1,
   {tm::LINES, tm::NUM}, Cost::Item},
  {"fillradius", "lines r → lines", "The segments with radius r at every end that has none (0); set radii stay.",
   op_fillradius, 2, 1, {tm::LINES, tm::NUM}, Cost::Item},
  {"tile", "cell lo counts size → lines",
   "Copies a unit cell's struts (lines in cell coordinates) into counts (x,y,z) cells of size from lo; shared struts "
     "once.",
   op_tile, 4, 1, {tm::LINES, tm::VEC3, tm::VEC3, tm::NUM}, Cost::Item},
  {"gabriel", "[points] reach → lines",
   "The Gabriel graph of the points (Delaunay edges with an empty diametral ball), edges up to reach long.", op_gabriel,
   2, 1, {tm::ARR, tm::NUM}, Cost::Probe},
  {"keeplargest", "lines min max → lines pieces struts",
   "Keeps only the connected piece with the most struts; counts what went.", op_keeplargest, 3, 3,
   {tm::LINES, tm::VEC3, tm::VEC3}, Cost::Node},
  {"split", "lines plane → below above",
   "Cuts at the plane; crossing segments end exactly on it. below is opposite the normal.", op_split, 2, 2,
   {tm::LINES, tm::PLANE}, Cost::Test},
  {"prism", "lines radius sides → mesh",
   "One closed n-sided prism per segment (3 to 64 sides), overlapping as in the paper.", op_prism, 3, 1,
   {tm::LINES, tm::NUM, tm::INT}, Cost::Item},
  {"solidify", "lines radius sides → mesh",
   "Joins the struts at their nodes into one closed, manifold solid per connected piece.", op_solidify, 3, 1,
   {tm::LINES, tm::NUM, tm::INT}, Cost::Test},
  {"solidifyat", "lines radius sides plane → mesh stats",
   "As solidify, ends on the plane cut flat on it; stats counts nodes, struts, fallbacks.", op_solidifyat, 4, 2,
   {tm::LINES, tm::NUM, tm::INT, tm::PLANE}, Cost::Test},
  {"keepconnected", "lines min max → lines pieces struts",
   "Drops the pieces that touch no face of the box [min,max]; counts what went.", op_keepconnected, 3, 3,
   {tm::LINES, tm::VEC3, tm::VEC3}, Cost::Node},
  {"cast", "mesh ray → [t ...]", "Every hit distance along the ray, sorted, hits at shared edges merged.", op_cast, 2, 1,
   {tm::MESH, tm::RAY}, Cost::Probe},
  {"unionvolumeat", "lines radius sides plane → dict",
   "As unionvolume, of the part of the union below the plane (the prisms cut there, as clipmesh cuts them).",
   op_unionvolumeat, 4, 1, {tm::LINES, tm::NUM, tm::INT, tm::PLANE}, Cost::Test},
  {"clipmesh", "mesh plane → mesh info",
   "The part of a closed mesh below the plane (opposite its normal), capped in the plane: closed and manifold again.",
   op_clipmesh, 2, 2, {tm::MESH, tm::PLANE}, Cost::Item},
  {"clipmeshkeep", "mesh plane lines → mesh info",
   "As clipmesh, but the struts of the lines (radius at each end) are kept past the plane, uncut: the across feelers' "
     "(info kept_past: their vertices; keep_failed: another strut's surface met them there, so the mesh was cut as "
     "clipmesh cuts it).",
   op_clipmeshkeep, 3, 2, {tm::MESH, tm::PLANE, tm::LINES}, Cost::Item},
  {"pastplane", "mesh plane → dict",
   "How far (distance_mm) and how much (volume_mm3) of the mesh lies past the plane, on its normal's side.",
   op_pastplane, 2, 1, {tm::MESH, tm::PLANE}, Cost::Probe},
  {"unionvolume", "lines radius sides → dict",
   "Estimates the volume of the union of the prisms (volume, sum, overlap, spacing, error).", op_unionvolume, 3, 1,
   {tm::LINES, tm::NUM, tm::INT}, Cost::Test},
);
// clang-format on

}  // namespace gml
