// test_solidify_bounds.cpp: solidify's node bounds (the clearance guarantee's balls) and how far
// merged hulls reach, beside test_solidify.cpp's joints.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "lattice.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "octet_lines.h"
#include "scene.h"
#include "solidify.h"
#include "solidify_test_util.h"
#include "test_meshes.h"

using namespace gk;
using namespace solidify_test;
using testmesh::kDirs110;
using testmesh::octetLines;
// ---------------------------------------------------------------------------- node bounds

namespace {

// Checks solidify's clearance guarantee on points sampled over m's surface (vertices, edge
// midpoints, face centres and points near each corner): each is within its radius of a centre
// line of ls (up to the hulls' snapping) or inside one of st.nodeBounds. Returns how many
// points needed a ball (so a test can see the bounds mattered), and counts the points that
// were covered by neither into `outside`.
size_t checkNodeBounds(const Mesh& m, const Lines& ls, double radius, const SolidifyStats& st, size_t& outside) {
  const double tol = 1e-6 * norm(m.bbox().size());
  size_t needed = 0;
  outside = 0;
  auto inLines = [&](V3 p) {
    for (const Seg& sg : ls) {
      const V3 d = sg.b - sg.a;
      const double dd = dot(d, d);
      const double t = dd > 0 ? std::clamp(dot(p - sg.a, d) / dd, 0.0, 1.0) : 0.0;
      const double ra = sg.ra > 0 ? sg.ra : radius, rb = sg.rb > 0 ? sg.rb : radius;
      if (norm(sg.a + d * t - p) <= ra + (rb - ra) * t + tol) return true;
    }
    return false;
  };
  auto inBall = [&](V3 p) {
    for (const NodeBound& b : st.nodeBounds)
      if (norm(p - b.c) <= b.R) return true;
    return false;
  };
  auto sample = [&](V3 p) {
    if (inLines(p)) return;
    ++needed;
    if (!inBall(p)) ++outside;
  };
  for (const V3& p : m.V) sample(p);
  for (const auto& f : m.F) {
    const V3 a = m.V[f[0]], b = m.V[f[1]], c = m.V[f[2]];
    sample((a + b + c) / 3);
    sample((a + b) * 0.5);
    sample((b + c) * 0.5);
    sample((c + a) * 0.5);
    sample(a * 0.8 + b * 0.1 + c * 0.1);
    sample(a * 0.1 + b * 0.8 + c * 0.1);
    sample(a * 0.1 + b * 0.1 + c * 0.8);
  }
  return needed;
}

}  // namespace

TEST_CASE("solidify: node bounds hold every hull that bulges past the struts") {
  SUBCASE("a star node of 12 octet struts") {
    Lines ls;
    for (V3 d : kDirs110) {
      ls.push_back({{0, 0, 0}, normalized(d) * 20});
      ls.push_back({{0, 0, 0}, normalized(d) * -20});
    }
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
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
    const Mesh m2 = solidify(ls, {.radius = 1, .sides = 8});
    CHECK(m2.V.size() == m.V.size());
  }
  SUBCASE("merged nodes, joined ends and varying radii") {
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
    for (const Lines* ls : {&zig, static_cast<const Lines*>(&eroded), &graded}) {
      SolidifyStats st;
      const Mesh m = solidify(*ls, {.radius = 1, .sides = 8}, &st);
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
    const Mesh m = solidify(below, {.radius = r, .sides = 6, .flushPlane = &pl}, &st);
    CHECK(st.nodeBounds.size() >= st.nodes);
    size_t outside = 0;
    CHECK(checkNodeBounds(m, below, r, st, outside) > 0);
    CHECK(outside == 0);
    std::mt19937 rng(9);
    std::normal_distribution<double> gn;
    Lines star;
    for (int i = 0; i < 20; ++i) star.push_back({{0, 0, 0}, normalized(V3{gn(rng), gn(rng), gn(rng)}) * 8.0});
    SolidifyStats st2;
    const Mesh m2 = solidify(star, {.radius = 1, .sides = 6}, &st2);
    checkNodeBounds(m2, star, 1, st2, outside);
    CHECK(outside == 0);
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
