// render.cpp: the preview renderer. Its own Embree scene (one geometry a part, its geometry ID
// the part's index, so a hit names its colour), built at low quality since it serves one batch
// of rays; one primary ray a pixel and one shadow ray a hit, rows spread over the threads.
#include "render.h"
#include "scene.h"

#include "fptraps.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "parallel.h"

namespace gk {
namespace {

// Owns the scene and releases it however render() leaves.
struct SceneHandle {
  RTCScene s = nullptr;
  ~SceneHandle() {
    if (s) rtcReleaseScene(s);
  }
};

void addPart(RTCDevice dev, RTCScene scene, const Mesh& m, unsigned id) {
  if (m.F.empty()) return;
  for (const auto& f : m.F)
    for (uint32_t i : f)
      if (i >= m.V.size()) throw GeomError("render: a part has a triangle that refers to a missing vertex");
  RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  // float3 with a 16-byte stride, so Embree's 16-byte loads stay inside the buffer.
  auto* vb =
      static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 16, m.V.size()));
  auto* ib =
      static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, m.F.size()));
  if (!vb || !ib) {
    rtcReleaseGeometry(g);
    throw GeomError("Embree: cannot allocate the render buffers");
  }
  for (size_t i = 0; i < m.V.size(); ++i) {
    vb[4 * i] = float(m.V[i].x), vb[4 * i + 1] = float(m.V[i].y), vb[4 * i + 2] = float(m.V[i].z), vb[4 * i + 3] = 0;
  }
  std::memcpy(ib, m.F.data(), 12 * m.F.size());
  rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_LOW);
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(scene, g, id);
  rtcReleaseGeometry(g);
}

// Linear [0, 1] to an sRGB byte through a table (a pow a channel was ~1/5 of the shading).
struct SrgbTable {
  static constexpr int N = 4096;
  uint8_t v[N + 1];
  SrgbTable() {
    for (int i = 0; i <= N; ++i) {
      const double lin = double(i) / N;
      const double s = lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
      v[i] = uint8_t(std::lround(255 * s));
    }
  }
};
inline uint8_t toSrgb(double lin) {
  static const SrgbTable t;
  return t.v[int(std::clamp(lin, 0.0, 1.0) * SrgbTable::N + 0.5)];
}

bool finite(V3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The camera's right, up and back (towards the eye) unit vectors.
struct Frame {
  V3 right, up, back;
};
Frame cameraFrame(const Camera& c) {
  const V3 back = normalized(c.eye - c.target);
  const V3 right = normalized(cross(c.up, back));
  if (!(norm(right) > 0.5)) throw GeomError("render: the camera's up lies along its view");
  return {right, cross(back, right), back};
}

}  // namespace

Camera fitCamera(Camera cam, const Box& box, double aspect) {
  if (box.empty()) throw GeomError("render: nothing to draw (no triangles)");
  if (!(norm(cam.up) > 0) || !finite(cam.up)) cam.up = {0, 0, 1};
  cam.up = normalized(cam.up);
  if (!(cam.fovDeg > 1 && cam.fovDeg < 170))
    throw GeomError("render: the field of view must lie between 1 and 170 degrees");
  const V3 centre = (box.min + box.max) * 0.5;
  if (!finite(cam.target)) cam.target = centre;
  if (finite(cam.eye)) return cam;
  V3 dir = cam.dir;
  if (!(norm(dir) > 0) || !finite(dir)) {
    // Front: -y for a z-up picture; in general the axis least along up, turned to face us.
    V3 front{0, -1, 0};
    if (std::fabs(dot(front, cam.up)) > 0.9) front = {-1, 0, 0};
    front = normalized(front - cam.up * dot(front, cam.up));
    const V3 side = cross(cam.up, front);  // to the right of a viewer looking along -front
    const double az = 35 * M_PI / 180, el = 25 * M_PI / 180;
    const V3 toEye =
        front * (std::cos(el) * std::cos(az)) + side * (std::cos(el) * std::sin(az)) + cam.up * std::sin(el);
    dir = -toEye;
  }
  cam.dir = normalized(dir);
  // Distance d from the target along -dir that keeps every corner inside the frustum.
  Camera probe = cam;
  probe.eye = cam.target - cam.dir;
  const Frame f = cameraFrame(probe);
  const double tv = std::tan(cam.fovDeg * M_PI / 360) * 0.92, th = tv * aspect;  // 8% margin
  double d = 0;
  for (int k = 0; k < 8; ++k) {
    const V3 c{k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z};
    const V3 r = c - cam.target;
    const double z = dot(r, f.back);
    d = std::max({d, z + std::fabs(dot(r, f.right)) / th, z + std::fabs(dot(r, f.up)) / tv});
  }
  d = std::max(d, 1e-6 * std::max(1.0, norm(box.size())));
  cam.eye = cam.target - cam.dir * d;
  return cam;
}

Image render(const std::vector<RenderPart>& parts, const Camera& camIn, int width, int height) {
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    throw GeomError("render: the picture must be 16 to 4096 pixels a side, not " + std::to_string(width) + "x" +
                    std::to_string(height));
  Box box;
  for (const RenderPart& p : parts) {
    if (!p.mesh) throw GeomError("render: a part has no mesh");
    for (const auto& f : p.mesh->F)
      for (uint32_t i : f)
        if (i < p.mesh->V.size() && finite(p.mesh->V[i])) box.add(p.mesh->V[i]);
  }
  const Camera cam = fitCamera(camIn, box, double(width) / height);
  if (!(norm(cam.eye - cam.target) > 0)) throw GeomError("render: the camera's eye is at its target");
  const Frame fr = cameraFrame(cam);
  const double scale = std::max(norm(box.size()), 1e-9);

  RTCDevice dev = embreeDevice();  // the Scenes' (scene.h): one thread pool
  SceneHandle sh;
  sh.s = rtcNewScene(dev);
  // Low quality (Morton) for the scene and each geometry, compact: the picture casts a few
  // hundred thousand rays at ~1M triangles, too few to pay for the default build's better tree.
  rtcSetSceneBuildQuality(sh.s, RTC_BUILD_QUALITY_LOW);
  rtcSetSceneFlags(sh.s, RTC_SCENE_FLAG_COMPACT);
  for (size_t k = 0; k < parts.size(); ++k) addPart(dev, sh.s, *parts[k].mesh, unsigned(k));
  {
    FpTrapsOff fpOff;
    rtcCommitScene(sh.s);
  }
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) throw GeomError("Embree: cannot build the render scene");

  // Lights in the camera's frame: a key from the upper left behind the viewer (it casts the
  // shadows), a weak headlight so faces turned from the key keep their shape, and ambient.
  const V3 key = normalized(fr.up * 0.75 - fr.right * 0.45 + fr.back * 0.6);
  const double ambient = 0.15, keyW = 0.58, headW = 0.2;  // at most 0.93: ivory keeps its shading in full light
  const double tanV = std::tan(cam.fovDeg * M_PI / 360), tanH = tanV * width / height;

  const size_t W = size_t(width), H = size_t(height);
  std::vector<float> depth(W * H, INFINITY);
  std::vector<int> ids(W * H, -1);
  Image img;
  img.width = width, img.height = height;
  img.rgb.assign(W * H * 3, 0);
  // Packets of 8 rays (4 x 2 pixels), Embree's width on AVX2: neighbouring rays share their
  // BVH path. Shading is per pixel after the packet; the shadow rays go as a second packet.
  const size_t H2 = (H + 1) / 2, W4 = (W + 3) / 4;
  parallelFor(H2, 4, [&](size_t r0, size_t r1, unsigned) {
    RTCIntersectContext ctx;
    alignas(32) RTCRayHit8 rh;
    alignas(32) RTCRay8 sr;
    alignas(32) int valid[8], svalid[8];
    V3 dirs[8], normals[8];
    for (size_t yy = r0; yy < r1; ++yy)
      for (size_t bx = 0; bx < W4; ++bx) {
        for (int k = 0; k < 8; ++k) {
          const size_t x = 4 * bx + size_t(k & 3), y = 2 * yy + size_t(k >> 2);
          valid[k] = x < W && y < H ? -1 : 0;
          const double sx = 2 * (double(x) + 0.5) / double(W) - 1, sy = 1 - 2 * (double(y) + 0.5) / double(H);
          const V3 d = normalized(fr.right * (sx * tanH) + fr.up * (sy * tanV) - fr.back);
          dirs[k] = d;
          rh.ray.org_x[k] = float(cam.eye.x), rh.ray.org_y[k] = float(cam.eye.y), rh.ray.org_z[k] = float(cam.eye.z);
          rh.ray.dir_x[k] = float(d.x), rh.ray.dir_y[k] = float(d.y), rh.ray.dir_z[k] = float(d.z);
          rh.ray.tnear[k] = 0, rh.ray.tfar[k] = INFINITY, rh.ray.time[k] = 0, rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = 0, rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&ctx);
        {
          FpTrapsOff fpOff;
          rtcIntersect8(valid, sh.s, &ctx, &rh);
        }
        for (int k = 0; k < 8; ++k) {
          svalid[k] = 0;
          if (!valid[k] || rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
          V3 n = normalized(V3(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]));
          if (dot(n, dirs[k]) > 0) n = -n;  // two-sided: open scans show their inside
          normals[k] = n;
          if (dot(n, key) <= 0) continue;
          const V3 o = cam.eye + dirs[k] * double(rh.ray.tfar[k]) + n * (2e-5 * scale);
          svalid[k] = -1;
          sr.org_x[k] = float(o.x), sr.org_y[k] = float(o.y), sr.org_z[k] = float(o.z);
          sr.dir_x[k] = float(key.x), sr.dir_y[k] = float(key.y), sr.dir_z[k] = float(key.z);
          sr.tnear[k] = 0, sr.tfar[k] = INFINITY, sr.time[k] = 0, sr.mask[k] = 0xFFFFFFFFu, sr.id[k] = 0,
          sr.flags[k] = 0;
        }
        rtcInitIntersectContext(&ctx);
        {
          FpTrapsOff fpOff;
          rtcOccluded8(svalid, sh.s, &ctx, &sr);
        }
        for (int k = 0; k < 8; ++k) {
          if (!valid[k]) continue;
          const size_t x = 4 * bx + size_t(k & 3), y = 2 * yy + size_t(k >> 2), px = y * W + x;
          uint8_t* out = &img.rgb[3 * px];
          if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
            // Background: a soft vertical gradient, darker at the top.
            const double g = 0.16 + 0.22 * (double(y) / double(H));
            out[0] = toSrgb(g * 0.92), out[1] = toSrgb(g * 0.96), out[2] = toSrgb(g * 1.05);
            continue;
          }
          ids[px] = int(rh.hit.geomID[k]);
          depth[px] = rh.ray.tfar[k];
          const V3 n = normals[k];
          const double nk = dot(n, key);
          // A shadow keeps a quarter of the key light, so shaded struts stay visible.
          const double lit = nk <= 0 ? 0 : (sr.tfar[k] < 0 ? 0.25 * nk : nk);
          const double shade = ambient + keyW * lit + headW * std::max(0.0, -dot(n, dirs[k]));
          const auto& c = parts[rh.hit.geomID[k]].color;
          for (int ch = 0; ch < 3; ++ch) out[ch] = toSrgb(double(c[size_t(ch)]) * shade);
        }
      }
  });

  // Outlines: a pixel darkens when a neighbour is of another part, or much nearer, and this
  // pixel is the farther one (background counts as farthest), so the line falls just outside
  // the nearer part and a strut keeps its colour inside its outline.
  std::vector<uint8_t> edge(W * H, 0);
  const float jump = float(0.02 * scale);
  parallelFor(H, 64, [&](size_t r0, size_t r1, unsigned) {
    for (size_t y = r0; y < r1; ++y)
      for (size_t x = 0; x < W; ++x) {
        const size_t px = y * W + x;
        const float t = depth[px];
        const int id = ids[px];
        const size_t nb[4] = {x > 0 ? px - 1 : px, x + 1 < W ? px + 1 : px, y > 0 ? px - W : px,
                              y + 1 < H ? px + W : px};
        for (size_t q : nb) {
          if (ids[q] < 0) continue;
          if (id < 0 || (ids[q] != id && depth[q] < t) || t - depth[q] > jump) {
            edge[px] = 1;
            break;
          }
        }
      }
  });
  for (size_t px = 0; px < W * H; ++px)
    if (edge[px])
      for (int k = 0; k < 3; ++k) img.rgb[3 * px + k] = uint8_t(img.rgb[3 * px + k] * 0.25);
  return img;
}

}  // namespace gk
