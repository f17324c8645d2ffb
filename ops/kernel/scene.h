// scene.h: an Embree 3 acceleration structure over a gk::Mesh, built once, for ray casts
// (all hits along a line) and closest-point / unsigned-distance queries. Thread-safe to query.
#pragma once
#include "geom.h"

#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

// Opaque Embree handles, so users of this header need not include Embree.
typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;

namespace gk {

// The one Embree device of the process, created on first use (scene.cpp).
RTCDevice embreeDevice();

// Precision. The mesh is kept in double; Embree gets a float copy and only decides WHICH
// triangles a ray crosses (robust mode, watertight at shared edges) and which BVH nodes a
// point query visits. Every number returned is then recomputed in double from the double
// triangle: hit distances are the ray/triangle-plane intersection, distances come from an
// exact closest-point-on-triangle. Float only matters where the ray meets a triangle within
// float rounding (~1e-7 of the scene size) of its edge: there the crossing may be attributed
// to the neighbour, which gives the same distance after merging.
//
// Hits that are equal within mergeTolerance() (1e-6 of the scene's bounding-box diagonal)
// are merged into one, so a ray through a shared edge or vertex reports one crossing.
class Scene {
 public:
  // Embree BVH build quality. Medium is the default: see scene.cpp for the measurement.
  // Low (Embree's Morton builder) builds faster, for a scene used for a single batch of rays.
  enum class Quality { Low, Medium, High };
  // Builds the BVH. Throws GeomError on an out-of-range vertex index. Triangles with
  // non-finite or coincident vertices are accepted and simply never hit. An empty mesh gives
  // a scene that nothing hits.
  explicit Scene(const Mesh& mesh, Quality quality = Quality::Medium);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Scene(Scene&& other) noexcept;
  Scene& operator=(Scene&& other) noexcept;

  // All distinct hit distances t in [tmin, tmax] along origin + t * normalized(dir), sorted
  // ascending, merged within mergeTolerance(). tmin and tmax may be infinite (a whole line is
  // hits(p, d, -inf, inf)). A zero or non-finite dir gives no hits.
  std::vector<double> hits(V3 origin, V3 dir, double tmin, double tmax) const;
  // Same, appending into `out` (cleared first), to avoid an allocation per call in loops.
  void hits(V3 origin, V3 dir, double tmin, double tmax, std::vector<double>& out) const;

  // Whether the ray origin + t * dir, 0 <= t <= tmax, meets any triangle: one Embree
  // occlusion query, stopping at the first hit (no distances are recomputed, so a hit within
  // float rounding of the origin may go either way).
  bool occluded(V3 origin, V3 dir, double tmax = std::numeric_limits<double>::infinity()) const;

  // Unsigned distance from p to the surface; returns maxDist when nothing is closer than
  // maxDist (and +inf on an empty scene). Exact in double up to the last few ulps.
  double distance(V3 p, double maxDist = std::numeric_limits<double>::infinity()) const;

  // Bounds on the distance from p, cheaper than the distance for a point far from the
  // surface: lo <= distance <= hi with lo >= (1 - tol) * hi (tol at most 0.5). The search
  // stops shrinking at (1 - tol) of the best distance found, so it opens few leaves (support
  // and clearance ask with tol 0.1: a bound decides them). When nothing lies within maxDist,
  // hi is +inf and lo is maxDist.
  struct Bounds {
    double lo, hi;
  };
  Bounds distanceBounds(V3 p, double maxDist, double tol) const;

  struct Nearest {
    bool found = false;  // false when no triangle lies within maxDist
    V3 point;            // the closest point on the surface
    double distance = std::numeric_limits<double>::infinity();
    uint32_t triangle = 0;  // index into mesh().F
  };
  // The closest surface point to p within maxDist.
  Nearest closestPoint(V3 p, double maxDist = std::numeric_limits<double>::infinity()) const;

  // Inside test for a point by the parity of crossings along three fixed, generic
  // directions, majority vote: exact for closed meshes (away from the surface), a sensible
  // guess for open or holed ones.
  bool inside(V3 p) const;

  const Mesh& mesh() const { return mesh_; }
  const Box& bounds() const { return box_; }
  // Length of the bounding-box diagonal (1 for an empty scene): the yardstick for tolerances.
  double scale() const { return scale_; }
  double mergeTolerance() const { return 1e-6 * scale_; }
  // Work done by the queries so far, for --max-steps: 16 a query (hits, occluded, point
  // query) plus 1 a triangle it tested (each ~30-50 ns). Counted from every thread.
  uint64_t work() const {
    uint64_t n = 0;
    for (const WorkSlot& w : work_) n += w.n.load(std::memory_order_relaxed);
    return n;
  }
  // Roughly the bytes the scene holds: Embree's BVH and float vertices, and its copy of the mesh.
  size_t bytes() const { return mesh_.F.size() * 108 + mesh_.V.size() * 40; }

 private:
  Mesh mesh_;
  Box box_;
  double scale_ = 1;
  double floatSlack_ = 0;  // max |v - float(v)| over the vertices: float BVH bounds vs double
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  // One counter per cache line, threads spread over them, so two threads querying at once do
  // not contend for one line on every query.
  struct alignas(64) WorkSlot {
    std::atomic<uint64_t> n{0};
  };
  mutable WorkSlot work_[4];
  void addWork(uint64_t n) const;
  void release();
  void pointQuery(V3 p, double maxDist, double keep, Nearest& r) const;
};

}  // namespace gk
