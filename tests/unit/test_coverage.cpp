// test_coverage.cpp: how well struts cover an artefact (coverage.cpp). The segment grid's
// distances against brute force and against points at known distances (the cap as a control:
// a point beyond it gets the cap, not its distance); coverage() of a cube about one axis, whose
// face distances are known in closed form, and of a vessel whose inner wall counts nowhere; the
// unsupported points (farther than the limit, thinned, farthest first); and feelers (from a node
// of the struts towards a point, never nearer the artefact than keep).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "coverage.h"
#include "fit.h"
#include "mesh_ops.h"
#include "scene.h"
#include "test_meshes.h"

using namespace gk;

namespace {

double bruteDistance(V3 p, const Lines& segs, double cap) {
  double best = cap;
  for (const Seg& s : segs) best = std::min(best, segmentDistance(p, s));
  return best;
}

V3 centroid(const Mesh& m, size_t f) { return (m.V[m.F[f][0]] + m.V[m.F[f][1]] + m.V[m.F[f][2]]) / 3.0; }

double faceArea(const Mesh& m, size_t f) {
  return 0.5 * norm(cross(m.V[m.F[f][1]] - m.V[m.F[f][0]], m.V[m.F[f][2]] - m.V[m.F[f][0]]));
}

const Lines kAxis{{{0, 0, -20}, {0, 0, 20}, 1, 1}};  // the z axis through a cube or a ball

// Feelers' options on the grid of step h over the box [-half, half]^3.
FeelerOptions feelerOptions(double half, double h, double keep, double radius, double reach, double within) {
  FeelerOptions opt;
  opt.box = Box{};
  opt.box.add({-half, -half, -half});
  opt.box.add({half, half, half});
  opt.h = h;
  opt.keep = keep;
  opt.radius = radius;
  opt.reach = reach;
  opt.within = within;
  return opt;
}

}  // namespace

TEST_CASE("coverage: a point at a known distance from a segment gets that distance, capped beyond the cap") {
  const Lines one{{{0, 0, 0}, {10, 0, 0}, 1, 1}};
  const SegmentGrid g(one, 1.0);
  CHECK(g.distance({5, 3, 4}, 100) == doctest::Approx(5));    // beside the middle
  CHECK(g.distance({13, 4, 0}, 100) == doctest::Approx(5));   // beyond the end: to the end point
  CHECK(g.distance({-3, 0, -4}, 100) == doctest::Approx(5));  // before the start
  CHECK(g.distance({7, 0, 0}, 100) == doctest::Approx(0));    // on it
  // the control: nothing is nearer than the cap, so the cap comes back, not 5
  CHECK(g.distance({5, 3, 4}, 4) == doctest::Approx(4));
  CHECK(SegmentGrid(Lines{}, 1).distance({0, 0, 0}, 7) == 7);
  CHECK(SegmentGrid(Lines{}, 1).empty());
  CHECK_THROWS_AS(SegmentGrid(one, 0), GeomError);
}

TEST_CASE("coverage: the segment grid's distances are the brute-force distances") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-30, 30), len(0, 12);
  Lines segs;
  for (int k = 0; k < 300; ++k) {
    const V3 a{u(rng), u(rng), u(rng)};
    segs.push_back({a, a + normalized(V3(u(rng), u(rng), u(rng))) * len(rng), 1, 1});
  }
  segs.push_back({{1, 1, 1}, {1, 1, 1}, 1, 1});  // a point
  for (double cell : {0.5, 2.0, 7.0}) {
    CAPTURE(cell);
    const SegmentGrid g(segs, cell);
    size_t wrong = 0, hinted = 0;
    uint32_t hint = UINT32_MAX;  // carried from point to point, as coverage() does
    for (int q = 0; q < 2000; ++q) {
      const V3 p{1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};  // inside and around the segments' box
      for (double cap : {1.0, 5.0, 1e9}) {
        const double want = bruteDistance(p, segs, cap);
        wrong += std::fabs(g.distance(p, cap) - want) > 1e-12;
        // with a hint, good (the last nearest) or bad (any segment, far off): the same answer
        uint32_t any = uint32_t(q % segs.size());
        hinted += g.distance(p, cap, &hint) != want || g.distance(p, cap, &any) != want;
      }
    }
    CHECK(wrong == 0);
    CHECK(hinted == 0);
  }
}

TEST_CASE("coverage: a cube about its axis: face distances in closed form, area, reach and the worst corner") {
  const Mesh cube = testmesh::cube({-5, -5, -5}, {5, 5, 5});
  const double reach = 4;
  const Coverage c = coverage(kAxis, cube, reach, 100);
  REQUIRE(c.faceDistance.size() == cube.F.size());
  double covered = 0;
  for (size_t f = 0; f < cube.F.size(); ++f) {
    const V3 g = centroid(cube, f);
    CHECK(c.faceDistance[f] == doctest::Approx(std::hypot(g.x, g.y)));
    if (std::hypot(g.x, g.y) <= reach) covered += faceArea(cube, f);
  }
  CHECK(c.area == doctest::Approx(600));
  CHECK(c.innerArea == 0);
  CHECK(c.coveredArea == doctest::Approx(covered));
  CHECK(covered > 0);                                        // the top and bottom faces' centres are near the axis ...
  CHECK(covered < 600);                                      // ... the sides' are not
  CHECK(c.maxDistance == doctest::Approx(std::sqrt(50.0)));  // a vertical edge
  CHECK(std::fabs(c.worst.x) == doctest::Approx(5));
  CHECK(std::fabs(c.worst.y) == doctest::Approx(5));
  // capped: no distance above the cap
  const Coverage capped = coverage(kAxis, cube, reach, 3);
  CHECK(capped.maxDistance == doctest::Approx(3));
  CHECK(*std::max_element(capped.faceDistance.begin(), capped.faceDistance.end()) <= 3);
}

TEST_CASE(
    "coverage: asked again, with other struts, another cap or a changed mesh, the distances are those of a fresh "
    "count") {
  // coverage() keeps the last few sets of distances; each answer must still be the brute-force one
  Mesh cube = testmesh::cube({-5, -5, -5}, {5, 5, 5});
  const Lines moved{{{2, 0, -20}, {2, 0, 20}, 1, 1}};
  auto exact = [&](const Lines& segs, const Mesh& m, double cap, const Coverage& c) {
    size_t wrong = 0;
    for (size_t f = 0; f < m.F.size(); ++f)
      wrong += std::fabs(c.faceDistance[f] - bruteDistance(centroid(m, f), segs, cap)) > 1e-12;
    for (size_t v = 0; v < m.V.size(); ++v)
      wrong += std::fabs(c.vertexDistance[v] - bruteDistance(m.V[v], segs, cap)) > 1e-12;
    return wrong;
  };
  for (int round = 0; round < 2; ++round) {  // the second round finds the first's distances kept
    CHECK(exact(kAxis, cube, 100, coverage(kAxis, cube, 4, 100)) == 0);
    CHECK(exact(moved, cube, 100, coverage(moved, cube, 4, 100)) == 0);
    CHECK(exact(kAxis, cube, 3, coverage(kAxis, cube, 4, 3)) == 0);      // a smaller cap
    CHECK(exact(kAxis, cube, 500, coverage(kAxis, cube, 4, 500)) == 0);  // a larger one
  }
  for (V3& v : cube.V) v = v * 2.0;  // the same mesh object, changed
  CHECK(exact(kAxis, cube, 100, coverage(kAxis, cube, 4, 100)) == 0);
}

TEST_CASE("coverage: a vessel's inner wall lies inside the capped solid and counts nowhere") {
  // a 10 mm box with a 6 mm cavity whose walls face into it; the solid is the box with the
  // cavity filled (the hole capped)
  const Mesh outer = testmesh::cube({-5, -5, -5}, {5, 5, 5});
  const Mesh vessel = merge(outer, flip(testmesh::cube({-3, -3, -3}, {3, 3, 3})));
  const Scene solid(outer);
  const Coverage c = coverage(kAxis, vessel, 4, 100, &solid, 0.01);
  CHECK(c.area == doctest::Approx(600));
  CHECK(c.innerArea == doctest::Approx(216));
  for (size_t f = 0; f < vessel.F.size(); ++f) CHECK((c.faceDistance[f] < 0) == (f >= outer.F.size()));
  // without the solid every face counts
  CHECK(coverage(kAxis, vessel, 4, 100).area == doctest::Approx(816));
}

TEST_CASE("coverage: unsupported points are beyond the limit, apart by the spacing, farthest first") {
  const Mesh ball = testmesh::icosphere(10, 3);
  const double limit = 6, spacing = 3;
  const std::vector<V3> pts = unsupportedPoints(kAxis, ball, limit, spacing, 10000);
  REQUIRE(pts.size() > 10);
  for (size_t i = 0; i < pts.size(); ++i) {
    CHECK(bruteDistance(pts[i], kAxis, 1e9) > limit);
    if (i) CHECK(bruteDistance(pts[i], kAxis, 1e9) <= bruteDistance(pts[i - 1], kAxis, 1e9) + 1e-12);
    for (size_t j = 0; j < i; ++j) CHECK(norm(pts[i] - pts[j]) >= spacing);
  }
  // every far vertex and face centre is within the spacing of a chosen point (the thinning drops
  // only what a nearer chosen point stands for)
  std::vector<V3> far;
  for (const V3& v : ball.V)
    if (bruteDistance(v, kAxis, 1e9) > limit) far.push_back(v);
  for (size_t f = 0; f < ball.F.size(); ++f)
    if (bruteDistance(centroid(ball, f), kAxis, 1e9) > limit) far.push_back(centroid(ball, f));
  size_t lost = 0;
  for (const V3& p : far) {
    double nearest = INFINITY;
    for (const V3& q : pts) nearest = std::min(nearest, norm(p - q));
    lost += nearest >= spacing;
  }
  CHECK(lost == 0);
  // at most `most`, the farthest first
  const std::vector<V3> five = unsupportedPoints(kAxis, ball, limit, spacing, 5);
  REQUIRE(five.size() == 5);
  CHECK(bruteDistance(five[0], kAxis, 1e9) == doctest::Approx(bruteDistance(pts[0], kAxis, 1e9)));
  // struts everywhere near: nothing is unsupported
  CHECK(unsupportedPoints(testmesh::grid({-12, -12, -12}, {12, 12, 12}, 4), ball, limit, spacing, 100).empty());
}

TEST_CASE("coverage: feelers run from a node of the struts towards the point, keeping clear of the artefact") {
  const Mesh ball = testmesh::icosphere(10, 3);
  const Scene art(ball);
  const Lines below{{{-20, 0, -20}, {20, 0, -20}, 0.5, 0.5}};  // one strut under the ball
  FeelerOptions opt = feelerOptions(20, 5, 2, 0.5, 3, 15);
  const std::vector<V3> points{{0, 0, -10}, {0, 0, 10}};  // the ball's bottom, and its top (no node near)
  FeelerStats st;
  const Lines f = feelers(below, art, points, opt, &st);
  CHECK(st.points == 2);
  CHECK(st.added == 1);
  CHECK(st.noNode == 1);
  CHECK(st.blocked == 0);
  // what came of each point, in order: the bottom reached, the top with no start near it
  CHECK(st.outcome == std::vector<FeelerStats::Outcome>{FeelerStats::kMade, FeelerStats::kNoStart});
  REQUIRE(f.size() == 1);
  const Seg& s = f[0];
  CHECK(s.ra == opt.radius);
  CHECK(s.rb == opt.radius);
  CHECK(segmentDistance(s.a, below[0]) < 1e-9);  // it starts on the strut ...
  const V3 g = (s.a - opt.box.min) / opt.h;      // ... at a node of the grid
  CHECK(norm(g - V3(std::round(g.x), std::round(g.y), std::round(g.z))) < 1e-9);
  CHECK(norm(s.b - points[0]) <= opt.reach);  // it ends within reach of its point
  for (int k = 0; k <= 100; ++k) CHECK(art.distance(s.a + (s.b - s.a) * (k / 100.0)) >= opt.keep);
  // with keep so large that no way comes near enough, the point is blocked, nothing is made
  FeelerOptions far = opt;
  far.keep = 9;
  FeelerStats st2;
  CHECK(feelers(below, art, {points[0]}, far, &st2).empty());
  CHECK(st2.blocked == 1);
  CHECK(st2.outcome == std::vector<FeelerStats::Outcome>{FeelerStats::kNoStraight});
  CHECK(st2.added + st2.noNode + st2.blocked == st2.points);
}

TEST_CASE("coverage: a point behind a wall that no straight feeler reaches is held by one with a bend round it") {
  // a ball, and a wall between it and the only strut; the half comes off along z, past both
  const Mesh body = merge(testmesh::icosphere(5, 3), testmesh::cube({9, -3, -3}, {10, 3, 3}));
  const Scene art(body);
  const Shadow pull(body, {0, 0, 1}, 1.0);
  const Lines strut{{{20, -30, 0}, {20, 30, 0}, 0.4, 0.4}};
  FeelerOptions opt = feelerOptions(30, 2, 1.5, 0.4, 2, 16);
  opt.goal = 5;  // a straight feeler stopped by the wall ends 6.5 mm off the point
  opt.pull = &pull;
  const std::vector<V3> pt{{5, 0, 0}};  // the ball's side facing the wall
  // the control: straight feelers only, none gets there
  FeelerOptions straight = opt;
  straight.bends = false;
  FeelerStats s0;
  CHECK(feelers(strut, art, pt, straight, &s0).empty());
  CHECK(s0.blocked == 1);
  // with bends: two legs joined at the bend, from the strut, ending within a cell (goal) of the
  // point, each clear of the artefact by keep and outside its way off
  FeelerStats s1;
  const Lines f = feelers(strut, art, pt, opt, &s1);
  CHECK(s1.added == 1);
  CHECK(s1.bent == 1);
  REQUIRE(f.size() == 2);
  CHECK(norm(f[0].b - f[1].a) == 0);
  CHECK(segmentDistance(f[0].a, strut[0]) < 1e-9);
  CHECK(segmentDistance(pt[0], f[1]) <= opt.goal);
  size_t near = 0;
  for (const Seg& s : f)
    for (int k = 1; k <= 100; ++k) {
      const V3 x = s.a + (s.b - s.a) * (k / 100.0);
      near += art.distance(x) < opt.keep || pull.blocked(x);
    }
  CHECK(near == 0);
}

TEST_CASE(
    "coverage: a cup's floor below the plane is held by an across feeler of the summit, down through its opening") {
  // a cup open upwards (+z), its cavity [-10, 10]^2 x [-12, 12], its floor below the plane z = 0;
  // the summit lies above the plane and comes off along +z, the base below it along -z
  const Mesh cup =
      merge(merge(merge(testmesh::cube({-12, -12, -20}, {12, 12, -12}), testmesh::cube({-12, -12, -12}, {-10, 12, 12})),
                  merge(testmesh::cube({10, -12, -12}, {12, 12, 12}), testmesh::cube({-10, -12, -12}, {10, -10, 12}))),
            testmesh::cube({-10, 10, -12}, {10, 12, 12}));
  const Scene art(cup);
  const Shadow up(cup, {0, 0, 1}, 1.75), down(cup, {0, 0, -1}, 1.75);
  const Lines summit{{{-6, 0, 6}, {6, 0, 6}, 0.75, 0.75}};  // a summit strut inside the cup
  FeelerOptions opt = feelerOptions(30, 3, 1.75, 0.75, 3.25, 24);
  opt.goal = 6;
  opt.pull = &up;
  opt.other = &down;
  opt.sided = true;
  opt.sidePoint = {0, 0, 0};
  opt.sideNormal = {0, 0, -1};  // the summit's side: dot(x - p, -z) <= 0
  const std::vector<V3> floor{{0, 0, -12}};
  // the control: kept to its side, no summit feeler gets within a cell (goal) of the floor, and
  // the base cannot come off from inside the cup: across
  FeelerStats s0;
  CHECK(feelers(summit, art, floor, opt, &s0).empty());
  CHECK(s0.outcome == std::vector<FeelerStats::Outcome>{FeelerStats::kAcross});
  // across: one feeler from a start 2 radius + 0.05 above the plane, down past it to the floor,
  // clear of the cup by keep and of the summit's way off all along
  FeelerOptions across = opt;
  across.across = true;
  FeelerStats s1;
  const Lines f = feelers(summit, art, floor, across, &s1);
  CHECK(s1.outcome == std::vector<FeelerStats::Outcome>{FeelerStats::kMade});
  REQUIRE(f.size() == 1);
  CHECK(f[0].a.z >= 2 * opt.radius + 0.05);
  CHECK(f[0].b.z < -8);  // well past the plane
  CHECK(norm(f[0].b - floor[0]) <= opt.reach);
  size_t bad = 0;
  for (int k = 0; k <= 200; ++k) {
    const V3 x = f[0].a + (f[0].b - f[0].a) * (k / 200.0);
    bad += art.distance(x) < opt.keep || up.blocked(x);
  }
  CHECK(bad == 0);
  // a pin's site on the plane in the way (seen along z): none is made
  across.avoid = {{0, 0, 0}};
  across.avoidRadius = 9;
  FeelerStats s2;
  CHECK(feelers(summit, art, floor, across, &s2).empty());
}
