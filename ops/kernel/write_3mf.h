// write_3mf.h: 3MF files (3MF core spec; written here, read by lib3mf) for print services and
// slicers: one named mesh object and build item per part, in millimetres, each with its colour
// as a base material.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "mesh_io.h"

namespace gk {

// Writes parts (ScenePart: name, mesh, linear RGBA colour, stored as sRGB) to a .3mf, through
// writeFileAtomic. Parts without triangles are left out (3MF has no empty objects). Throws
// GeomError "cannot write 'PATH': WHY" (invalid mesh, lib3mf error, I/O); then nothing changed.
void save3mf(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place = nullptr);
// save3mf in two steps: checks the parts and copies them into a 3MF model now (throwing as
// save3mf does), and returns the rest, which zips the package and writes it. The rest holds no
// reference to the parts, so it may run on another thread while they change or go.
std::function<void()> prepare3mf(const std::vector<ScenePart>& parts, const std::string& path,
                                 OutputPlace* place = nullptr);

// One object read back from a 3MF: its name, its mesh (welded as stored) and its colour (sRGB
// bytes, -1 when it has none).
struct Object3mf {
  std::string name;
  Mesh mesh;
  int rgb[3] = {-1, -1, -1};
  int alpha = -1;  // 255 opaque
};
// Reads every mesh object of a 3MF with lib3mf, for tests and checks. Throws GeomError.
std::vector<Object3mf> read3mf(const std::string& path);

}  // namespace gk
