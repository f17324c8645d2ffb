// mesh_io.cpp (bench): binary-STL loading, gk::loadMesh (hand-written reader + hash weld) against
// OpenMesh's STL reader (which also merges vertices) into a triangle-soup importer. Prints medians.
//   bench_mesh_io [FILE.stl] [--runs N]   (without FILE, writes a ~1M-triangle torus to /tmp first)
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "process_heap.h"
#include "mesh_io.h"

namespace {

// What the reader may set on a handle of type H beyond positions and faces, dropped: its colours
// and status (BaseImporter declares each of them pure virtual).
#define GML_DROP_COLOURS_AND_STATUS(H)                   \
  void set_color(H, const OpenMesh::Vec3uc&) override {} \
  void set_color(H, const OpenMesh::Vec4uc&) override {} \
  void set_color(H, const OpenMesh::Vec3f&) override {}  \
  void set_color(H, const OpenMesh::Vec4f&) override {}  \
  void set_status(H, const OpenMesh::Attributes::StatusInfo&) override {}

// Collects whatever OpenMesh reads as plain vertices and fan-triangulated faces.
class SoupImporter : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<OpenMesh::Vec3f> V;
  std::vector<std::array<int, 3>> F;
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    V.push_back(p);
    return OpenMesh::VertexHandle(static_cast<int>(V.size()) - 1);
  }
  OpenMesh::VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3f(0, 0, 0)); }
  OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override {
    return OpenMesh::HalfedgeHandle(-1);
  }
  OpenMesh::FaceHandle add_face(const VHandles& h) override {
    for (size_t k = 1; k + 1 < h.size(); ++k) F.push_back({h[0].idx(), h[k].idx(), h[k + 1].idx()});
    return OpenMesh::FaceHandle(static_cast<int>(F.size()) - 1);
  }
  OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override { return OpenMesh::FaceHandle(-1); }
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(OpenMesh::FaceHandle, int) override {}
  void set_point(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
  void set_normal(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(OpenMesh::VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
  void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3d&) override {}
  GML_DROP_COLOURS_AND_STATUS(OpenMesh::VertexHandle)
  GML_DROP_COLOURS_AND_STATUS(OpenMesh::EdgeHandle)
  GML_DROP_COLOURS_AND_STATUS(OpenMesh::FaceHandle)
  void add_texture_information(int, std::string) override {}
  size_t n_vertices() const override { return V.size(); }
  size_t n_faces() const override { return F.size(); }
  size_t n_edges() const override { return 0; }
};
#undef GML_DROP_COLOURS_AND_STATUS

// A closed torus with n x 2n quads split in two: 4 n^2 triangles.
gk::Mesh torus(int n) {
  gk::Mesh m;
  const int u = 2 * n, v = n;
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j) {
      const double a = 2 * M_PI * i / u, b = 2 * M_PI * j / v;
      m.V.emplace_back((100 + 30 * std::cos(b)) * std::cos(a), (100 + 30 * std::cos(b)) * std::sin(a),
                       30 * std::sin(b));
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>((i % u) * v + (j % v)); };
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j) {
      m.F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

template <class F>
double medianSeconds(int runs, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  gk::setUpProcessHeap();  // as gmlrun runs them
  std::string path;
  int runs = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else
      path = a;
  }
  ::omlog().disable();
  ::omout().disable();
  ::omerr().disable();
  try {
    if (path.empty()) {
      path = "/tmp/gmlrun_bench_torus_1M.stl";
      if (!std::filesystem::exists(path)) {
        std::printf("writing %s ...\n", path.c_str());
        gk::saveMesh(torus(500), path);
      }
    }
    size_t ourTris = 0, ourVerts = 0, omTris = 0, omVerts = 0;
    const double soup = medianSeconds(runs, [&] { ourTris = gk::loadMeshSoup(path).F.size(); });
    const double ours = medianSeconds(runs, [&] {
      const gk::Mesh m = gk::loadMesh(path);
      ourTris = m.F.size(), ourVerts = m.V.size();
    });
    bool omOk = true;
    const double om = medianSeconds(runs, [&] {
      SoupImporter imp;
      OpenMesh::IO::Options opt;
      omOk = OpenMesh::IO::IOManager().read(path, imp, opt) && omOk;
      omTris = imp.F.size(), omVerts = imp.V.size();
    });
    std::printf("file: %s (%.1f MB), %d runs each, median seconds\n", path.c_str(),
                std::filesystem::file_size(path) / 1e6, runs);
    std::printf("  gk::loadMeshSoup (parse only)      %8.4f s   %zu tris\n", soup, ourTris);
    std::printf("  gk::loadMesh (parse + weld)        %8.4f s   %zu tris %zu verts\n", ours, ourTris, ourVerts);
    std::printf("  OpenMesh STL reader (parse + merge) %7.4f s   %zu tris %zu verts%s\n", om, omTris, omVerts,
                omOk ? "" : "  (OpenMesh reported failure)");
    std::printf("  ratio OpenMesh / gk::loadMesh      %8.2f x\n", om / ours);
    std::printf("check: %s\n", ourTris == omTris && ourVerts == omVerts ? "same counts" : "COUNTS DIFFER");
    return ourTris == omTris ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mesh_io: %s\n", e.what());
    return 2;
  }
}
