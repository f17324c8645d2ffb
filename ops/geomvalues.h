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
  size_t shadowBuilds = 0;  // pairs built, for WorkMeter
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
  // With the scene and shadows it has built (WorkMeter accounts them as they are made).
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

// Both charge the result's bytes as an allocation (Interp::checkAlloc: --max-memory, and a step
// per 64 bytes, about the time it takes to fill them) before making it.
inline Value newMesh(Interp& I, gk::Mesh m) {
  I.checkAlloc(m.V.size() * sizeof(gk::V3) + m.F.size() * 12);
  MeshObj* o = I.make<MeshObj>();
  o->mesh = std::move(m);
  I.heap.account(o->bytes());
  return Value::Ref(T::Mesh, o);
}

inline Value newLines(Interp& I, gk::Lines l) {
  I.checkAlloc(l.size() * sizeof(gk::Seg));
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

// Charges work an operator measured itself, in ~15 ns units: a step per 64 (see WorkMeter).
inline void chargeWork(Interp& I, double units) { I.chargeSteps(uint64_t(std::min(units, 1e18)) / 64); }

// What a geometry operator's work costs under --max-steps and --max-memory. A plain step is
// ~15 ns, and these operators run for milliseconds (fuzz_eval found a loop of unionvolume
// running minutes within 100 000 steps), so each charges about a step per microsecond of work:
//   - building a mesh's Embree scene: a step per 8 triangles (~1 us; 19 ms for 70k triangles);
//   - building a demoulding shadow pair: a step per 16 grid cells and per 8 triangles;
//   - queries on a scene: a step per 16 units of Scene::work (a query, or 16 triangles tested);
//   - other work an operator measures (add(), in ~15 ns units): a step per 64.
// A scene or shadow made here is accounted against --max-memory (VMerror past it; it stays
// cached in its mesh until the mesh is collected). Bodies get scenes and shadows through
// scene()/shadow() and call done() before pushing their results; an error on the way charges
// nothing more.
class WorkMeter {
 public:
  explicit WorkMeter(Interp& I) : I_(I) {}
  const gk::Scene& scene(const Value& mesh) {
    MeshObj* m = meshOf(mesh);
    if (!m->scene) {
      kernel(Err::rangecheck, [&]() -> const gk::Scene& { return m->getScene(); });
      steps_ += m->mesh.F.size() / 8;
      bytes_ += m->scene->bytes();
    }
    const gk::Scene& s = *m->scene;
    for (auto& q : seen_)
      if (q.first == &s) return s;
    seen_.push_back({&s, s.work()});
    return s;
  }
  const gk::Shadow& shadow(const Value& mesh, gk::V3 dir, double d) {
    MeshObj* m = meshOf(mesh);
    const size_t before = m->shadowBuilds;
    const gk::Shadow& sh = m->getShadow(dir, d);
    if (m->shadowBuilds != before) {
      // a new pair (at most 8 kept: what was dropped is left for the next collection)
      steps_ += 2 * sh.cells() / 16 + m->mesh.F.size() / 8;
      bytes_ += 2 * sh.cells() * sizeof(float);
    }
    return sh;
  }
  void add(double units) { units_ += units; }
  // Charges work known before it starts (a step per 64 units), so --max-steps refuses it first.
  void prepay(double units) { chargeWork(I_, units); }
  void done() {
    uint64_t q = 0;
    for (auto& s : seen_) q += s.first->work() - s.second;
    seen_.clear();
    const uint64_t steps = steps_ + q / 16 + uint64_t(std::min(units_, 1e18)) / 64;
    units_ = steps_ = 0;
    if (bytes_) {
      I_.heap.account(bytes_);
      bytes_ = 0;
      I_.checkAlloc(0);
    }
    I_.chargeSteps(steps);
  }

 private:
  Interp& I_;
  std::vector<std::pair<const gk::Scene*, uint64_t>> seen_;
  uint64_t steps_ = 0;
  size_t bytes_ = 0;
  double units_ = 0;
};

}  // namespace gml
