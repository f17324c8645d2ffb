// test_solidify_unions.cpp: unit tests of solidify's union clusters (joint_union): short struts,
// stubs, tapers, high valence, shallow angles, overlaps, and no cascade through an octet.
#include <doctest/doctest.h>

#include "solidify_test_util.h"

using namespace soltest;
using testmesh::kDirs110;
using testmesh::relDiff;

namespace {

// solidify with every cluster a union (hullClusters off): the invariants of checkSolid (exact
// self-intersection test included), vertices within 2 % of the radius of some strut, the
// volume within 1 % of unionVolume's ray-integrated union of the same prisms, and the node
// bounds holding whatever lies outside the struts.
SolidifyStats checkUnion(const Lines& ls, double r, int sides, size_t wantUnions = 1) {
  SolidifyStats st;
  SolidifyOptions o;
  o.radius = r;
  o.sides = sides;
  o.hullClusters = false;
  const Mesh m = solidify(ls, o, &st);
  checkSolid(m, 1, true, &ls, r, 0.02 * r);
  CHECK(st.unionClusters >= wantUnions);
  CHECK(st.fallbackNodes == 0);
  CHECK(st.detachedStruts == 0);
  const UnionVolumeInfo uv = unionVolume(ls, r, sides);
  CHECK(std::fabs(signedVolume(m) - uv.volume) <= 0.01 * uv.volume + 2 * uv.errorEstimate);
  size_t outside = 0;
  checkNodeBounds(m, ls, r, st, outside);
  CHECK(outside == 0);
  MESSAGE("triangles ", m.F.size(), ", unions ", st.unionClusters, ", volume ", signedVolume(m), " vs union ",
          uv.volume);
  return st;
}

}  // namespace

TEST_CASE("solidify: unions join short struts, stubs, tapers, 26 struts, shallow angles and overlaps") {
  SUBCASE("a strut shorter than its radius between two junctions") {
    const V3 A{0, 0, 0}, B{0.5, 0, 0};
    checkUnion({{A, B}, {A, {-10, 8, 0}}, {A, {-10, -8, 1}}, {B, {10, 8, 0}}, {B, {10, -8, -1}}}, 1, 8);
  }
  SUBCASE("stubs of length 0.3, 0.001 and 0 at a 5-valent node") {
    for (double len : {0.3, 0.001, 0.0}) {
      CAPTURE(len);
      Lines ls;
      for (V3 d : {V3{1, 0, 0}, V3{-1, 0, 0}, V3{0, 1, 0}, V3{0, -1, 0}, V3{0, 0, 1}})
        ls.push_back({{0, 0, 0}, d * 15});
      ls.push_back({{0, 0, 0}, {0, 0, -len}});  // length 0: dropped, the node is a plain hull
      checkUnion(ls, 1, 6, len > 0 ? 1 : 0);
    }
  }
  SUBCASE("tapered struts, a radius per end") {
    const V3 A{0, 0, 0}, B{0.8, 0, 0};
    checkUnion({{A, B, 1.0, 0.6},
                {A, {-10, 8, 0}, 1.0, 0.5},
                {A, {-10, -8, 1}, 1.0, 1.2},
                {B, {10, 8, 0}, 0.6, 0.6},
                {B, {10, -8, -1}, 0.6, 0.9}},
               1, 8);
  }
  SUBCASE("26 struts at a node, each 3 radii long") {
    Lines ls;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k)
          if (i || j || k) ls.push_back({{0, 0, 0}, normalized(V3{double(i), double(j), double(k)}) * 1.5});
    checkUnion(ls, 0.5, 8);
  }
  SUBCASE("struts 10 degrees apart") {
    const double t = 10 * std::numbers::pi / 180;
    checkUnion({{{0, 0, 0}, {6, 0, 0}}, {{0, 0, 0}, {6 * std::cos(t), 6 * std::sin(t), 0}}, {{0, 0, 0}, {-6, 0, 0}}}, 1,
               8);
  }
  SUBCASE("parallel struts overlapping along their length") {
    checkUnion({{{0, 0, 0}, {6, 0, 0}}, {{0.5, 0.3, 0}, {9, 0.3, 0}}}, 1, 8);
  }
  SUBCASE("collinear overlapping struts with a branch") {
    // The graph splits the overlap into shared struts: plain nodes, no union needed.
    SolidifyOptions o{.radius = 1, .sides = 8, .hullClusters = false};
    const Lines ls = {{{0, 0, 0}, {6, 0, 0}}, {{3, 0, 0}, {9, 0, 0}}, {{3, 0, 0}, {3, 6, 0}}};
    const Mesh m = solidify(ls, o);
    checkSolid(m, 1, true, &ls, 1);
    CHECK(relDiff(signedVolume(m), unionVolume(ls, 1, 8).volume) < 0.015);
  }
}

TEST_CASE("solidify: union clusters do not cascade through an octet of short struts") {
  // Octet struts 3.77 radii long (4 mm cells, 0.75 mm radius: rings fit at both ends, just) with
  // short stubs at some nodes, as carving leaves them: each stub joins its node into a union,
  // and the unions must stay there, not spread across the lattice.
  Lines ls = octetStruts(4, 4, 0, 5);
  std::mt19937 rng(3);
  std::normal_distribution<double> gn;
  for (size_t i = 0; i < ls.size(); i += 97)
    ls.push_back({ls[i].a, ls[i].a + normalized(V3{gn(rng), gn(rng), gn(rng)}) * 0.4});
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 0.75, .sides = 8, .hullClusters = false}, &st);
  const MeshStats s = analyze(m);
  CHECK(s.closed());
  CHECK(s.oriented);
  CHECK(s.components == 1);
  CHECK(st.unionClusters >= 10);
  CHECK(st.detachedStruts == 0);
  CHECK(st.fallbackNodes == 0);
  double worst = 0;
  for (const NodeBound& nb : st.nodeBounds) worst = std::max(worst, nb.R);
  CHECK(worst < 4);  // a ball within a cell
  CHECK(st.mergedNodes < 3 * st.unionClusters);
  // Single nodes keep their hulls, which bulge past the union: 11 % here, where struts are 3.77
  // radii long (the same frame with hull clusters is within 0.5 % of this one).
  const UnionVolumeInfo uv = unionVolume(ls, 0.75, 8);
  CHECK(relDiff(signedVolume(m), uv.volume) < 0.15);
  MESSAGE("struts ", st.struts, ", unions ", st.unionClusters, ", merged nodes ", st.mergedNodes, ", largest ball ",
          worst, ", triangles ", m.F.size());
}

TEST_CASE("solidify: a frame of 4 mm cells and 0.75 mm struts carved around a sphere joins in local unions") {
  // Carving and eroding leave short stubs that touch their neighbours everywhere near the
  // sphere, so many nodes join unions; with rings bounded by the whole extent of nearby pieces
  // they cascaded into one union of the whole lattice (or a refusal past the grid limit).
  const double r = 0.75;
  const Mesh ball = sphereBall();
  Scene scene(ball);
  const Plane pl = kSphereFramePlane;
  const Lines ls = erode(carve(translate(octetLines(8, 4), {-16, -16, -16}), scene), scene, r + 1);
  auto [below, above] = split(ls, pl);
  for (const Lines* half : {&below, &above}) {
    SolidifyStats st;
    const Mesh m = solidify(*half, {.radius = r, .sides = 8, .flushPlane = &pl}, &st);
    const MeshStats ms = analyze(m);
    CHECK(ms.closed());
    CHECK(ms.oriented);
    CHECK(ms.components == 1);
    CHECK(st.pieces == 1);
    CHECK(st.unionClusters >= 10);
    CHECK(st.fallbackNodes == 0);
    CHECK(st.detachedStruts == 0);
    CHECK(st.mergedNodes < 40 * st.unionClusters);  // many small unions, not one over the lattice
    MESSAGE("struts ", st.struts, ", unions ", st.unionClusters, ", merged nodes ", st.mergedNodes,
            ", union triangles ", st.unionTriangles, " of ", m.F.size());
  }
}
