// lattice.cpp (bench_lattice): times the frame pipeline kernels (scene build, clip, carve, erode,
// split, prism, unionVolume) on an octet lattice at 6, 12 and 24 cells around one artefact.
//
// usage: bench_lattice [MESH] [--runs N] [--threads N] [--high] [--job]
//   MESH       a mesh file (any format gk::loadMesh reads); default a generated ~100k-triangle
//              UV sphere of radius 50 mm
//   --runs N   runs per step; the median is printed (default 5)
//   --threads  threads for carve/erode/unionVolume (default: all cores); prints 1 vs N too
//   --high     build the Embree scene with RTC_BUILD_QUALITY_HIGH
//   --job      the main job's setting: the artefact scaled to 60 mm, margin 5 mm, radius 0.75,
//              clearance 1 (erode by 1.75), cells 6, 12, 24 along the longest side
// Next to the times it prints the segment counts and lengths, so a result can be checked.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <tuple>

#include "process_heap.h"
#include "lattice.h"
#include "timing.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "scene.h"
#include "../tests/unit/test_meshes.h"

using namespace gk;

namespace {

using benchutil::median;
using benchutil::seconds;

// Rays of an octet truss: the lines through the nodes of an FCC grid (cell a, from lo) along
// the six <110> directions, each started well outside the box [lo, hi].
std::vector<Ray> octetRays(V3 lo, V3 hi, double a) {
  const V3 dirs[6] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  const V3 size = hi - lo;
  const int nx = int(std::ceil(size.x / a)), ny = int(std::ceil(size.y / a)), nz = int(std::ceil(size.z / a));
  const V3 offs[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Ray> rays;
  const double far = 2 * norm(size);
  for (V3 d0 : dirs) {
    const V3 d = normalized(d0);
    std::set<std::tuple<long, long, long>> seen;
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j <= ny; ++j)
        for (int k = 0; k <= nz; ++k)
          for (V3 o : offs) {
            V3 p = lo + V3{i + o.x, j + o.y, k + o.z} * a;
            if (p.x > hi.x || p.y > hi.y || p.z > hi.z) continue;
            V3 q = (p - lo) - d * dot(p - lo, d);  // the line's foot: one key per line
            auto key = std::make_tuple(std::lround(q.x / a * 64), std::lround(q.y / a * 64), std::lround(q.z / a * 64));
            if (!seen.insert(key).second) continue;
            rays.push_back({p - d * far, d});
          }
  }
  return rays;
}

}  // namespace

int main(int argc, char** argv) {
  gk::setUpProcessHeap();  // as gmlrun runs them
  std::string path;
  int runs = 5;
  unsigned threads = 0;
  bool high = false, job = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = unsigned(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--high"))
      high = true;
    else if (!std::strcmp(argv[i], "--job"))
      job = true;
    else
      path = argv[i];
  }
  Mesh mesh;
  try {
    mesh = path.empty() ? testmesh::uvSphere(50, 224, 224) : loadMesh(path);
  } catch (const GeomError& e) {
    std::fprintf(stderr, "bench_lattice: %s\n", e.what());
    return 2;
  }
  if (job) {
    const Box b = mesh.bbox();
    mesh = scale(mesh, 60 / std::max({b.size().x, b.size().y, b.size().z}));
  }
  std::printf("artefact: %s, %zu triangles; scene quality %s; %d runs per step (median)\n",
              path.empty() ? "generated UV sphere r=50" : path.c_str(), mesh.F.size(), high ? "HIGH" : "MEDIUM", runs);
  const Scene::Quality q = high ? Scene::Quality::High : Scene::Quality::Medium;
  double tBuild = median(runs, [&] { Scene s(mesh, q); });
  Scene scene(mesh, q);
  std::printf("scene build: %.1f ms\n\n", tBuild * 1e3);

  const Box ab = scene.bounds();
  const double extent = std::max({ab.size().x, ab.size().y, ab.size().z});
  const double margin = job ? 5 : 0.1 * extent;
  const V3 lo = ab.min - V3{margin, margin, margin}, hi = ab.max + V3{margin, margin, margin};
  const int sides = 8;

  std::printf("%5s %7s | %8s %8s | %8s %8s | %8s %8s | %8s %8s | %8s %9s | %8s %8s\n", "cells", "rays", "clip ms",
              "segs", "carve ms", "segs", "erode ms", "segs", "split ms", "b+a", "prism ms", "tris", "union ms",
              "spacing");
  for (int cells : {6, 12, 24}) {
    const double a = (extent + 2 * margin) / cells;
    const double radius = job ? 0.75 : a / 12, clearance = job ? 1 : a / 20;
    std::vector<Ray> rays = octetRays(lo, hi, a);
    Lines clipped, carved, eroded, below, above;
    Mesh pm;
    UnionVolumeInfo uv;
    setLatticeThreads(threads);
    double tClip = median(runs, [&] { clipped = clip(rays, lo, hi); });
    double tCarve = median(runs, [&] { carved = carve(clipped, scene); });
    double tErode = median(runs, [&] { eroded = erode(carved, scene, radius + clearance); });
    double tSplit = median(runs, [&] {
      auto pr = split(eroded, Plane{(ab.min + ab.max) * 0.5, {0, 0, 1}});
      below = std::move(pr.first);
      above = std::move(pr.second);
    });
    Lines all = below;
    all.insert(all.end(), above.begin(), above.end());
    double tPrism = median(runs, [&] { pm = prism(all, radius, sides); });
    double tUnion = median(runs, [&] { uv = unionVolume(all, radius, sides); });
    std::printf("%5d %7zu | %8.2f %8zu | %8.2f %8zu | %8.2f %8zu | %8.2f %8zu | %8.2f %9zu | %8.1f %8.4f\n", cells,
                rays.size(), tClip * 1e3, clipped.size(), tCarve * 1e3, carved.size(), tErode * 1e3, eroded.size(),
                tSplit * 1e3, below.size() + above.size(), tPrism * 1e3, pm.F.size(), tUnion * 1e3, uv.spacing);
    std::printf(
        "      lengths mm: clipped %.1f carved %.1f eroded %.1f; radius %.3f d %.3f; union %.1f mm3 "
        "(sum %.1f, +-%.2f, %zu rays)\n",
        totalLength(clipped), totalLength(carved), totalLength(eroded), radius, radius + clearance, uv.volume,
        uv.sumVolume, uv.errorEstimate, uv.rays);
    // Threading: one thread vs the default, for the steps that use threads.
    setLatticeThreads(1);
    double c1 = median(runs, [&] { carved = carve(clipped, scene); });
    double e1 = median(runs, [&] { eroded = erode(carved, scene, radius + clearance); });
    double u1 = median(runs, [&] { uv = unionVolume(all, radius, sides); });
    std::printf("      1 thread: carve %.2f ms, erode %.2f ms, union %.1f ms\n", c1 * 1e3, e1 * 1e3, u1 * 1e3);
  }
  return 0;
}
