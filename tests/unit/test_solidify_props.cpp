// test_solidify_props.cpp: property tests of solidify on random small strut graphs (issue 17's
// measure): each output closed, 2-manifold, oriented, one shell, free of self-intersections by
// an exact check, within the strut radius (+2 %) of the strut axes (else in a node bound),
// every axis point inside, and its volume within 1 % of the union of the same strut shapes (the
// ray-integrated union, proved each run against Manifold's on the first 150 graphs).
//   "solidify props: claimed-clean graphs" (in the unit suite) checks, on the graphs solidify
//     reports clean (no fallback node, detached strut or clash), what solidify.h promises today
//     (topology, no self-intersection, vertices on the prisms, the clearance bound).
//   "solidify props: sweep" (skipped unless asked: --no-skip, ctest label props) checks every
//     graph against issue 17; GMLRUN_PROP_N graphs (default 10000) from GMLRUN_PROP_SEED (0);
//     GMLRUN_PROP_FAMILY=star (tree, pair, chain, offnode) checks that family's graphs only.
//     GMLRUN_PROP_HULLS=0 solidifies every cluster as a union (SolidifyOptions::hullClusters off);
//     GMLRUN_PROP_EXACT=1 the whole graph as the exact union of its frustums (exactUnion);
//     GMLRUN_PROP_JOINTS=hull (exact) the joints SolidifyOptions::joints names.
// A failing graph is named by its seed; GMLRUN_PROP_SEED=S GMLRUN_PROP_N=1 reruns just it.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "exact.h"
#include "solid_check.h"
#include "solidify.h"
#include "strut_graphs.h"
#include "test_meshes.h"

using gk::V3;
using namespace solidcheck;

namespace {

long envLong(const char* name, long dflt) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : dflt;
}

// One property's tally over the sweep.
struct Tally {
  const char* name = "";
  size_t fails = 0;
  std::vector<uint64_t> seeds;  // the first few failing seeds
  std::string first;            // what the first failure measured
  size_t byFamily[strutgen::kFamilyCount] = {};
  size_t byShortest[4] = {};  // by the graph's shortest strut over its radius: < 1, < 2, < 4, more
  void fail(uint64_t seed, int family, int shortest, const std::string& what) {
    byFamily[family]++;
    byShortest[shortest]++;
    if (fails++ == 0) first = what;
    if (seeds.size() < 8) seeds.push_back(seed);
  }
};

struct SweepResult {
  size_t graphs = 0, checked = 0, skipped = 0, volumeChecked = 0;
  double worstSample = 0, worstVertex = 0, worstVolume = 0, seconds = 0, oracleSeconds = 0, rayError = 0;
  uint64_t worstVolumeSeed = 0;
  bool rayProved = false;
  std::vector<Tally> t;
  std::string oracle;
  size_t failedGraphs = 0;
  size_t perFamily[strutgen::kFamilyCount] = {};  // graphs checked
  size_t perShortest[4] = {};
};

// The bucket of a graph's shortest strut of positive length, over its larger end radius.
int shortestBucket(const gk::Lines& g) {
  double q = INFINITY;
  for (const gk::Seg& s : g) {
    const double L = norm(s.b - s.a);
    if (L > 0) q = std::min(q, L / std::max(s.ra, s.rb));
  }
  return q < 1 ? 0 : q < 2 ? 1 : q < 4 ? 2 : 3;
}

// solidify.h allows its hulls' snapping (~1e-7 of a node's size) on "every vertex lies on a prism".
constexpr double kSnap = 1e-4;

// GMLRUN_PROP_VERBOSE=1 prints each failing graph (to rerun or draw it).
void dump(uint64_t seed, const gk::Lines& g, const gk::SolidifyStats& st) {
  std::printf(
      "seed %llu: %zu segments; solidify: %zu nodes, %zu ends, %zu merged, %zu fallback, %zu detached, %zu clashes, "
      "%zu joined ends\n",
      (unsigned long long)seed, g.size(), st.nodes, st.ends, st.mergedNodes, st.fallbackNodes, st.detachedStruts,
      st.clashes, st.joinedEnds);
  for (const gk::Seg& s : g)
    std::printf("  %.17g %.17g %.17g  %.17g %.17g %.17g  ra %.17g rb %.17g\n", s.a.x, s.a.y, s.a.z, s.b.x, s.b.y, s.b.z,
                s.ra, s.rb);
}

enum Prop {
  kRefused,
  kClosed,
  kManifold,
  kOriented,
  kShells,
  kDegenerate,
  kSelfX,
  kSurface,
  kVertex,
  kBounds,
  kInside,
  kVolume,
  kProps
};
const char* kNames[kProps] = {"refused (threw)",
                              "closed",
                              "manifold",
                              "oriented",
                              "one shell",
                              "no degenerate triangle",
                              "no self-intersection",
                              "surface within r(1+2%)",
                              "vertices within r(1+1e-4)",
                              "clearance: in r or node bounds",
                              "axis points inside",
                              "volume within 1% of union"};

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The ray union's pitch: the thinnest strut end over perRadius, coarser for big graphs (at most
// (35 perRadius)^2 rays over the graph's box).
double rayPitch(const gk::Lines& g, double perRadius) {
  double rmin = INFINITY;
  gk::Box b;
  for (const gk::Seg& s : g) {
    rmin = std::min({rmin, s.ra, s.rb});
    b.add(s.a);
    b.add(s.b);
  }
  const V3 e = b.size();
  const double span = std::max({e.x, e.y, e.z}) + 4;
  return std::max(rmin / perRadius, span / (35 * perRadius));
}

// Ray pitches as fractions of the thinnest radius: the fine one is within 0.01 % of Manifold
// on the sweep's graphs, the coarse one within 0.3 %.
constexpr double kCoarse = 6, kFine = 14;

// clean: only graphs solidify reports clean, and only what solidify.h promises for them (no
// surface samples or volume); else every graph against every property.
SweepResult sweep(uint64_t seed0, size_t n, bool clean) {
  SweepResult R;
  for (int p = 0; p < kProps; p++) {
    Tally t;
    t.name = kNames[p];
    R.t.push_back(t);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<gk::Lines> unionGraphs;
  std::vector<double> meshVolumes;
  std::vector<uint64_t> unionSeeds;
  std::vector<char> failed(n, 0);
  std::vector<int> families(n, 0), shortests(n, 0);
  const std::string onlyFamily = std::getenv("GMLRUN_PROP_FAMILY") ? std::getenv("GMLRUN_PROP_FAMILY") : "";
  gk::SolidifyOptions opt;
  opt.hullClusters = envLong("GMLRUN_PROP_HULLS", 1) != 0;  // 0: every cluster a union
  opt.exactUnion = envLong("GMLRUN_PROP_EXACT", 0) != 0;    // 1: the exact union of the frustums
  if (const char* j = std::getenv("GMLRUN_PROP_JOINTS"))    // exact or hull: SolidifyOptions::joints
    opt.joints = std::string(j) == "hull" ? gk::SolidifyJoints::hull : gk::SolidifyJoints::exact;
  for (size_t k = 0; k < n; k++) {
    const uint64_t seed = seed0 + k;
    std::string kind;
    const gk::Lines g = strutgen::randomGraph(seed, &kind);
    const int family =
        int(std::find(strutgen::kFamilies, strutgen::kFamilies + strutgen::kFamilyCount, kind) - strutgen::kFamilies);
    R.graphs++;
    families[k] = family;
    const int shortest = shortestBucket(g);
    shortests[k] = shortest;
    auto fail = [&](Prop p, const std::string& what) {
      R.t[p].fail(seed, family, shortest, what);
      failed[k] = 1;
    };
    if (!onlyFamily.empty() && kind != onlyFamily) {
      R.skipped++;
      continue;
    }
    // solidify.h promises no intersections only where struts meet at nodes.
    if (clean && kind == "offnode") {
      R.skipped++;
      continue;
    }
    gk::SolidifyStats st;
    gk::Mesh m;
    try {
      m = gk::solidify(g, opt, &st);
    } catch (const gk::GeomError& e) {
      if (clean) {
        R.skipped++;
        continue;
      }
      fail(kRefused, e.what());
      continue;
    }
    if (clean && (st.fallbackNodes || st.detachedStruts || st.clashes)) {
      R.skipped++;
      continue;
    }
    R.checked++;
    R.perFamily[family]++;
    R.perShortest[shortest]++;
    const Topology top = topology(m);
    if (!top.closed())
      fail(kClosed,
           fmt("%.0f boundary edges, %.0f bad triangles", double(top.boundaryEdges), double(top.badTriangles)));
    if (!top.manifold())
      fail(kManifold, fmt("%.0f edges used > 2 times, %.0f non-manifold vertices", double(top.overusedEdges),
                          double(top.fanVertices)));
    if (!top.oriented())
      fail(kOriented, fmt("%.0f edges used twice the same way, %.0f inward shells", double(top.sameWayEdges),
                          double(top.inwardShells)));
    if (top.shells != 1)
      fail(kShells, fmt("%.0f shells (solidify: %.0f pieces)", double(top.shells), double(st.pieces)));
    const Intersections x = selfIntersections(m);
    if (x.degenerate) fail(kDegenerate, fmt("%.0f triangles with collinear corners", double(x.degenerate)));
    if (x.pairs)
      fail(kSelfX, fmt("%.0f intersecting triangle pairs, first %.0f", double(x.pairs), double(x.firstA)) +
                       fmt(" x %.0f", double(x.firstB)));
    const Reach reach = surfaceReach(m, g, &st.nodeBounds, kSnap);
    if (reach.unbounded)
      fail(kBounds, fmt("%.0f surface points beyond the radius and every node bound, first at x=%.6f",
                        double(reach.unbounded), reach.unboundedAt.x) +
                        fmt(" y=%.6f z=%.6f", reach.unboundedAt.y, reach.unboundedAt.z));
    R.worstVertex = std::max(R.worstVertex, reach.vertexWorst);
    if (reach.vertexWorst > 1 + kSnap) fail(kVertex, fmt("a vertex at %.9f x the radius", reach.vertexWorst));
    if (!clean) {
      R.worstSample = std::max(R.worstSample, reach.sampleWorst);
      if (reach.sampleWorst > 1.02) fail(kSurface, fmt("a surface point at %.4f x the radius", reach.sampleWorst));
    }
    V3 where;
    if (clean) {
      // solidify.h does not promise today that the axes are inside (issue 17 asks it).
    } else if (top.closed() && m.F.size()) {
      const size_t out = axisPointsOutside(m, g, &where);
      if (out)
        fail(kInside, fmt("%.0f axis points outside, first at x=%.6f", double(out), where.x) +
                          fmt(" y=%.6f z=%.6f", where.y, where.z) + fmt(" (winding %.6f)", winding(m, where)));
    } else if (!m.F.size()) {
      fail(kInside, "empty mesh");
    }
    if (failed[k] && envLong("GMLRUN_PROP_VERBOSE", 0)) dump(seed, g, st);
    if (!clean && top.closed() && top.oriented()) {
      unionGraphs.push_back(g);
      meshVolumes.push_back(top.volume);
      unionSeeds.push_back(seed);
    }
  }
  R.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!clean) {
    // The volume oracle: the ray-integrated union (rayUnionVolume), coarse for every graph and
    // fine where the coarse one cannot decide. Both pitches' errors are measured in this run
    // against Manifold's union on the first graphs: the fine one must stay under a fifth of the
    // 1 % allowed, and a coarse verdict counts only beyond twice the coarse error from 1 %.
    const auto t1 = std::chrono::steady_clock::now();
    const size_t nu = unionGraphs.size();
    std::vector<double> coarse(nu), fine(nu, NAN);
    for (size_t i = 0; i < nu; i++)
      coarse[i] = rayUnionVolume(unionGraphs[i], opt.sides, rayPitch(unionGraphs[i], kCoarse));
    const double tCoarse = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const size_t nm = std::min(nu, size_t(envLong("GMLRUN_PROP_MANIFOLD_N", 150)));
    UnionAnswer ans;
    std::string why;
    const std::vector<gk::Lines> part(unionGraphs.begin(), unionGraphs.begin() + long(nm));
    double coarseError = INFINITY;
    const bool manifoldOk = nm && unionVolumes(part, opt.sides, ans, why);
    const double tManifold = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() - tCoarse;
    if (!manifoldOk) {
      R.oracle = "ray union not proved against Manifold: " + why;
    } else {
      uint64_t worst = 0;
      coarseError = 0;
      size_t unanswered = 0;  // Manifold could not build the union (a null volume)
      for (size_t i = 0; i < nm; i++) {
        if (!std::isfinite(ans.volumes[i]) || !(ans.volumes[i] > 0)) {
          unanswered++;
          continue;
        }
        coarseError = std::max(coarseError, std::fabs(coarse[i] - ans.volumes[i]) / ans.volumes[i]);
        fine[i] = rayUnionVolume(unionGraphs[i], opt.sides, rayPitch(unionGraphs[i], kFine));
        const double e = std::fabs(fine[i] - ans.volumes[i]) / ans.volumes[i];
        if (!(e <= R.rayError)) {
          R.rayError = e;
          worst = unionSeeds[i];
        }
      }
      R.oracle = "Manifold's controls: " + ans.controls +
                 fmt("; ray union (fine) within %.4f %% of Manifold on %.0f graphs", 100 * R.rayError, double(nm)) +
                 fmt(" (worst: seed %.0f)", double(worst)) + fmt(", coarse within %.4f %%", 100 * coarseError) +
                 fmt(" on %.0f", double(nm));
      if (unanswered) R.oracle += fmt("; Manifold gave no volume for %.0f graphs", double(unanswered));
      R.rayProved = nm > 0 && unanswered == 0 && R.rayError <= 0.002;
    }
    size_t refined = 0;
    for (size_t i = 0; i < nu; i++) {
      const double v = meshVolumes[i];
      double u = coarse[i];
      // Too close to call coarse, or failing coarse (the coarse error on one graph can pass the
      // controls' several times: seed 22721, 1.63 % against 0.17 % on the controls).
      if (std::fabs(std::fabs(v - u) / u - 0.01) <= 2 * coarseError || !(std::fabs(v - u) <= 0.01 * u)) {
        if (std::isnan(fine[i])) fine[i] = rayUnionVolume(unionGraphs[i], opt.sides, rayPitch(unionGraphs[i], kFine));
        u = fine[i];
        refined++;
      }
      const uint64_t seed = unionSeeds[i];
      R.volumeChecked++;
      const double rel = u > 0 ? std::fabs(v - u) / u : INFINITY;
      if (rel > R.worstVolume) {
        R.worstVolume = rel;
        R.worstVolumeSeed = seed;
      }
      if (!(rel <= 0.01)) {
        R.t[kVolume].fail(seed, families[seed - seed0], shortests[seed - seed0], fmt("volume %.6g, union %.6g", v, u));
        failed[seed - seed0] = 1;
      }
    }
    R.oracle += fmt("; %.0f graphs decided by the fine pitch", double(refined));
    R.oracle += fmt("; %.1f s coarse rays, %.1f s Manifold", tCoarse, tManifold) +
                fmt(", %.1f s fine rays",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() - tCoarse - tManifold);
    R.oracleSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  for (char f : failed) R.failedGraphs += f;
  return R;
}

void print(const SweepResult& R, const char* title) {
  std::printf("%s: %zu graphs, %zu checked (%zu skipped), %.1f s checks + %.1f s union oracle\n", title, R.graphs,
              R.checked, R.skipped, R.seconds, R.oracleSeconds);
  std::printf(
      "  %zu graphs fail a property; worst vertex reach %.4f r, worst surface reach %.4f r, worst volume error %.3f %% "
      "(seed %llu) over %zu graphs\n",
      R.failedGraphs, R.worstVertex, R.worstSample, 100 * R.worstVolume, (unsigned long long)R.worstVolumeSeed,
      R.volumeChecked);
  if (!R.oracle.empty()) std::printf("  %s\n", R.oracle.c_str());
  for (const Tally& t : R.t) {
    if (!t.fails) continue;
    std::printf("  %-28s %6zu fail (%.2f %%); first seeds:", t.name, t.fails,
                100.0 * double(t.fails) / double(std::max<size_t>(R.checked, 1)));
    for (uint64_t s : t.seeds) std::printf(" %llu", (unsigned long long)s);
    std::printf("; first: %s\n    by family:", t.first.c_str());
    for (int f = 0; f < strutgen::kFamilyCount; f++)
      std::printf(" %s %zu/%zu", strutgen::kFamilies[f], t.byFamily[f], R.perFamily[f]);
    static const char* const bucket[4] = {"<1", "1-2", "2-4", ">=4"};
    std::printf("; by shortest strut length/radius:");
    for (int b = 0; b < 4; b++) std::printf(" %s %zu/%zu", bucket[b], t.byShortest[b], R.perShortest[b]);
    std::printf("\n");
  }
  std::fflush(stdout);
}

}  // namespace

TEST_CASE("solidify props: claimed-clean graphs") {
  REQUIRE(selfTest() == "");  // the checks' controls, in the same run
  const size_t n = size_t(envLong("GMLRUN_PROP_CLEAN_N", 1000));
  const SweepResult R = sweep(uint64_t(envLong("GMLRUN_PROP_SEED", 0)), n, true);
  print(R, "claimed-clean sweep");
  CHECK(R.checked > n / 4);  // the family must not be empty: most graphs are claimed clean
  CHECK(R.failedGraphs == 0);
}

TEST_CASE("solidify props: sweep" * doctest::skip()) {
  REQUIRE(selfTest() == "");  // the checks' controls, in the same run (the union's are in sweep())
  const size_t n = size_t(envLong("GMLRUN_PROP_N", 10000));
  const SweepResult R = sweep(uint64_t(envLong("GMLRUN_PROP_SEED", 0)), n, false);
  print(R, "issue-17 sweep");
  CHECK(R.rayProved);
  CHECK(R.failedGraphs == 0);
}
