// meshes.cpp: the mesh operators: loadmesh savemesh savescene meshfrom merge bbox translate
// scale scaleunits volume mindistance meshscene meshinfo. Kernels live in ops/kernel/; bodies pop, call and push.
#include <algorithm>
#include <filesystem>

#include "geomvalues.h"
#include "lattice.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "pending_writes.h"
#include "sandbox.h"
#include "write_3mf.h"

namespace gml {

std::string RayObj::describe() const { return "-ray:" + repr(fromV3(ray.origin)) + "->" + repr(fromV3(ray.dir)) + "-"; }
std::string PlaneObj::describe() const {
  return "-plane:" + repr(fromV3(plane.point)) + " n" + repr(fromV3(plane.normal)) + "-";
}

namespace {

void op_loadmesh(Interp& I) {
  std::string path(I.top().sv());
  gk::InputFile in = sandbox().openRead(path);
  gk::tick(in.size);  // the file's bytes, read and parsed: known before a byte is read
  std::string warnings;
  const size_t used = I.memoryInUse(), limit = I.limits.maxMemory;
  const size_t budget = limit ? (limit > used ? limit - used : 1) : 0;
  gk::Mesh m = kernel(Err::ioerror, [&] {
    try {
      return gk::loadMesh(in, path, &warnings, budget);
    } catch (const gk::MemoryLimitError& e) {
      raise(Err::VMerror, e.what());
    }
  });
  if (!warnings.empty()) {
    I.out.flush();
    std::fprintf(stderr, "gmlrun: warning: %s\n", warnings.c_str());
  }
  I.top() = newMesh(I, std::move(m));
}

void beforeWrite(Interp& I) {
  if (I.beforeWrite) I.beforeWrite();
}

void op_savemesh(Interp& I) {
  beforeWrite(I);
  std::string path(I.top().sv());
  const gk::Mesh& m = meshOf(I.top(1))->mesh;
  gk::tick(m.V.size() + m.F.size());  // known before a byte is written
  gk::OutputPlace place = sandbox().openWrite(path);
  kernel(Err::ioerror, [&] { gk::saveMesh(m, path, &place); });
  I.pop(2);
}

// [ [name mesh color] ... ] path savescene: one node per part, for viewers.
void op_savescene(Interp& I) {
  beforeWrite(I);
  const Value& parts = I.top(1);
  std::vector<gk::ScenePart> sp;
  for (uint32_t k = 0; k < parts.len; k++) {
    const Value& p = parts.elems()[k];
    if (p.type != T::Array || p.len < 2 || p.elems()[0].type != T::String || p.elems()[1].type != T::Mesh)
      raise(Err::typecheck, "each part is [name mesh] or [name mesh (r,g,b)]");
    gk::ScenePart part;
    part.name = std::string(p.elems()[0].sv());
    part.mesh = &meshOf(p.elems()[1])->mesh;
    if (p.len > 2 && p.elems()[2].type == T::Vec3)
      part.color = {float(p.elems()[2].v[0]), float(p.elems()[2].v[1]), float(p.elems()[2].v[2]), 1.0f};
    sp.push_back(part);
    gk::tick(part.mesh->V.size() + part.mesh->F.size());
  }
  std::string path(I.top().sv());
  gk::OutputPlace place = sandbox().openWrite(path);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".3mf" && gk::backgroundWritesAllowed()) {
    // the parts are copied now; the zipping, most of the time, goes on while the script does
    kernel(Err::ioerror, [&] { gk::startWrite(resolvePath(path).string(), gk::prepare3mf(sp, path, &place)); });
  } else {
    kernel(Err::ioerror, [&] { gk::saveScene(sp, path, &place); });
  }
  I.pop(2);
}

// vertices faces meshfrom: an array of (x,y,z) and an array of [i j k] index triples.
void op_meshfrom(Interp& I) {
  const Value &vs = I.top(1), &fs = I.top();
  gk::tick(uint64_t(vs.len) + fs.len);
  gk::Mesh m;
  m.V.reserve(vs.len);
  for (uint32_t k = 0; k < vs.len; k++) {
    const Value& p = vs.elems()[k];
    if (p.type != T::Vec3)
      raise(Err::typecheck, "vertex " + std::to_string(k) + " must be a 3D vector, got " + typeWord(p));
    m.V.push_back(toV3(p));
  }
  m.F.reserve(fs.len);
  for (uint32_t k = 0; k < fs.len; k++) {
    const Value& f = fs.elems()[k];
    if (f.type != T::Array || f.len != 3)
      raise(Err::typecheck, "face " + std::to_string(k) + " must be an array of 3 indices");
    std::array<uint32_t, 3> t{};
    for (int c = 0; c < 3; c++) {
      const Value& ix = f.elems()[c];
      if (ix.type != T::Int) raise(Err::typecheck, "face " + std::to_string(k) + " has a non-integer index");
      if (ix.i < 0 || ix.i >= int64_t(m.V.size()))
        raise(Err::rangecheck, "face " + std::to_string(k) + " refers to vertex " + std::to_string(ix.i) + " of " +
                                   std::to_string(m.V.size()));
      t[c] = uint32_t(ix.i);
    }
    m.F.push_back(t);
  }
  I.pop();
  I.top() = newMesh(I, std::move(m));
}

void op_merge(Interp& I) {
  const gk::Mesh &a = meshOf(I.top(1))->mesh, &b = meshOf(I.top())->mesh;
  I.checkMemory((a.V.size() + b.V.size()) * sizeof(gk::V3) + (a.F.size() + b.F.size()) * 12);  // before it is built
  gk::tick(a.V.size() + b.V.size() + a.F.size() + b.F.size());
  gk::Mesh m = gk::merge(meshOf(I.top(1))->mesh, meshOf(I.top())->mesh);
  I.pop();
  I.top() = newMesh(I, std::move(m));
}

gk::Box boxOf(const Value& v) {
  if (v.type == T::Mesh) return meshOf(v)->mesh.bbox();
  gk::Box b;
  for (auto& s : linesOf(v)->lines) {
    b.add(s.a);
    b.add(s.b);
  }
  return b;
}

void op_bbox(Interp& I) {
  gk::tick(I.top().type == T::Mesh ? meshOf(I.top())->mesh.V.size()
                                   : 2 * linesOf(I.top())->lines.size());  // points bounded
  gk::Box b = boxOf(I.top());
  if (b.empty()) raise(Err::rangecheck, "the bounding box of an empty set");
  I.push(fromV3(b.max));
  I.top(1) = fromV3(b.min);
}

void op_translate(Interp& I) {
  gk::V3 d = toV3(I.top());
  Value& x = I.top(1);
  gk::tick(x.type == T::Mesh ? meshOf(x)->mesh.V.size() : linesOf(x)->lines.size());
  if (x.type == T::Mesh)
    x = newMesh(I, gk::translate(meshOf(x)->mesh, d));
  else
    x = newLines(I, gk::translate(linesOf(x)->lines, d));
  I.pop();
}

void op_scale(Interp& I) {
  const Value& f = I.top();
  gk::V3 s = f.isNum() ? gk::V3(f.num(), f.num(), f.num()) : toV3(f);
  if (!(s.x > 0 && s.y > 0 && s.z > 0) || !std::isfinite(s.x + s.y + s.z))
    raise(Err::rangecheck, "scale factors must be positive");
  Value& x = I.top(1);
  gk::tick(x.type == T::Mesh ? meshOf(x)->mesh.V.size() : linesOf(x)->lines.size());
  if (x.type == T::Mesh) {
    x = newMesh(I, gk::scale(meshOf(x)->mesh, s));
  } else {
    gk::Lines l = linesOf(x)->lines;
    double r = f.isNum() ? f.num() : 1.0;
    for (auto& g : l) {
      g.a = {g.a.x * s.x, g.a.y * s.y, g.a.z * s.z};
      g.b = {g.b.x * s.x, g.b.y * s.y, g.b.z * s.z};
      g.ra *= r;
      g.rb *= r;
    }
    x = newLines(I, std::move(l));
  }
  I.pop();
}

// Millimetres per unit.
double unitFactor(std::string_view u) {
  if (u == "mm") return 1;
  if (u == "cm") return 10;
  if (u == "m") return 1000;
  if (u == "in") return 25.4;
  raise(Err::rangecheck, "unknown unit '" + std::string(u) + "': use mm, cm, m or in");
}

void op_units(Interp& I) {
  const Value& u = I.top();
  double f = unitFactor(u.type == T::String ? u.sv() : nameStr(u.name));
  Value& m = I.top(1);
  if (f != 1) gk::tick(meshOf(m)->mesh.V.size());
  if (f != 1) m = newMesh(I, gk::scale(meshOf(m)->mesh, f));
  I.pop();
}

void op_volume(Interp& I) {
  gk::tick(meshOf(I.top())->mesh.F.size());
  I.top() = Value::Real(gk::signedVolume(meshOf(I.top())->mesh));
}

// mesh meshinfo → dict of counts and invariants: triangles vertices boundary_edges
// nonmanifold_edges components closed oriented volume area.
void op_meshinfo(Interp& I) {
  gk::tick(meshOf(I.top())->mesh.F.size());  // edges sorted and walked
  gk::MeshStats st = gk::analyze(meshOf(I.top())->mesh);
  Value d = I.newDict(16);
  auto put = [&](const char* k, const Value& v) { d.dict()->put(Value::Name(intern(k)), v); };
  put("triangles", Value::Int(int64_t(st.triangles)));
  put("vertices", Value::Int(int64_t(st.vertices)));
  put("boundary_edges", Value::Int(int64_t(st.boundary_edges)));
  put("nonmanifold_edges", Value::Int(int64_t(st.nonmanifold_edges)));
  put("nonmanifold_vertices", Value::Int(int64_t(st.nonmanifold_vertices)));
  put("components", Value::Int(int64_t(st.components)));
  put("closed", Value::Bool(st.closed()));
  put("oriented", Value::Bool(st.oriented));
  put("volume", Value::Real(st.volume));
  put("area", Value::Real(st.area));
  I.top() = d;
}

// part artefact mindistance: the smallest distance from the part's surface to the artefact's,
// sampled at the part's vertices, edge midpoints and face centres.
void op_mindistance(Interp& I) {
  const gk::Scene& sc = sceneOf(I, I.top());
  // A sample a vertex and a triangle: most end at once once a small distance is found (little
  // query work counted), so they are paid for first.
  const gk::Mesh& part = meshOf(I.top(1))->mesh;
  gk::tick(part.V.size() + part.F.size());
  const double best = kernel(Err::rangecheck, [&] { return gk::minSurfaceDistance(part, sc); });
  I.pop();
  I.top() = Value::Real(best);
}

// Builds the mesh's Embree scene now rather than at its first query, so it can be timed.
void op_meshscene(Interp& I) { sceneOf(I, I.top()); }

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(meshOps, "meshes",
  {"loadmesh", "path → mesh",
   "Reads OBJ, STL, PLY, OFF, glTF or GLB (glTF in metres, into mm), welding coincident vertices; refuses unusable "
     "files.",
   op_loadmesh, 1, 1, {tm::STR}, Cost::Test},
  {"savemesh", "mesh path →", "Writes STL (binary), OBJ, PLY, OFF, glTF, GLB or 3MF by extension, via a temporary file.",
   op_savemesh, 2, 0, {tm::MESH, tm::STR}, Cost::Item},
  {"savescene", "[[name mesh color]...] path →",
   "Writes a glTF/GLB scene with one named node per part, in metres (a root node scales the mm by 0.001), or a 3MF of "
     "named, coloured objects in mm. In a script run a 3MF is zipped on a second thread while the script goes on: "
     "reading or writing that file waits for it, and its error (ioerror) comes there or at the end of the run.",
   op_savescene, 2, 0, {tm::ARR, tm::STR}, Cost::Item},
  {"meshfrom", "vertices faces → mesh", "A mesh from an array of (x,y,z) and an array of [i j k] triangles.",
   op_meshfrom, 2, 1, {tm::ARR, tm::ARR}, Cost::Item},
  {"merge", "mesh1 mesh2 → mesh", "Both meshes as one (their triangles together; no boolean union).", op_merge, 2, 1,
   {tm::MESH, tm::MESH}, Cost::Test},
  {"bbox", "mesh|lines → min max", "The axis-aligned bounding box.", op_bbox, 1, 2, {tm::MESH | tm::LINES}, Cost::Item},
  {"translate", "mesh|lines vec → mesh|lines", "Moves by a vector.", op_translate, 2, 1, {tm::MESH | tm::LINES, tm::VEC},
   Cost::Test},
  {"scale", "mesh|lines s|vec → mesh|lines", "Scales about the origin, uniformly or per axis.", op_scale, 2, 1,
   {tm::MESH | tm::LINES, tm::NUMVEC}, Cost::Test},
  {"scaleunits", "mesh unit → mesh", "Scales a mesh given in mm, cm, m or in to millimetres.", op_units, 2, 1,
   {tm::MESH, tm::STRNAME}, Cost::Test},
  {"volume", "mesh → real", "Signed enclosed volume (exact for a closed, outward mesh).", op_volume, 1, 1, {tm::MESH},
   Cost::Probe},
 {"mindistance", "part artefact → real",
  "Smallest distance from part's surface (vertices, edge midpoints, face centres) to the artefact.", op_mindistance, 2,
  1, {tm::MESH, tm::MESH}, Cost::Probe},
  {"meshscene", "mesh → mesh", "Builds the mesh's ray-casting scene (Embree BVH) now; carve, erode and cast reuse it.",
   op_meshscene, 1, 1, {tm::MESH}, Cost::Item},
  {"meshinfo", "mesh → dict", "Counts and invariants: triangles, boundary_edges, components, closed, volume...",
   op_meshinfo, 1, 1, {tm::MESH}, Cost::Walk},
);
// clang-format on

}  // namespace gml
