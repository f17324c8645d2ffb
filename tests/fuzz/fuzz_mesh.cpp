// fuzz_mesh.cpp: one libFuzzer target per mesh format (fuzz_stl, fuzz_obj, fuzz_ply, fuzz_off,
// fuzz_gltf, fuzz_glb), built with GMLFUZZ_EXT set to the extension. There is no loader from
// memory, so each input is written to a private temporary file with that extension (in /dev/shm
// when it exists) and read with gk::loadMesh, exactly as `loadmesh` reads an artefact.
//
// A GeomError is the loader refusing the file: fine. Anything else escaping, a sanitizer report,
// or a loaded mesh that breaks loadMesh's documented contract (indices in range, finite
// coordinates within kMaxCoordinate, no triangle with a repeated corner, at least one triangle,
// no unreferenced vertex) is a finding.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh_check.h"
#include "mesh_io.h"
#include "refusals.h"

#ifndef GMLFUZZ_EXT
#error "GMLFUZZ_EXT must be the file extension, e.g. \".stl\""
#endif

namespace fs = std::filesystem;

namespace {

std::string gDir, gPath;

void removeDir() {
  std::error_code ec;
  if (!gDir.empty()) fs::remove_all(gDir, ec);
}

[[noreturn]] void finding(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_mesh(%s): %s %s\n", GMLFUZZ_EXT, what, detail.c_str());
  std::abort();
}

void checkContract(const gk::Mesh& m) {
  if (m.F.empty()) finding("loadMesh returned a mesh without triangles");
  std::vector<char> used(m.V.size(), 0);
  for (size_t t = 0; t < m.F.size(); t++) {
    const auto& f = m.F[t];
    for (uint32_t i : f) {
      if (i >= m.V.size()) finding("index out of range:", std::to_string(i) + " >= " + std::to_string(m.V.size()));
      used[i] = 1;
    }
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) finding("triangle with a repeated corner:", std::to_string(t));
  }
  for (size_t i = 0; i < m.V.size(); i++) {
    if (!used[i]) finding("unreferenced vertex:", std::to_string(i));
    for (int k = 0; k < 3; k++) {
      double x = m.V[i][k];
      if (!std::isfinite(x) || std::fabs(x) > gk::kMaxCoordinate)
        finding("bad coordinate in vertex", std::to_string(i));
    }
  }
}

// A crash, timeout or OOM ends the process with _Exit, so atexit never runs: remove the
// directories of earlier runs whose process is gone.
void removeStaleDirs(const std::string& root) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("gmlfuzz-", 0) != 0) continue;
    const std::string pid = n.substr(8);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!fs::exists("/proc/" + pid, ec)) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* base = fs::is_directory("/dev/shm") ? "/dev/shm" : nullptr;
  std::string root = base ? base : fs::temp_directory_path().string();
  removeStaleDirs(root);
  gDir = root + "/gmlfuzz-" + std::to_string(getpid());
  fs::create_directories(gDir);
  gPath = gDir + "/input" GMLFUZZ_EXT;
  std::atexit(removeDir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::FILE* f = std::fopen(gPath.c_str(), "wb");
    if (!f) finding("cannot write the temporary input", gPath);
    if (size && std::fwrite(data, 1, size, f) != size) finding("short write", gPath);
    std::fclose(f);
  }
  refusalsOnly(
      "loadMesh",
      [&] {
        std::string warnings;
        gk::Mesh m = gk::loadMesh(gPath, &warnings);
        checkContract(m);
        gk::MeshStats st = gk::analyze(m);  // what meshinfo and the report compute on every artefact
        if (st.triangles != m.F.size()) finding("analyze counted a different number of triangles");
      },
      finding);
  return 0;
}
