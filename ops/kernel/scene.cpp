// scene.cpp: Embree 3 scene over a double-precision mesh: all-hits ray casts via an intersect
// filter, and closest-point queries via rtcPointQuery with an exact point-triangle callback.
#include "scene.h"
#include "work.h"

#include "fptraps.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <utility>

namespace gk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Build quality: MEDIUM, because HIGH's slower build bought no faster ray casts or distance
// queries on a dense sphere; Scene::Quality::High is there to re-measure (bench_lattice).

void checkDevice(RTCDevice dev, const char* what) {
  RTCError e = rtcGetDeviceError(dev);
  if (e != RTC_ERROR_NONE) throw GeomError(std::string("Embree error ") + std::to_string(int(e)) + " while " + what);
}

// The point a + e (num / den) on an edge from a, or a itself when den is not positive (the edge
// is degenerate).
V3 onEdge(V3 a, V3 e, double num, double den) { return den > 0 ? a + e * (num / den) : a; }

// Closest point to p on triangle (a, b, c), double precision (Ericson, RTCD 5.1.5). Handles
// degenerate triangles (it then returns a point on an edge or vertex).
V3 closestOnTriangle(V3 p, V3 a, V3 b, V3 c) {
  V3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  V3 bp = p - b;
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return onEdge(a, ab, d1, d1 - d3);
  V3 cp = p - c;
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return onEdge(a, ac, d2, d2 - d6);
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return onEdge(b, c - b, d4 - d3, (d4 - d3) + (d5 - d6));
  double sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate (collinear) triangle: best of the three edges
    auto onSeg = [&](V3 s, V3 e) {
      V3 se = e - s;
      double l2 = dot(se, se);
      double t = l2 > 0 ? std::clamp(dot(p - s, se) / l2, 0.0, 1.0) : 0.0;
      return s + se * t;
    };
    V3 q[3] = {onSeg(a, b), onSeg(b, c), onSeg(c, a)};
    V3 best = q[0];
    for (int i = 1; i < 3; ++i)
      if (norm(p - q[i]) < norm(p - best)) best = q[i];
    return best;
  }
  double v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

// --- ray casting: an intersect filter records every candidate hit and rejects it, so
// traversal continues and visits all triangles along the ray.
struct RawHit {
  float t;
  unsigned prim;
};
struct HitContext {
  RTCIntersectContext ctx;  // must be first: Embree hands us a pointer to it
  std::vector<RawHit>* out;
};

void recordAndReject(const RTCFilterFunctionNArguments* args) {
  auto* hc = reinterpret_cast<HitContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    hc->out->push_back({RTCRayN_tfar(args->ray, args->N, i), RTCHitN_primID(args->hit, args->N, i)});
    args->valid[i] = 0;
  }
}

// --- point queries
struct QueryState {
  const Mesh* mesh;
  V3 p;
  double slack;  // |p - float(p)| plus rounding: keeps Embree's float culling conservative
  double best;
  uint32_t tri;
  V3 point;
  double keep = 1;      // the search radius is keep * best (distanceBounds' tolerance)
  uint64_t tested = 0;  // triangles the callback saw (Scene::work)
};

float roundUp(double r) {
  if (!std::isfinite(r)) return INFINITY;
  float f = float(r);
  return double(f) >= r ? f : std::nextafter(f, INFINITY);
}

// The float ray Embree casts from o (the entry into the scene's box) along the unit u, len long.
RTCRay floatRay(V3 o, V3 u, double len) {
  RTCRay r;
  r.org_x = float(o.x);
  r.org_y = float(o.y);
  r.org_z = float(o.z);
  r.dir_x = float(u.x);
  r.dir_y = float(u.y);
  r.dir_z = float(u.z);
  r.tnear = 0.0f;
  r.tfar = roundUp(len);
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

bool pointQueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<QueryState*>(args->userPtr);
  ++q->tested;
  const auto& f = q->mesh->F[args->primID];
  V3 c = closestOnTriangle(q->p, q->mesh->V[f[0]], q->mesh->V[f[1]], q->mesh->V[f[2]]);
  double d = norm(q->p - c);
  if (!(d < q->best)) return false;
  q->best = d;
  q->tri = args->primID;
  q->point = c;
  args->query->radius = roundUp((q->keep * d + q->slack) * (1 + 1e-6));
  return true;
}

}  // namespace

// One Embree device for the process (creating a device starts a thread pool): every Scene and
// the renderer's scenes. Each Scene retains it, so it lives as long as the last Scene even
// during static destruction.
RTCDevice embreeDevice() {
  static std::mutex m;
  static RTCDevice dev = nullptr;
  std::lock_guard<std::mutex> lock(m);
  if (!dev) {
    // Traps off while the device starts: threads it starts would inherit the caller's mask.
    FpTrapsOff fpOff;
    dev = rtcNewDevice("verbose=0");
    if (!dev) throw GeomError("Embree: cannot create a device: " + std::to_string(int(rtcGetDeviceError(nullptr))));
  }
  return dev;
}

Scene::Scene(const Mesh& mesh, Quality quality) : mesh_(mesh) {
  const size_t nv = mesh_.V.size(), nf = mesh_.F.size();
  if (nv > 0xFFFFFFFFu || nf > 0xFFFFFFFFu) throw GeomError("mesh too large for the ray-casting scene");
  // The box of the referenced finite vertices, with plain comparisons: Box::add's fmin/fmax
  // are library calls, which made this loop most of the set-up outside Embree.
  std::vector<uint8_t> used(nv, 0);
  for (const auto& f : mesh_.F)
    for (uint32_t i : f) {
      if (i >= nv)
        throw GeomError("mesh has a vertex index " + std::to_string(i) + " but only " + std::to_string(nv) +
                        " vertices");
      used[i] = 1;
    }
  V3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (size_t i = 0; i < nv; ++i) {
    const V3& v = mesh_.V[i];
    if (!used[i] || !(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) continue;
    lo = {v.x < lo.x ? v.x : lo.x, v.y < lo.y ? v.y : lo.y, v.z < lo.z ? v.z : lo.z};
    hi = {v.x > hi.x ? v.x : hi.x, v.y > hi.y ? v.y : hi.y, v.z > hi.z ? v.z : hi.z};
  }
  if (lo.x <= hi.x) box_.min = lo, box_.max = hi;
  scale_ = box_.empty() ? 1.0 : std::max(norm(box_.size()), 1e-300);

  device_ = embreeDevice();
  rtcRetainDevice(device_);
  scene_ = rtcNewScene(device_);
  try {
    checkDevice(device_, "creating a scene");
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, quality == Quality::High  ? RTC_BUILD_QUALITY_HIGH
                                    : quality == Quality::Low ? RTC_BUILD_QUALITY_LOW
                                                              : RTC_BUILD_QUALITY_MEDIUM);
    if (nf > 0) {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      // float3 with a 16-byte stride: Embree may load 16 bytes at each vertex, and this way
      // even the last vertex's load stays inside the buffer.
      auto* vb = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 4 * sizeof(float), nv));
      auto* ib = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nf));
      if (!vb || !ib) {
        rtcReleaseGeometry(g);
        checkDevice(device_, "allocating mesh buffers");
        throw GeomError("Embree: cannot allocate mesh buffers");
      }
      double slack2 = 0;
      for (size_t i = 0; i < nv; ++i) {
        const V3& v = mesh_.V[i];
        const float x = float(v.x), y = float(v.y), z = float(v.z);
        vb[4 * i + 0] = x;
        vb[4 * i + 1] = y;
        vb[4 * i + 2] = z;
        vb[4 * i + 3] = 0.0f;
        const double ex = v.x - x, ey = v.y - y, ez = v.z - z, e2 = ex * ex + ey * ey + ez * ez;
        if (std::isfinite(e2) && e2 > slack2) slack2 = e2;  // finite first: a NaN compared raises FE_INVALID
      }
      floatSlack_ = std::sqrt(slack2);
      for (size_t i = 0; i < nf; ++i)
        for (int k = 0; k < 3; ++k) ib[3 * i + k] = mesh_.F[i][k];
      rtcSetGeometryIntersectFilterFunction(g, recordAndReject);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    {
      FpTrapsOff fpOff;
      rtcCommitScene(scene_);
    }
    checkDevice(device_, "building the scene");
  } catch (...) {
    release();
    throw;
  }
}

void Scene::release() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

Scene::~Scene() { release(); }

Scene::Scene(Scene&& o) noexcept
    : mesh_(std::move(o.mesh_)),
      box_(o.box_),
      scale_(o.scale_),
      floatSlack_(o.floatSlack_),
      device_(o.device_),
      scene_(o.scene_) {
  o.device_ = nullptr;
  o.scene_ = nullptr;
}

Scene& Scene::operator=(Scene&& o) noexcept {
  if (this != &o) {
    release();
    mesh_ = std::move(o.mesh_);
    box_ = o.box_;
    scale_ = o.scale_;
    floatSlack_ = o.floatSlack_;
    device_ = std::exchange(o.device_, nullptr);
    scene_ = std::exchange(o.scene_, nullptr);
  }
  return *this;
}

void Scene::addWork(uint64_t n) const {
  tick(Cost::Probe, n);  // the running operator's meter: --max-steps stops a long run of queries
  static std::atomic<unsigned> threads{0};
  thread_local const unsigned slot = threads.fetch_add(1, std::memory_order_relaxed) % 4;
  work_[slot].n.fetch_add(n, std::memory_order_relaxed);
}

std::vector<double> Scene::hits(V3 origin, V3 dir, double tmin, double tmax) const {
  std::vector<double> out;
  hits(origin, dir, tmin, tmax, out);
  return out;
}

void Scene::hits(V3 origin, V3 dir, double tmin, double tmax, std::vector<double>& out) const {
  out.clear();
  if (!scene_ || mesh_.F.empty() || box_.empty()) return;
  const double len = norm(dir);
  if (!(len > 0) || !std::isfinite(len)) return;
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) return;
  const V3 u = dir / len;

  // Clip the query to the (slightly padded) scene box in double, and start the float ray at
  // the entry point, so float precision is relative to the scene, not to the query origin.
  const double pad = 1e-4 * scale_;
  double t0 = tmin, t1 = tmax;
  if (!slab(origin, u, box_.min - V3{pad, pad, pad}, box_.max + V3{pad, pad, pad}, t0, t1)) return;
  const V3 o = origin + u * t0;

  thread_local std::vector<RawHit> raw;
  raw.clear();
  HitContext hc;
  rtcInitIntersectContext(&hc.ctx);
  hc.out = &raw;
  RTCRayHit rh;
  rh.ray = floatRay(o, u, (t1 - t0) + pad);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  {
    FpTrapsOff fpOff;
    rtcIntersect1(scene_, &hc.ctx, &rh);
  }
  addWork(16 + raw.size());

  // Recompute each distance in double from the double triangle; keep Embree's float value
  // when the ray runs (nearly) in the triangle's plane or the two disagree grossly.
  const V3 of{double(rh.ray.org_x), double(rh.ray.org_y), double(rh.ray.org_z)};
  const double floatShift = dot(of - o, u);  // Embree's t is measured from float(o)
  for (const RawHit& h : raw) {
    const auto& f = mesh_.F[h.prim];
    V3 a = mesh_.V[f[0]], b = mesh_.V[f[1]], c = mesh_.V[f[2]];
    V3 n = cross(b - a, c - a);
    double den = dot(n, u), nn = norm(n);
    double tf = double(h.t) + floatShift;
    double t = tf;
    if (nn > 0 && std::fabs(den) > 1e-6 * nn) {
      double td = dot(n, a - o) / den;
      if (std::fabs(td - tf) < 1e-3 * scale_) t = td;
    }
    t += t0;
    if (t >= tmin && t <= tmax) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  // Merge runs of equal distances (shared edges and vertices, spatial-split duplicates).
  const double tol = mergeTolerance();
  size_t w = 0;
  for (size_t i = 0; i < out.size();) {
    size_t j = i + 1;
    double sum = out[i];
    while (j < out.size() && out[j] - out[i] <= tol) sum += out[j++];
    out[w++] = sum / double(j - i);
    i = j;
  }
  out.resize(w);
}

bool Scene::occluded(V3 origin, V3 dir, double tmax) const {
  if (!scene_ || mesh_.F.empty() || box_.empty() || !(tmax >= 0)) return false;
  const double len = norm(dir);
  if (!(len > 0) || !std::isfinite(len)) return false;
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) return false;
  const V3 u = dir / len;
  // As in hits(): clipped to the padded box in double, the float ray starting at the entry.
  const double pad = 1e-4 * scale_;
  double t0 = 0, t1 = tmax;
  if (!slab(origin, u, box_.min - V3{pad, pad, pad}, box_.max + V3{pad, pad, pad}, t0, t1)) return false;
  const V3 o = origin + u * t0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = floatRay(o, u, (t1 - t0) + pad);
  {
    FpTrapsOff fpOff;
    rtcOccluded1(scene_, &ctx, &r);
  }
  addWork(16);
  return r.tfar == -INFINITY;  // Embree marks an occluded ray so
}

// The point query behind closestPoint and distanceBounds: the search radius shrinks to keep
// times the best distance so far (keep = 1: exact). Fills r when a triangle is nearer than maxDist.
void Scene::pointQuery(V3 p, double maxDist, double keep, Nearest& r) const {
  if (!scene_ || mesh_.F.empty() || !(maxDist > 0)) return;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
  RTCPointQuery q;
  q.x = float(p.x);
  q.y = float(p.y);
  q.z = float(p.z);
  q.time = 0.0f;
  V3 pf{double(q.x), double(q.y), double(q.z)};
  // Embree culls with float bounds of float vertices around float(p): widen its radius by
  // both roundings so that no triangle closer in double is ever culled.
  QueryState st{&mesh_, p, norm(p - pf) + floatSlack_ + 1e-7 * scale_, maxDist, 0, {}, keep};
  q.radius = roundUp((maxDist + st.slack) * (1 + 1e-6));
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  {
    FpTrapsOff fpOff;
    rtcPointQuery(scene_, &q, &ctx, pointQueryCallback, &st);
  }
  addWork(16 + st.tested);
  if (st.best < maxDist) {
    r.found = true;
    r.point = st.point;
    r.distance = st.best;
    r.triangle = st.tri;
  }
}

Scene::Nearest Scene::closestPoint(V3 p, double maxDist) const {
  Nearest r;
  pointQuery(p, maxDist, 1, r);
  return r;
}

Scene::Bounds Scene::distanceBounds(V3 p, double maxDist, double tol) const {
  const double keep = 1 - std::clamp(tol, 0.0, 0.5);
  Nearest r;
  pointQuery(p, maxDist, keep, r);
  // Nothing nearer than maxDist: the radius never shrank, so every triangle within it was seen.
  if (!r.found) return {std::max(maxDist, 0.0), kInf};
  // Every triangle left unvisited lies beyond the final radius, keep * best.
  return {keep * r.distance, r.distance};
}

double Scene::distance(V3 p, double maxDist) const {
  Nearest n = closestPoint(p, maxDist);
  return n.found ? n.distance : maxDist;
}

bool Scene::inside(V3 p) const {
  // Three fixed directions that no lattice or axis-aligned feature is parallel to.
  static const V3 dirs[3] = {normalized(V3{0.5773, 0.6172, 0.5345}), normalized(V3{-0.7071, 0.1104, 0.6983}),
                             normalized(V3{0.2113, -0.9005, -0.3801})};
  thread_local std::vector<double> buf;
  int votes = 0;
  for (const V3& d : dirs) {
    hits(p, d, 0, kInf, buf);
    votes += int(buf.size() % 2);
  }
  return votes >= 2;
}

}  // namespace gk
