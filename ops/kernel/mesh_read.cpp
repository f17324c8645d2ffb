// mesh_read.cpp: loading a mesh: the format by extension, the readers (read_*.cpp) producing
// triangle soup that is validated here and welded.
#include "mesh_io_detail.h"

#include "mesh_ops.h"

namespace gk {

const std::vector<std::string>& meshExtensions() {
  static const std::vector<std::string> exts{".stl", ".obj", ".ply", ".off", ".gltf", ".glb"};
  return exts;
}

std::string meshExtensionList() {
  std::string s;
  for (const auto& e : meshExtensions()) s += (s.empty() ? "" : ", ") + e.substr(1);
  return s;
}

namespace io {
namespace {

void checkCoordinates(const Ctx& c, const Mesh& m) {
  for (size_t i = 0; i < m.V.size(); ++i)
    for (int k = 0; k < 3; ++k) checkCoordinate(c, i, m.V[i][k]);
}

Mesh readAny(const Ctx& c) {
  const std::string ext = lowerExtension(c.path);
  const auto& exts = meshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end())
    c.fail((ext.empty() ? std::string("no file extension") : "unknown extension '" + excerpt(ext) + "'") +
           " (supported: " + meshExtensionList() + ")");
  const FileBytes file = readWholeFile(c);
  const std::string_view data = file.view();
  Mesh m;
  if (ext == ".stl")
    m = readStl(c, data);
  else if (ext == ".obj")
    m = readObj(c, data);
  else if (ext == ".ply")
    m = readPly(c, data);
  else if (ext == ".off")
    m = readOff(c, data);
  else
    m = readGltf(c, data, ext == ".glb");
  if (!indicesValid(m)) c.fail("a triangle refers to a vertex that does not exist");  // parsers check; belt and braces
  checkCoordinates(c, m);
  if (m.F.empty()) c.fail("no triangles in the file");
  return m;
}

}  // namespace
}  // namespace io

using namespace io;

Mesh loadMeshSoup(const std::string& path, std::string* warnings) {
  InputFile in = openInput(path);
  const Ctx c{path, warnings, &in, 0};
  return readAny(c);
}

Mesh loadMesh(const std::string& path, std::string* warnings) {
  InputFile in = openInput(path);
  return loadMesh(in, path, warnings, 0);
}

Mesh loadMesh(InputFile& in, const std::string& path, std::string* warnings, size_t maxBytes) {
  const Ctx c{path, warnings, &in, maxBytes};
  if (lowerExtension(path) == ".stl") {
    FastStlResult r;
    if (loadBinaryStlWelded(c, r)) {
      if (r.mesh.F.empty())
        c.fail(r.dropped ? "all " + plural(r.dropped, "triangle is", "triangles are") + " degenerate"
                         : "no triangles in the file");
      if (r.dropped)
        c.warn("dropped " + plural(r.dropped, "degenerate triangle", "degenerate triangles") + " (repeated corner)");
      r.mesh.V.shrink_to_fit();
      return std::move(r.mesh);
    }
  }
  Mesh soup = readAny(c);
  const size_t before = soup.F.size();
  WeldStats st;
  Mesh m = weld(std::move(soup), 0.0, &st);
  if (m.F.empty()) c.fail("all " + plural(before, "triangle is", "triangles are") + " degenerate");
  if (st.degenerate)
    c.warn("dropped " + plural(st.degenerate, "degenerate triangle", "degenerate triangles") + " (repeated corner)");
  return m;
}

}  // namespace gk
