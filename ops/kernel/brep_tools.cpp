// brep_tools.cpp: a B-rep rebuilt from polygons, and the OpenMesh tools (Catmull-Clark,
// decimation) reached through libgmlopenmesh, loaded on first use (ops/openmesh/openmesh_api.h)
// from the folder gmlrun's executable is in.
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <map>

#include "../openmesh/openmesh_api.h"
#include "brep.h"
#include "mesh_check.h"

namespace gk {

namespace {

const om::Api& openmesh() {
  static const om::Api* api = nullptr;
  static std::string error;
  if (!api && error.empty()) {
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    std::string dir = n > 0 ? std::string(exe, size_t(n)) : std::string();
    dir = dir.substr(0, dir.find_last_of('/') + 1);
    void* h = dlopen((dir + "libgmlopenmesh.so").c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) h = dlopen("libgmlopenmesh.so", RTLD_NOW | RTLD_LOCAL);
    auto entry = h ? reinterpret_cast<const om::Api* (*)()>(dlsym(h, "gml_openmesh_api")) : nullptr;
    if (entry)
      api = entry();
    else
      error = std::string("OpenMesh's tools are not available: cannot load libgmlopenmesh.so beside the executable (") +
              (h ? "no entry point" : dlerror()) + ")";
  }
  if (!api) throw GeomError(error);
  return *api;
}

// OpenMesh asserts (aborts) on faces it cannot link, so what it gets is checked here first: no
// vertex twice in a face, no directed edge twice, at most two faces on an edge; and the faces
// come in breadth-first order over shared edges, so each one it adds touches the ones before.
std::vector<std::vector<int>> checkedOrder(const std::vector<std::vector<int>>& faces, const char* what) {
  std::map<std::pair<int, int>, int> directed;
  std::map<std::pair<int, int>, std::vector<int>> byEdge;
  for (size_t f = 0; f < faces.size(); f++) {
    const auto& l = faces[f];
    for (size_t i = 0; i < l.size(); i++) {
      for (size_t j = i + 1; j < l.size(); j++)
        if (l[i] == l[j]) throw GeomError(std::string(what) + ": a face meets one vertex twice");
      int u = l[i], v = l[(i + 1) % l.size()];
      if (directed[{u, v}]++)
        throw GeomError(std::string(what) +
                        ": two faces run the same way along an edge (or two edges join the same vertices)");
      auto& on = byEdge[{std::min(u, v), std::max(u, v)}];
      on.push_back(int(f));
      if (on.size() > 2) throw GeomError(std::string(what) + ": an edge has more than two faces");
    }
  }
  std::vector<char> seen(faces.size(), 0);
  std::vector<std::vector<int>> out;
  for (size_t start = 0; start < faces.size(); start++) {
    if (seen[start]) continue;
    std::vector<int> queue = {int(start)};
    seen[start] = 1;
    for (size_t q = 0; q < queue.size(); q++) {
      const auto& l = faces[queue[q]];
      out.push_back(l);
      for (size_t i = 0; i < l.size(); i++) {
        int u = l[i], v = l[(i + 1) % l.size()];
        for (int g : byEdge[{std::min(u, v), std::max(u, v)}])
          if (!seen[g]) seen[g] = 1, queue.push_back(g);
      }
    }
  }
  return out;
}

}  // namespace

Brep Brep::fromPolygons(const std::vector<V3>& points, const std::vector<std::vector<int>>& faces) {
  Brep b;
  for (const V3& p : points) b.newVertex(p);
  std::map<std::pair<int, int>, int> byEnds;  // (from, to) → half-edge
  for (const auto& loop : faces) {
    if (loop.size() < 3) fail("a face of fewer than three vertices");
    int f = b.newFace(-1), first = -1, last = -1;
    for (size_t i = 0; i < loop.size(); i++) {
      int u = loop[i], v = loop[(i + 1) % loop.size()];
      if (u < 0 || size_t(u) >= points.size() || v < 0 || size_t(v) >= points.size() || u == v)
        fail("a face with a bad vertex index");
      if (byEnds.count({u, v})) fail("an edge is used twice in one direction (not an oriented manifold)");
      int h;
      auto m = byEnds.find({v, u});
      if (m != byEnds.end()) {
        h = m->second ^ 1;
      } else {
        h = b.newPair();
        b.he_[h ^ 1].vert = v;
      }
      byEnds[{u, v}] = h;
      b.he_[h].vert = u;
      b.he_[h].face = f;
      b.vs_[u].edge = h;
      if (last >= 0)
        b.he_[last].next = h;
      else
        first = h;
      last = h;
    }
    b.he_[last].next = first;
    b.fs_[f].edge = first;
  }
  for (const auto& [ends, h] : byEnds)
    if (!byEnds.count({ends.second, ends.first}))
      fail("the surface is not closed (an edge has a face on one side only)");
  for (size_t v = 0; v < b.vs_.size(); v++)
    if (b.vs_[v].edge < 0) fail("a vertex on no face");
  std::string why;
  if (!b.valid(&why)) fail("the faces do not make a B-rep: " + why);
  return b;
}

Brep catmullClark(const Brep& b, int steps) {
  if (b.rings() > 0) throw GeomError("Catmull-Clark needs faces without rings (holes); join them first (makeEkillR)");
  std::vector<int> index(b.verts().size(), -1);
  std::vector<V3> pts;
  for (size_t v = 0; v < b.verts().size(); v++)
    if (b.verts()[v].alive) {
      index[v] = int(pts.size());
      pts.push_back(b.verts()[v].pos);
    }
  std::vector<std::vector<int>> faces;
  for (const Brep::Face& F : b.faceTable()) {
    if (!F.alive) continue;
    std::vector<int> loop;
    for (int e : b.faceLoop(F.edge)) loop.push_back(index[b.halfedges()[e].vert]);
    if (loop.size() < 3) throw GeomError("Catmull-Clark needs faces of three edges or more");
    faces.push_back(std::move(loop));
  }
  std::vector<V3> outPts;
  std::vector<std::vector<int>> outFaces;
  faces = checkedOrder(faces, "Catmull-Clark");
  std::string err = openmesh().catmullClark(pts, faces, steps, outPts, outFaces);
  if (!err.empty()) throw GeomError("Catmull-Clark: " + err);
  return Brep::fromPolygons(outPts, outFaces);
}

Mesh decimate(const Mesh& m, size_t targetTriangles) {
  for (const auto& t : m.F)
    if (t[0] >= m.V.size() || t[1] >= m.V.size() || t[2] >= m.V.size())
      throw GeomError("a triangle names a vertex the mesh lacks");
  MeshStats st = analyze(m);
  if (st.degenerate || st.nonmanifold_edges || st.nonmanifold_vertices || !st.oriented)
    throw GeomError("the mesh must be manifold and oriented, without degenerate triangles (it has " +
                    std::to_string(st.nonmanifold_edges) + " non-manifold edges, " +
                    std::to_string(st.nonmanifold_vertices) + " non-manifold vertices, " +
                    std::to_string(st.degenerate) + " degenerate triangles)");
  std::vector<std::vector<int>> tris;
  for (const auto& t : m.F) tris.push_back({int(t[0]), int(t[1]), int(t[2])});
  tris = checkedOrder(tris, "decimate");
  Mesh in;
  in.V = m.V;
  for (const auto& t : tris) in.F.push_back({uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
  Mesh out;
  std::string err = openmesh().decimate(in, targetTriangles, out);
  if (!err.empty()) throw GeomError("" + err);
  return out;
}

}  // namespace gk
