// test_solidify_bounds.cpp: unit tests of solidify's node bounds (the clearance guarantee) and of
// merged hulls staying local and linear on large frames.
#include <doctest/doctest.h>

#include "solidify_test_util.h"

using namespace soltest;
using testmesh::kDirs110;
using testmesh::relDiff;

namespace {
// Nodes merged across a short strut, ends eroded short of a node, tapered struts.
std::vector<Lines> mergedCases() {
  const V3 A{0, 0, 0}, B{0.5, 0, 0};
  const Lines zig = {{A, B}, {A, {-10, 8, 0}}, {A, {-10, -8, 1}}, {B, {10, 8, 0}}, {B, {10, -8, -1}}};
  Lines eroded;
  for (V3 d0 : kDirs110) {
    const V3 d = normalized(d0);
    eroded.push_back({d * 0.1, d * 12});
    eroded.push_back({d * -0.3, d * -12});
  }
  const Lines graded = {
      {{0, 0, 0}, {20, 0, 0}, 2, 0.5}, {{0, 0, 0}, {0, 20, 0}, 2, 1}, {{0, 0, 0}, {-14, -14, 3}, 0.7, 0}};
  return {zig, eroded, graded};
}
}  // namespace

// The node hulls (SolidifyJoints::hull) bulge past the struts, inside their node bounds.
TEST_CASE("solidify: node bounds hold every hull that bulges past the struts") {
  SUBCASE("a star node of 12 octet struts") {
    Lines ls;
    for (V3 d : kDirs110) {
      ls.push_back({{0, 0, 0}, normalized(d) * 20});
      ls.push_back({{0, 0, 0}, normalized(d) * -20});
    }
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = 8, .joints = SolidifyJoints::hull}, &st);
    REQUIRE(st.nodeBounds.size() == 1);
    const NodeBound b = st.nodeBounds[0];
    CHECK(norm(b.c) == 0);  // about the node
    // The hull's reach: beyond the radius (it bulges), and its ball is tight (its farthest
    // vertex lies on it, up to the epsilon).
    CHECK(b.R > 1);
    double far = 0;
    for (const V3& p : m.V)
      if (norm(p) < b.R * 1.0001) far = std::max(far, norm(p));
    CHECK(b.R >= far);
    CHECK(b.R <= far * (1 + 1e-6));
    size_t outside = 0;
    CHECK(checkNodeBounds(m, ls, 1, st, outside) > 0);  // the hull's faces bulge past the struts
    CHECK(outside == 0);
    // Without the ball, those points are covered by nothing: the check can fail.
    SolidifyStats none = st;
    none.nodeBounds.clear();
    checkNodeBounds(m, ls, 1, none, outside);
    CHECK(outside > 0);
    // Without stats nothing is collected, and the mesh is the same.
    const Mesh m2 = solidify(ls, {.radius = 1, .sides = 8, .joints = SolidifyJoints::hull});
    CHECK(m2.V.size() == m.V.size());
  }
  SUBCASE("merged nodes, joined ends and varying radii") {
    const std::vector<Lines> cases = mergedCases();
    for (const Lines* ls : {&cases[0], &cases[1], &cases[2]}) {
      SolidifyStats st;
      const Mesh m = solidify(*ls, {.radius = 1, .sides = 8, .joints = SolidifyJoints::hull}, &st);
      CHECK(st.nodeBounds.size() >= 1);
      size_t outside = 0;
      CHECK(checkNodeBounds(m, *ls, 1, st, outside) > 0);
      CHECK(outside == 0);
    }
  }
  SUBCASE("a frame carved around a sphere, split flush on a plane, with random directions") {
    const double r = 0.75;
    const Mesh ball = sphereBall();
    Scene scene(ball);
    const Plane pl = kSphereFramePlane;
    const Lines below = split(sphereFrame(scene, r), pl).first;
    SolidifyStats st;
    const Mesh m = solidify(below, {.radius = r, .sides = 6, .flushPlane = &pl, .joints = SolidifyJoints::hull}, &st);
    CHECK(st.nodeBounds.size() >= st.nodes);
    size_t outside = 0;
    CHECK(checkNodeBounds(m, below, r, st, outside) > 0);
    CHECK(outside == 0);
    std::mt19937 rng(9);
    std::normal_distribution<double> gn;
    Lines star;
    for (int i = 0; i < 20; ++i) star.push_back({{0, 0, 0}, normalized(V3{gn(rng), gn(rng), gn(rng)}) * 8.0});
    SolidifyStats st2;
    const Mesh m2 = solidify(star, {.radius = 1, .sides = 6, .joints = SolidifyJoints::hull}, &st2);
    checkNodeBounds(m2, star, 1, st2, outside);
    CHECK(outside == 0);
  }
}

// The exact joints lie inside the struts' frustums: nothing reaches past the struts, and the
// node bounds hold every union (the same shapes as the hull case above).
TEST_CASE("solidify: exact joints stay within the struts") {
  Lines star;
  for (V3 d : kDirs110) {
    star.push_back({{0, 0, 0}, normalized(d) * 20});
    star.push_back({{0, 0, 0}, normalized(d) * -20});
  }
  const std::vector<Lines> cases = mergedCases();
  for (const Lines* ls : {static_cast<const Lines*>(&star), &cases[0], &cases[1], &cases[2]}) {
    SolidifyStats st;
    const Mesh m = solidify(*ls, {.radius = 1, .sides = 8, .joints = SolidifyJoints::exact}, &st);
    checkSolid(m, 1, true, ls, 1);
    CHECK(st.nodeBounds.size() >= 1);
    CHECK(st.jointUnions == st.nodeBounds.size());
    size_t outside = 0;
    CHECK(checkNodeBounds(m, *ls, 1, st, outside) == 0);
    CHECK(outside == 0);
    // Against the hulls of the same struts: less volume (no crotch filled).
    const Mesh h = solidify(*ls, {.radius = 1, .sides = 8, .joints = SolidifyJoints::hull});
    CHECK(signedVolume(m) < signedVolume(h));
  }
}

TEST_CASE("solidify: merged hulls stay local with struts a few radii long") {
  // The octet job around Nefertiti at 60 mm and 12 cells (struts 4.1 mm, 5.5 radii): merging
  // across too-short struts once ran away here, into one hull of 2500 nodes (minutes in the
  // offsets, a convex blob across the frame). Every hull must stay within about a cell.
  namespace fs = std::filesystem;
  const fs::path file = fs::path(GML_SOURCE_DIR) / ".." / "shared" / "artefacts" / "nefertiti_lowres.obj";
  if (!fs::exists(file)) {
    MESSAGE("skipped: no " << file.string());
    return;
  }
  Mesh art = loadMesh(file.string());
  const Box ab = art.bbox();
  art = scale(std::move(art), 60 / std::max({ab.size().x, ab.size().y, ab.size().z}));
  Scene scene(art);
  const Box b = scene.bounds();
  const double r = 0.75, ext = std::max({b.size().x, b.size().y, b.size().z}) + 10, cell = ext / 12;
  const V3 c = (b.min + b.max) * 0.5;
  Lines ls = translate(octetLines(12, cell), c - V3{ext / 2, ext / 2, ext / 2});
  ls = erode(carve(ls, scene), scene, r + 1);
  const Plane pl{c, {0, 0, 1}};
  for (int half = 0; half < 2; ++half) {
    const Lines part = half ? split(ls, pl).second : split(ls, pl).first;
    SolidifyStats st;
    const Mesh m = solidify(part, {.radius = r, .sides = 8, .flushPlane = &pl}, &st);
    CAPTURE(half);
    // Detached struts are closed prisms of their own (overlapping the hulls at their ends).
    const MeshStats ms = analyze(m);
    CHECK(ms.closed());
    CHECK(ms.oriented);
    CHECK(ms.components >= st.pieces);
    CHECK(ms.components <= st.pieces + 2 * st.detachedStruts);
    CHECK(st.detachedStruts * 50 < st.struts);
    double worst = 0;
    for (const NodeBound& nb : st.nodeBounds) worst = std::max(worst, nb.R);
    CHECK(worst < 1.5 * cell);
    MESSAGE("struts ", st.struts, ", merged nodes ", st.mergedNodes, ", detached ", st.detachedStruts,
            ", largest hull ball ", worst);
  }
}

TEST_CASE("solidify: a block of parallel struts closer than their radii stays linear") {
  // Rows of long parallel struts 0.3 apart with radius 0.5: every end touches its neighbours'
  // struts. Joined end to end without a bound this made hulls of thousands of rings (offsets
  // quadratic in the rings) and the contact search scanned every node for every end.
  auto block = [](int rows) {
    Lines ls;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < 25; ++j) ls.push_back({{i * 0.3, -5, j * 0.3}, {i * 0.3, 70, j * 0.3}});
    return ls;
  };
  SolidifyStats small, big;
  const Lines a = block(8), b = block(32);
  const Mesh ma = solidify(a, {.radius = 0.5, .sides = 8}, &small);
  const Mesh mb = solidify(b, {.radius = 0.5, .sides = 8}, &big);
  CHECK(small.struts == a.size());
  CHECK(big.struts == b.size());
  CHECK(small.joinedEnds > 0);
  // Four times the struts: the work stays within ~4x (quadratic would be ~16x).
  CHECK(big.work < 6 * small.work);
  const MeshStats sa = analyze(ma);
  CHECK(sa.boundary_edges == 0);
  CHECK(sa.nonmanifold_edges == 0);
}

// The exact joints on a split frame: both halves closed and within their struts, ending flat on
// the plane (the base below it; the summit above where no strut lies in it), with a union at
// every junction.
TEST_CASE("solidify: exact joints end flat on the flush plane") {
  const Lines ls = octetLines(2, 10);
  for (double z : {2.5, 10.0}) {
    const Plane pl{{0, 0, z}, {0, 0, 1}};
    auto [below, above] = split(ls, pl);
    const SolidifyOptions o{.radius = 0.75, .sides = 8, .flushPlane = &pl, .joints = SolidifyJoints::exact};
    SolidifyStats sb, sa;
    const Mesh mb = solidify(below, o, &sb), ma = solidify(above, o, &sa);
    CAPTURE(z);
    checkSolid(mb, sb.pieces, true, &below, 0.75);
    checkSolid(ma, sa.pieces, true, &above, 0.75);
    CHECK(mb.bbox().max.z <= z + 1e-9);
    if (z == 2.5) CHECK(ma.bbox().min.z >= z - 1e-9);  // through a node layer, struts lie in the plane
    CHECK(sb.jointUnions >= sb.nodes);
    CHECK(sb.flushEnds + sb.flushNodes > 0);
  }
}
