// geomvalues.h: the heap objects behind the geometry values mesh, lines, ray and plane, and
// helpers for operator bodies to read and make them. A mesh builds its Embree scene on first
// use and keeps it, so an artefact is indexed once however many operators cast against it.
#pragma once
#include <memory>

#include "fit.h"
#include "geom.h"
#include "opkit.h"
#include "scene.h"

namespace gml {

struct MeshObj : Obj {
  gk::Mesh mesh;
  std::unique_ptr<gk::Scene> scene;
  const gk::Scene& getScene() {
    if (!scene) scene = std::make_unique<gk::Scene>(mesh);
    return *scene;
  }
  // Demoulding shadows, kept per (direction, distance): the parting-plane search and both
  // halves of every plane it builds share them (at most 8 kept; each ~0.3 MB for a 60 mm scan).
  struct ShadowEntry { gk::V3 dir; double d; std::unique_ptr<gk::Shadow> shadow; };
  std::vector<ShadowEntry> shadows;
  const gk::Shadow& getShadow(gk::V3 dir, double d) {
    dir = gk::normalized(dir);
    for (auto& e : shadows)
      if (e.d == d && e.dir.x == dir.x && e.dir.y == dir.y && e.dir.z == dir.z) return *e.shadow;
    // Built with its opposite (-dir) in one raster pass: the other half of a plane needs it.
    while (shadows.size() >= 8) shadows.erase(shadows.begin(), shadows.begin() + 2);
    auto other = std::make_unique<gk::Shadow>();
    auto sh = std::make_unique<gk::Shadow>(mesh, dir, d, 0, other.get());
    shadows.push_back({-dir, d, std::move(other)});
    shadows.push_back({dir, d, std::move(sh)});
    return *shadows.back().shadow;
  }
  size_t bytes() const override { return sizeof(*this) + mesh.V.capacity() * sizeof(gk::V3) + mesh.F.capacity() * 12; }
  std::string describe() const override { return "-mesh:" + std::to_string(mesh.F.size()) + " tris-"; }
};

struct LinesObj : Obj {
  gk::Lines lines;
  size_t bytes() const override { return sizeof(*this) + lines.capacity() * sizeof(gk::Seg); }
  std::string describe() const override { return "-lines:" + std::to_string(lines.size()) + "-"; }
};

struct RayObj : Obj {
  gk::Ray ray;
  size_t bytes() const override { return sizeof(*this); }
  std::string describe() const override;
};

struct PlaneObj : Obj {
  gk::Plane plane;
  size_t bytes() const override { return sizeof(*this); }
  std::string describe() const override;
};

inline gk::V3 toV3(const Value& v) { return {v.v[0], v.v[1], v.type == T::Vec3 ? v.v[2] : 0.0}; }
inline Value fromV3(gk::V3 p) { return Value::Vec3(p.x, p.y, p.z); }

inline MeshObj* meshOf(const Value& v) { return static_cast<MeshObj*>(v.ref.obj); }
inline LinesObj* linesOf(const Value& v) { return static_cast<LinesObj*>(v.ref.obj); }

inline Value newMesh(Interp& I, gk::Mesh m) {
  MeshObj* o = I.make<MeshObj>();
  o->mesh = std::move(m);
  I.heap.account(o->bytes());
  return Value::Ref(T::Mesh, o);
}

inline Value newLines(Interp& I, gk::Lines l) {
  LinesObj* o = I.make<LinesObj>();
  o->lines = std::move(l);
  I.heap.account(o->bytes());
  return Value::Ref(T::Lines, o);
}

// Runs a kernel call, turning its GeomError into a PostScript error with the kernel's message.
template <class F>
auto kernel(Err code, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const gk::GeomError& e) {
    raise(code, e.what());
  }
}

}  // namespace gml
