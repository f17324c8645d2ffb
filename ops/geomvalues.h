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
  struct ShadowEntry {
    gk::V3 dir;
    double d;
    std::unique_ptr<gk::Shadow> shadow;
  };
  std::vector<ShadowEntry> shadows;
  size_t shadowBuilds = 0;  // pairs built, for shadowOf
  const gk::Shadow& getShadow(gk::V3 dir, double d) {
    dir = gk::normalized(dir);
    for (auto& e : shadows)
      if (e.d == d && e.dir.x == dir.x && e.dir.y == dir.y && e.dir.z == dir.z) return *e.shadow;
    // Built with its opposite (-dir) in one raster pass: the other half of a plane needs it.
    while (shadows.size() >= 8) shadows.erase(shadows.begin(), shadows.begin() + 2);
    ++shadowBuilds;
    auto other = std::make_unique<gk::Shadow>();
    auto sh = std::make_unique<gk::Shadow>(mesh, dir, d, 0, other.get());
    shadows.push_back({-dir, d, std::move(other)});
    shadows.push_back({dir, d, std::move(sh)});
    return *shadows.back().shadow;
  }
  // With the scene and shadows it has built (sceneOf and shadowOf account them as they are made).
  size_t bytes() const override {
    size_t n = sizeof(*this) + mesh.V.capacity() * sizeof(gk::V3) + mesh.F.capacity() * 12;
    if (scene) n += scene->bytes();
    for (const auto& e : shadows) n += e.shadow->cells() * sizeof(float);
    return n;
  }
  std::string describe() const override { return "-mesh:" + std::to_string(mesh.F.size()) + " tris-"; }
};

struct LinesObj : Obj {
  gk::Lines lines;
  size_t bytes() const override { return sizeof(*this) + lines.capacity() * sizeof(gk::Seg); }
  std::string describe() const override { return "-lines:" + std::to_string(lines.size()) + "-"; }
};

// Node balls: a centre and a radius each (the bounds of solidifyat's node hulls, the balls the
// clearance loop cuts). Held as the kernels take them: zero-length segments, a = b, ra = rb = R.
struct BallsObj : Obj {
  gk::Lines balls;
  size_t bytes() const override { return sizeof(*this) + balls.capacity() * sizeof(gk::Seg); }
  std::string describe() const override { return "-balls:" + std::to_string(balls.size()) + "-"; }
};

// A set of 3D points (the failing points of a clearance check).
struct PointsObj : Obj {
  std::vector<gk::V3> points;
  size_t bytes() const override { return sizeof(*this) + points.capacity() * sizeof(gk::V3); }
  std::string describe() const override { return "-points:" + std::to_string(points.size()) + "-"; }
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
inline const gk::Lines& ballsOf(const Value& v) { return static_cast<BallsObj*>(v.ref.obj)->balls; }
inline const std::vector<gk::V3>& pointsOf(const Value& v) { return static_cast<PointsObj*>(v.ref.obj)->points; }

// A geometry value of the given type holding payload (moved into member), its bytes charged as an
// allocation (Interp::checkAlloc: --max-memory, and a step per 64 bytes, about the time it takes
// to fill them) before it is made.
template <class O, class P>
Value newGeomValue(Interp& I, T type, P O::*member, P payload, size_t bytes) {
  I.checkAlloc(bytes);
  O* o = I.make<O>();
  o->*member = std::move(payload);
  I.heap.account(o->bytes());
  return Value::Ref(type, o);
}

inline Value newMesh(Interp& I, gk::Mesh m) {
  const size_t bytes = m.V.size() * sizeof(gk::V3) + m.F.size() * 12;
  return newGeomValue(I, T::Mesh, &MeshObj::mesh, std::move(m), bytes);
}
// One entry of a report dictionary (a kernel's figures): a count becomes an integer, a measure a
// real, a yes or no a boolean; any other value goes in as it is.
struct Entry {
  const char* key;
  Value v;
  template <std::integral N>
  requires(!std::same_as<N, bool>) Entry(const char* k, N n) : key(k), v(Value::Int(int64_t(n))) {}
  Entry(const char* k, double x) : key(k), v(Value::Real(x)) {}
  Entry(const char* k, bool b) : key(k), v(Value::Bool(b)) {}
  Entry(const char* k, Value x) : key(k), v(x) {}
};
// The entries put into d in order (the order names are interned and slots taken in).
inline void putAll(Value& d, std::initializer_list<Entry> entries) {
  for (const Entry& e : entries) d.dict()->put(Value::Name(intern(e.key)), e.v);
}
// A new report dictionary holding the entries; capacity as maxlength reports it.
inline Value newReport(Interp& I, uint32_t capacity, std::initializer_list<Entry> entries) {
  Value d = I.newDict(capacity);
  putAll(d, entries);
  return d;
}

inline Value newLines(Interp& I, gk::Lines l) {
  const size_t bytes = l.size() * sizeof(gk::Seg);
  return newGeomValue(I, T::Lines, &LinesObj::lines, std::move(l), bytes);
}
inline Value newBalls(Interp& I, gk::Lines b) {
  const size_t bytes = b.size() * sizeof(gk::Seg);
  return newGeomValue(I, T::Balls, &BallsObj::balls, std::move(b), bytes);
}
inline Value newPoints(Interp& I, std::vector<gk::V3> p) {
  const size_t bytes = p.size() * sizeof(gk::V3);
  return newGeomValue(I, T::Points, &PointsObj::points, std::move(p), bytes);
}

// Runs a kernel call, turning its GeomError into a PostScript error with the kernel's message.
// A WorkLimitError goes on to the dispatcher's meter, which makes it limitcheck (registry.cpp).
template <class F>
auto kernel(Err code, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const gk::WorkLimitError&) {
    throw;
  } catch (const gk::GeomError& e) {
    raise(code, e.what());
  }
}

// A mesh's Embree scene, built on its first use and kept in the mesh: the build is an item a
// triangle (~19 ms for 70k triangles), ticked before it starts, and the scene's bytes count
// against --max-memory (VMerror past it) until the mesh is collected. Its queries tick their
// own work (Scene::addWork).
inline const gk::Scene& sceneOf(Interp& I, const Value& mesh) {
  MeshObj* m = meshOf(mesh);
  if (!m->scene) {
    gk::tick(Cost::Item, m->mesh.F.size());
    kernel(Err::rangecheck, [&]() -> const gk::Scene& { return m->getScene(); });
    I.heap.account(m->scene->bytes());
    I.checkAlloc(0);
  }
  return *m->scene;
}

// A demoulding shadow of the mesh, built with its opposite in one raster pass when not kept
// already (the build ticks a probe per cell of the pair and an item per triangle rastered,
// before it rasters), and the pair's bytes against --max-memory (at most 8 are kept; what was
// dropped is left for the next collection).
inline const gk::Shadow& shadowOf(Interp& I, const Value& mesh, gk::V3 dir, double d) {
  MeshObj* m = meshOf(mesh);
  const size_t before = m->shadowBuilds;
  const gk::Shadow& sh = kernel(Err::rangecheck, [&]() -> const gk::Shadow& { return m->getShadow(dir, d); });
  if (m->shadowBuilds != before) {
    I.heap.account(2 * sh.cells() * sizeof(float));
    I.checkAlloc(0);
  }
  return sh;
}

}  // namespace gml
