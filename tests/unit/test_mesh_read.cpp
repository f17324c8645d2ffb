// test_mesh_read.cpp: loadMesh as a whole (mesh_read.cpp): malformed input of every format throws
// GeomError naming the file, random corruption never crashes, the shared artefacts load.
#include "test_mesh_io.h"

TEST_CASE("mesh io: malformed input throws GeomError naming the file") {
  TempDir tmp("mesh_bad");
  std::mt19937 rng(12345);
  std::string garbage(4096, '\0');
  for (auto& ch : garbage) ch = static_cast<char>(rng() & 0xff);
  std::string bigPlyVertices =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n" +
      std::string(36, '\0');
  std::string hugeList =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n" +
      std::string(36, '\0');
  put32(hugeList, 0xfffffff0u);
  // ASCII PLYs and OFFs by what follows their first lines, the header of an ASCII PLY of three
  // vertices, and OBJs of one triangle: with a face line of their own, or with the corner
  // (0, 0, z) written as z.
  auto plyAscii = [](const std::string& rest) { return "ply\nformat ascii 1.0\n" + rest; };
  auto off = [](const std::string& rest) { return "OFF\n" + rest; };
  const std::string plyXyz3 = plyAscii("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n");
  auto objTriangle = [](const std::string& face) { return "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + face + "\n"; };
  auto objCorner = [](const std::string& z) { return "v 0 0 " + z + "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; };
  std::string negPly =
      plyXyz3 + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n";
  std::string glbTruncated = gltfBytes(
      [] {
        tinygltf::Model m;
        m.asset.version = "2.0";
        m.buffers.emplace_back();
        const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        tinygltf::Primitive p;
        p.attributes["POSITION"] =
            addAccessor(m, tri, sizeof tri, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3);
        tinygltf::Mesh gm;
        gm.primitives.push_back(p);
        m.meshes.push_back(gm);
        return m;
      }(),
      true);
  glbTruncated.resize(glbTruncated.size() - 10);
  const std::string gltfHead =
      R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)";

  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      // name, content, a word the message must contain
      {"empty.stl", "", "empty"},
      {"truncated.stl", binaryStl(unitCube(), "binary", 1000), "header says 1000 triangles, file holds 12"},
      {"garbage.stl", garbage, "binary STL"},
      {"nan_binary.stl",
       [] {
         Mesh c = unitCube();
         c.V[3].y = NAN;
         return binaryStl(c, "binary");
       }(),
       "non-finite"},
      {"huge_binary.stl",
       [] {
         Mesh c = unitCube();
         c.V[3].y = 3e20;
         return binaryStl(c, "binary");
       }(),
       "too large"},
      {"degenerate.stl",
       [] {
         Mesh c = unitCube();
         for (auto& f : c.F) f[1] = f[0];
         return binaryStl(c, "binary");
       }(),
       "all 12 triangles are degenerate"},
      {"zero.stl", binaryStl(Mesh{}, "binary"), "no triangles"},
      {"tiny.stl", std::string("\x01\x02\x03", 3), "STL"},
      {"text.stl", "hello, this is not a mesh\n", "solid"},
      {"cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "truncated"},
      {"badvertex.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n", "line 4"},
      {"nan.stl",
       "solid x\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 "
       "0\nendloop\nendfacet\nendsolid\n",
       "non-finite"},
      {"zero.obj", objTriangle("f 0 1 2"), "index 0"},
      {"range.obj", objTriangle("f 1 2 4"), "vertex 4"},
      {"negrange.obj", objTriangle("f -1 -2 -4"), "-4"},
      {"letters.obj", objTriangle("f a b c"), "line 4"},
      {"short.obj", "v 0 0\n", "three numbers"},
      {"nan.obj", objCorner("nan"), "non-finite"},
      {"inf.obj", objCorner("inf"), "non-finite"},
      {"overflow.obj", objCorner("1e400"), "non-finite"},
      {"huge.obj", objCorner("1e300"), "too large"},
      {"nofaces.obj", "v 0 0 0\nv 1 0 0\n", "no triangles"},
      {"degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 0 0\nf 1 2 3\nf 1 1 2\n", "degenerate"},
      {"bigindex.obj", "v 0 0 0\nf 1 2 99999999999999999999\n", "line 2"},
      {"noend.ply", plyAscii("element vertex 3\nproperty float x\n"), "end_header"},
      {"notply.ply", "plx\nformat ascii 1.0\n", "PLY"},
      {"format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "format"},
      {"badtype.ply", plyAscii("element vertex 3\nproperty quad x\nend_header\n"), "type"},
      {"count.ply", bigPlyVertices, "truncated"},
      {"hugelist.ply", hugeList, "truncated"},
      {"neg.ply", negPly, "negative"},
      {"asciicut.ply", plyXyz3 + "end_header\n0 0 0\n1 0\n", "truncated"},
      {"noxyz.ply", plyAscii("element vertex 1\nproperty float u\nend_header\n1\n"), "x, y and z"},
      {"range.ply",
       plyXyz3 + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
       "vertex 3"},
      {"cut.off", off("4 2 0\n0 0 0\n1 0 0\n"), "truncated"},
      {"range.off", off("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "out of range"},
      {"counts.off", off("99999999 99999999 0\n0 0 0\n"), "truncated"},
      {"notoff.off", "PLY\n", "OFF"},
      {"binary.off", "OFF BINARY\n", "binary OFF"},
      {"json.gltf", "{ this is not json", "glTF"},
      {"nobuffer.gltf",
       gltfHead +
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],"bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"missing.bin"}]})",
       "glTF"},
      {"short.gltf",
       gltfHead +
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":300,"type":"VEC3"}],"bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})",
       "do not fit"},
      {"badacc.gltf", gltfHead + R"("accessors":[]})", "accessor"},
      {"points.gltf", R"({"asset":{"version":"2.0"}})", "no triangles"},
      {"garbage.glb", garbage, "GLB"},
      {"truncated.glb", glbTruncated, "truncated"},
      {"shape.xyz", "whatever", "supported: stl, obj, ply, off, gltf, glb"},
      {"noextension", "whatever", "supported"},
  };
  for (const auto& [name, content, word] : cases) {
    CAPTURE(name);
    const std::string path = tmp / name;
    writeBytes(path, content);
    const std::string msg = geomErrorOf([&] { loadMesh(path); });
    CHECK(msg.find("'" + path + "'") != std::string::npos);
    CHECK_MESSAGE(msg.find(word) != std::string::npos, msg);
    CHECK(msg.find('\n') == std::string::npos);
  }
  // Missing file, directory, device: refused, never read forever.
  CHECK(geomErrorOf([&] { loadMesh(tmp / "missing.stl"); }).find("no such file") != std::string::npos);
  fs::create_directories(tmp / "folder.obj");
  CHECK(geomErrorOf([&] { loadMesh(tmp / "folder.obj"); }).find("directory") != std::string::npos);
  if (fs::exists("/dev/zero")) {
    fs::create_symlink("/dev/zero", tmp / "device.stl");
    CHECK(geomErrorOf([&] { loadMesh(tmp / "device.stl"); }).find("regular file") != std::string::npos);
  }
}

TEST_CASE("mesh io: random corruption of valid files never crashes") {
  TempDir tmp("mesh_fuzz");
  const Mesh sphere = testmesh::icosphere(1.0, 1, V3(0, 0, 0));
  std::mt19937 rng(777);
  for (const std::string ext : {".stl", ".obj", ".ply", ".off", ".gltf", ".glb"}) {
    const std::string good = tmp / ("good" + ext);
    saveMesh(sphere, good);
    const std::string bytes = readBytes(good);
    for (int trial = 0; trial < 60; ++trial) {
      std::string bad = bytes;
      const int mode = trial % 3;
      if (mode == 0)
        bad.resize(rng() % bad.size());  // truncate
      else if (mode == 1)
        for (int k = 0; k < 8; ++k) bad[rng() % bad.size()] = static_cast<char>(rng());  // flip bytes
      else
        bad.insert(rng() % bad.size(), std::string(1 + rng() % 9, static_cast<char>(rng())));  // insert
      const std::string path = tmp / ("bad" + ext);
      writeBytes(path, bad);
      try {
        const Mesh m = loadMesh(path);
        CHECK(indicesValid(m));
        CHECK_FALSE(m.F.empty());
      } catch (const GeomError& e) {
        CHECK(std::string(e.what()).find(path) != std::string::npos);
      }
    }
  }
}

TEST_CASE("mesh io: shared artefacts load with their catalogued triangle counts") {
  const fs::path dir = fs::path(GML_SOURCE_DIR) / ".." / "shared" / "artefacts";
  if (!fs::is_directory(dir) || !fs::exists(dir / "CATALOGUE.md")) {
    MESSAGE("skipped: no artefacts folder at " << dir.string());
    return;
  }
  std::ifstream cat(dir / "CATALOGUE.md");
  std::string line;
  int trisColumn = -1, wattColumn = -1, checked = 0;
  while (std::getline(cat, line)) {
    if (line.rfind("|", 0) != 0) continue;
    std::vector<std::string> cols;
    std::stringstream ss(line.substr(1));
    std::string col;
    while (std::getline(ss, col, '|')) {
      const auto b = col.find_first_not_of(' '), e = col.find_last_not_of(' ');
      cols.push_back(b == std::string::npos ? "" : col.substr(b, e - b + 1));
    }
    if (trisColumn < 0) {
      for (size_t i = 0; i < cols.size(); ++i) {
        if (cols[i] == "tris") trisColumn = static_cast<int>(i);
        if (cols[i].rfind("watertight", 0) == 0) wattColumn = static_cast<int>(i);
      }
      continue;
    }
    if (cols.size() <= static_cast<size_t>(trisColumn) || cols[0].empty() || cols[0][0] == '-') continue;
    const fs::path file = dir / cols[0];
    if (!fs::exists(file)) continue;  // listed but not present in this copy
    CAPTURE(cols[0]);
    const long expected = std::strtol(cols[static_cast<size_t>(trisColumn)].c_str(), nullptr, 10);
    std::string warnings;
    Mesh m;
    REQUIRE_NOTHROW(m = loadMesh(file.string(), &warnings));
    const MeshStats s = analyze(m);
    MESSAGE(cols[0] << ": " << m.F.size() << " tris (catalogue " << expected << "), " << m.V.size()
                    << " verts, boundary " << s.boundary_edges << ", non-manifold e/v " << s.nonmanifold_edges << "/"
                    << s.nonmanifold_vertices << ", components " << s.components
                    << std::string(warnings.empty() ? "" : "; ") << warnings);
    CHECK(std::fabs(double(m.F.size()) - double(expected)) <= 0.03 * double(expected) + 2);
    // "watertight (boundary e / non-man e / non-man v)" column, e.g. "no (67/0/0)": analyze() must agree.
    if (wattColumn >= 0 && static_cast<size_t>(wattColumn) < cols.size()) {
      unsigned long be = 0, ne = 0, nv = 0;
      const std::string& w = cols[static_cast<size_t>(wattColumn)];
      const auto open = w.find('(');
      const bool parsed =
          open != std::string::npos && std::sscanf(w.c_str() + open, "(%lu/%lu/%lu)", &be, &ne, &nv) == 3;
      CHECK_MESSAGE(parsed, "cannot read the watertight column: " << w);
      if (parsed) {
        CHECK(s.boundary_edges == be);
        CHECK(s.nonmanifold_edges == ne);
        CHECK(s.nonmanifold_vertices == nv);
        CHECK(s.closed() == (w.rfind("yes", 0) == 0));
      }
    }
    CHECK(indicesValid(m));
    ++checked;
  }
  MESSAGE("checked " << checked << " artefacts");
  CHECK(trisColumn >= 0);
  CHECK(checked > 0);  // a folder with a catalogue but no readable row must not pass silently
}
