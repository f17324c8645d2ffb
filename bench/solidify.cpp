// solidify.cpp (bench_solidify): solidify throughput in struts per second on one core, for octet
// frames of about 100k struts (plain, and carved around a sphere and split), against 1 M/s;
// each with the exact joints and the node hulls (SolidifyOptions::joints) in the same run.
//
// To compare two builds, run them in turn: bench/run --solidify-only --solidify-baseline
// OTHER/build/bench_solidify (medians of both and the ratio of the pairs).
// usage: bench_solidify [--cells N] [--runs N] [--sides N] [--radius R]
//   --cells N   octet cells per axis (default 16: about 100k struts)
//   --runs N    runs per measurement; the median is printed (default 5)
//   --sides N   polygon sides (default 8)   --radius R  strut radius, cell 10 mm (default 0.75)
//   --exact-joints N  also each of the first N junctions as the exact union of its stubs, its
//               ring caps open (convex_union.h), and its cost per node beside solidify's
// Next to the times it prints struts, nodes, triangles and the closedness check, so a result can
// be checked. Node finding alone (buildLatticeGraph) is timed too, and solidify's thread CPU
// time beside its wall time (on a shared host the difference is time spent waiting for a core).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <functional>
#include <set>
#include <tuple>

#include "process_heap.h"
#include "lattice.h"
#include "timing.h"
#include "lattice_graph.h"
#include "convex_union.h"
#include "mesh_check.h"
#include "scene.h"
#include "solidify.h"
#include "../tests/unit/test_meshes.h"

using namespace gk;

namespace {

using benchutil::median;
using benchutil::seconds;

// The octet's lattice lines (FCC nodes, six <110> directions) clipped to [lo, lo + cells*a]^3.
Lines octetLines(V3 lo, int cells, double a) {
  const V3 dirs[6] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  const int N = 2 * cells;
  std::vector<Ray> rays;
  const double far = 4 * cells * a;
  for (V3 d0 : dirs) {
    const V3 d = normalized(d0);
    std::set<std::tuple<long, long, long>> seen;
    for (int i = 0; i <= N; ++i)
      for (int j = 0; j <= N; ++j)
        for (int k = 0; k <= N; ++k) {
          if ((i + j + k) % 2) continue;
          const V3 p = V3{i * a / 2, j * a / 2, k * a / 2};
          const V3 q = p - d * dot(p, d);
          if (!seen.insert({std::lround(q.x * 64 / a), std::lround(q.y * 64 / a), std::lround(q.z * 64 / a)}).second)
            continue;
          rays.push_back({lo + p - d * far, d});
        }
  }
  const double L = cells * a;
  return clip(rays, lo, lo + V3{L, L, L});
}

double lastRate = 0;  // M struts/s of the last measure

// Returns solidify's median time (s) per node.
double measure(const char* name, const Lines& ls, const SolidifyOptions& o, int runs) {
  SolidifyStats st;
  Mesh m;
  const double tg = median(runs, [&] { (void)buildLatticeGraph(ls, o.nodeTolerance); });
  double tc = 0;
  const double ts = median(
      runs, [&] { m = solidify(ls, o, &st); }, &tc);
  const MeshStats ms = analyze(m);
  std::printf("%-22s segments %7zu  struts %7zu  nodes %6zu  ends %6zu  merged %4zu  fallback %zu  pieces %zu\n", name,
              ls.size(), st.struts, st.nodes, st.ends, st.mergedNodes, st.fallbackNodes, st.pieces);
  std::printf("%-22s hulls computed %zu, reused %zu; exact unions %zu, from the cache %zu (%.1f%%)\n", "", st.hulls,
              st.hullsReused, st.jointUnions, st.jointCacheHits,
              100.0 * double(st.jointCacheHits) / double(std::max<size_t>(st.jointUnions, 1)));
  std::printf("%-22s triangles %8zu  closed %s  manifold %s  oriented %s  shells %zu  volume %.1f mm3\n", "",
              ms.triangles, ms.closed() ? "yes" : "NO", ms.manifold() ? "yes" : "NO", ms.oriented ? "yes" : "NO",
              ms.components, ms.volume);
  std::printf("%-22s node finding %7.1f ms   solidify %7.1f ms   %6.2f M struts/s  (target 1.00 M struts/s, %.0f%%)\n",
              "", tg * 1e3, ts * 1e3, double(st.struts) / ts / 1e6, 100 * double(st.struts) / ts / 1e6);
  std::printf("%-22s solidify's thread CPU time %7.1f ms   %6.2f M struts/s (wall time less the waits for a core)\n",
              "", tc * 1e3, double(st.struts) / tc / 1e6);
  lastRate = double(st.struts) / ts / 1e6;
  return ts / double(std::max<size_t>(st.nodes + st.ends, 1));
}

// Each of the first n junctions as the exact union of its struts' stubs (convex_union.h), from
// the node to where the stubs separate (r / tan(t / 2) for the closest pair at angle t, plus 2 %),
// their ring caps left open as loops: its cost per node beside solidify's (perNode).
void measureExactJoints(const Lines& ls, double radius, int sides, int n, int runs, double perNode) {
  const LatticeGraph g = buildLatticeGraph(ls, 0);
  std::vector<std::vector<UnionPolytope>> joints;
  std::vector<size_t> valence;
  for (uint32_t i = 0; i < g.nodes.size() && joints.size() < size_t(n); ++i) {
    std::vector<V3> d;
    double len = INFINITY;
    for (uint32_t k = g.adjStart[i]; k < g.adjStart[i + 1]; ++k) {
      const auto& s = g.struts[g.adj[k] >> 1];
      const V3 e = g.nodes[(g.adj[k] & 1) ? s.a : s.b] - g.nodes[i];
      d.push_back(normalized(e));
      len = std::min(len, norm(e));
    }
    if (d.size() < 2) continue;
    double t = std::numbers::pi;
    for (size_t a = 0; a < d.size(); ++a)
      for (size_t b = a + 1; b < d.size(); ++b) t = std::min(t, std::acos(std::clamp(dot(d[a], d[b]), -1.0, 1.0)));
    const double off = std::min(radius / std::tan(t / 2) * 1.02 + 0.02 * radius, 0.45 * len);
    std::vector<UnionPolytope> j;
    for (const V3& e : d) {
      UnionPolytope u = frustumPolytope(g.nodes[i], g.nodes[i] + e * off, radius, radius, sides);
      u.planes[1].open = true;
      j.push_back(std::move(u));
    }
    joints.push_back(std::move(j));
    valence.push_back(d.size());
  }
  size_t tris = 0, clean = 0, loopsRight = 0, retried = 0;
  const double tj = median(runs, [&] {
    tris = clean = loopsRight = retried = 0;
    for (size_t k = 0; k < joints.size(); ++k) {
      Mesh m;
      ConvexUnionStats st;
      std::vector<std::vector<uint32_t>> loops;
      clean += convexUnion(joints[k], m, &st, &loops);
      loopsRight += loops.size() == valence[k];
      retried += st.tries > 1;
      tris += m.F.size();
    }
  });
  const double per = tj / double(std::max<size_t>(joints.size(), 1));
  std::printf(
      "%-22s %zu junctions: %.1f us a node (%.0f triangles), %.1fx solidify's %.1f us a node; clean %zu, "
      "one loop a strut %zu, second frame %zu\n",
      "exact joints", joints.size(), per * 1e6, double(tris) / double(std::max<size_t>(joints.size(), 1)),
      per / perNode, perNode * 1e6, clean, loopsRight, retried);
}

}  // namespace

int main(int argc, char** argv) {
  gk::setUpProcessHeap();  // as gmlrun runs them
  int cells = 16, runs = 5, sides = 8, exactJoints = 0;
  double radius = 0.75;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cells") && i + 1 < argc)
      cells = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--sides") && i + 1 < argc)
      sides = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--radius") && i + 1 < argc)
      radius = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--exact-joints") && i + 1 < argc)
      exactJoints = std::max(0, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr,
                   "usage: bench_solidify [--cells N] [--runs N] [--sides N] [--radius R] [--exact-joints N]\n");
      return 2;
    }
  }
  const double a = 10;
  const double L = cells * a;
  const V3 lo{-L / 2, -L / 2, -L / 2};
  std::printf("bench_solidify: octet, %d cells of %.0f mm per axis, radius %.2f, %d sides, one core, median of %d\n",
              cells, a, radius, sides, runs);
  const Lines plain = octetLines(lo, cells, a);
  // Each row with both joints (SolidifyOptions::joints), exact beside hull, and their ratio.
  SolidifyOptions o{.radius = radius, .sides = sides};
  auto both = [&](const char* name, const Lines& ls, SolidifyOptions op) {
    char nm[64];
    op.joints = SolidifyJoints::hull;
    std::snprintf(nm, sizeof nm, "%s (hull)", name);
    const double perNode = measure(nm, ls, op, runs);
    const double hull = lastRate;
    op.joints = SolidifyJoints::exact;
    std::snprintf(nm, sizeof nm, "%s (exact)", name);
    measure(nm, ls, op, runs);
    std::printf("%-22s exact / hull: %.2f / %.2f M struts/s = %.3f\n", name, lastRate, hull, lastRate / hull);
    return perNode;
  };
  const double perNode = both("plain lattice", plain, o);
  if (exactJoints) measureExactJoints(plain, radius, sides, exactJoints, runs, perNode);

  // The frame pipeline around a sphere of 0.35 L: carve, erode, split at z = 0.1 L.
  const Mesh ball = testmesh::icosphere(0.35 * L, 5);
  Scene scene(ball);
  const Lines carved = erode(carve(plain, scene), scene, radius + 1);
  const Plane pl{{0, 0, 0.1 * L}, {0, 0, 1}};
  auto [below, above] = split(carved, pl);
  SolidifyOptions of = o;
  of.flushPlane = &pl;
  both("carved, split: base", below, of);
  both("carved, split: summit", above, of);
  return 0;
}
