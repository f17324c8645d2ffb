// test_solidify.cpp: unit tests of solidify (node hulls, sleeves, caps, flush cuts), its exact
// hull and node finding, and keepConnected; checked through invariants and volumes.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <numbers>
#include <random>

#include "hull3.h"
#include "lattice.h"
#include "lattice_graph.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "mesh_ops.h"
#include "scene.h"
#include "solidify.h"
#include "test_meshes.h"
#include "octet_lines.h"
#include "solidify_test_util.h"

using namespace gk;
using testmesh::kDirs110;
using testmesh::octetLines;
using testmesh::relDiff;
using namespace solidify_test;

namespace {

// True when segment pq crosses triangle abc properly (not merely touching), with a tolerance
// relative to the triangle's size.
bool segmentHitsTriangle(V3 p, V3 q, V3 a, V3 b, V3 c) {
  const V3 nrm = cross(b - a, c - a);
  const double area2 = norm(nrm);
  if (!(area2 > 0)) return false;
  const double scale = std::max({norm(b - a), norm(c - a), norm(c - b)});
  const double eps = 1e-9 * scale * area2;
  const double dp = dot(nrm, p - a), dq = dot(nrm, q - a);
  if (!((dp > eps && dq < -eps) || (dp < -eps && dq > eps))) return false;
  const V3 x = p + (q - p) * (dp / (dp - dq));
  const double w0 = dot(cross(b - a, x - a), nrm), w1 = dot(cross(c - b, x - b), nrm),
               w2 = dot(cross(a - c, x - c), nrm);
  const double e2 = 1e-9 * area2 * area2;
  return w0 > e2 && w1 > e2 && w2 > e2;
}

// Number of pairs of triangles that intersect, ignoring pairs that share a vertex (by index or
// by position). Sweep and prune on x.
size_t intersectingPairs(const Mesh& m) {
  const size_t T = m.F.size();
  std::vector<Box> bb(T);
  for (size_t i = 0; i < T; ++i)
    for (int k = 0; k < 3; ++k) bb[i].add(m.V[m.F[i][k]]);
  std::vector<size_t> order(T);
  for (size_t i = 0; i < T; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return bb[a].min.x < bb[b].min.x; });
  auto same = [](V3 a, V3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  size_t hits = 0;
  for (size_t x = 0; x < T; ++x) {
    const size_t i = order[x];
    for (size_t y = x + 1; y < T && bb[order[y]].min.x <= bb[i].max.x; ++y) {
      const size_t j = order[y];
      if (bb[j].min.y > bb[i].max.y || bb[j].max.y < bb[i].min.y || bb[j].min.z > bb[i].max.z ||
          bb[j].max.z < bb[i].min.z)
        continue;
      bool share = false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) share |= m.F[i][a] == m.F[j][b] || same(m.V[m.F[i][a]], m.V[m.F[j][b]]);
      if (share) continue;
      const V3 A[3] = {m.V[m.F[i][0]], m.V[m.F[i][1]], m.V[m.F[i][2]]};
      const V3 B[3] = {m.V[m.F[j][0]], m.V[m.F[j][1]], m.V[m.F[j][2]]};
      bool hit = false;
      for (int e = 0; e < 3 && !hit; ++e) {
        hit |= segmentHitsTriangle(A[e], A[(e + 1) % 3], B[0], B[1], B[2]);
        hit |= segmentHitsTriangle(B[e], B[(e + 1) % 3], A[0], A[1], A[2]);
      }
      hits += hit;
    }
  }
  return hits;
}

// How far the solid reaches past the prisms: the largest (distance to the nearest segment's
// axis - that segment's radius there) over the vertices. Never more than the hulls' snapping.
double reachPastPrisms(const Mesh& m, const Lines& ls, double radius) {
  double worst = -INFINITY;
  for (const V3& p : m.V) {
    double best = INFINITY;
    for (const Seg& sg : ls) {
      const V3 d = sg.b - sg.a;
      const double dd = dot(d, d);
      if (!(dd > 0)) continue;
      const double t = std::clamp(dot(p - sg.a, d) / dd, 0.0, 1.0);
      const double ra = sg.ra > 0 ? sg.ra : radius, rb = sg.rb > 0 ? sg.rb : radius;
      best = std::min(best, norm(sg.a + d * t - p) - (ra + (rb - ra) * t));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The invariants every solidify result must have; with segments, also that no vertex lies
// outside the prisms (beyond snapping).
void checkSolid(const Mesh& m, size_t components, bool bruteForce = true, const Lines* ls = nullptr,
                double radius = 0) {
  const MeshStats s = analyze(m);
  CHECK(s.boundary_edges == 0);
  CHECK(s.nonmanifold_edges == 0);
  CHECK(s.nonmanifold_vertices == 0);
  CHECK(s.oriented);
  CHECK(s.components == components);
  CHECK(s.degenerate == 0);
  CHECK(s.volume > 0);
  CHECK(std::fabs(s.volume - signedVolume(m)) <= 1e-9 * std::fabs(s.volume));
  if (bruteForce) CHECK(intersectingPairs(m) == 0);
  if (ls) CHECK(reachPastPrisms(m, *ls, radius) < 1e-6 * norm(m.bbox().size()));
}

// Solidifies ls (radius 1) into one solid, checked as above, and returns how far its volume is
// from the union of the same prisms (relative).
double unionVolumeError(const Lines& ls, int sides, SolidifyStats& st) {
  const Mesh m = solidify(ls, {.radius = 1, .sides = sides}, &st);
  checkSolid(m, 1);
  return relDiff(signedVolume(m), unionVolume(ls, 1, sides).volume);
}

// Struts between the FCC nodes (cell a, n cells per axis, from the origin) that are nearest
// neighbours, each node jittered by up to `jitter` per axis.
Lines octetStruts(int cells, double a, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int N = 2 * cells;  // half-cell grid
  auto id = [&](int i, int j, int k) { return (i * (N + 1) + j) * (N + 1) + k; };
  std::vector<V3> pos((N + 1) * (N + 1) * (N + 1));
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j)
      for (int k = 0; k <= N; ++k) pos[id(i, j, k)] = V3{i * a / 2 + u(rng), j * a / 2 + u(rng), k * a / 2 + u(rng)};
  Lines out;
  for (int i = 0; i <= N; ++i)
    for (int j = 0; j <= N; ++j)
      for (int k = 0; k <= N; ++k) {
        if ((i + j + k) % 2) continue;
        for (V3 d : kDirs110) {
          const int i2 = i + int(d.x), j2 = j + int(d.y), k2 = k + int(d.z);
          if (i2 < 0 || j2 < 0 || k2 < 0 || i2 > N || j2 > N || k2 > N) continue;
          out.push_back({pos[id(i, j, k)], pos[id(i2, j2, k2)]});
        }
      }
  return out;
}

}  // namespace
TEST_CASE("solidify: a single strut is exactly its prism") {
  const Lines ls = {{{0, 0, 0}, {10, 3, -2}}};
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
  checkSolid(m, 1);
  CHECK(relDiff(signedVolume(m), prismVolume(ls[0], 1, 8)) < 1e-12);
  CHECK(st.struts == 1);
  CHECK(st.ends == 2);
  CHECK(st.nodes == 0);
  CHECK(st.pieces == 1);
}

TEST_CASE("solidify: a star node of 12 octet struts") {
  for (int sides : {3, 4, 8, 16, 64}) {
    Lines ls;
    const double L = 20;
    for (V3 d : kDirs110) {
      ls.push_back({{0, 0, 0}, normalized(d) * L});
      ls.push_back({{0, 0, 0}, normalized(d) * -L});
    }
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = sides}, &st);
    CAPTURE(sides);
    checkSolid(m, 1, sides <= 16, &ls, 1);
    CHECK(st.nodes == 1);
    CHECK(st.ends == 12);
    CHECK(st.fallbackNodes == 0);
    CHECK(st.mergedNodes == 0);
    const UnionVolumeInfo uv = unionVolume(ls, 1, sides);
    CHECK(signedVolume(m) > uv.volume);  // the hull fills between the struts
    CHECK(relDiff(signedVolume(m), uv.volume) < (sides == 3 ? 0.04 : 0.03));
  }
}

TEST_CASE("solidify: two struts at 10 degrees sharing an end") {
  const double t = 10 * std::numbers::pi / 180;
  for (double L : {80.0, 30.0, 5.0}) {
    const Lines ls = {{{0, 0, 0}, {L, 0, 0}}, {{0, 0, 0}, {L * std::cos(t), L * std::sin(t), 0}}};
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
    CAPTURE(L);
    checkSolid(m, 1, true, &ls, 1);
    const UnionVolumeInfo uv = unionVolume(ls, 1, 8);
    // Long struts: a node hull between rings about r / tan(5 deg) = 11.4 r out. Short ones
    // (5 r) cannot have rings: the struts are hulled whole with their node.
    if (L == 80) CHECK(relDiff(signedVolume(m), uv.volume) < 0.05);
    if (L == 5) CHECK(st.mergedNodes == 3);
    CHECK(signedVolume(m) >= uv.volume * 0.999);
  }
}

TEST_CASE("solidify: struts shorter than their radius") {
  SUBCASE("alone") {
    const Lines ls = {{{0, 0, 0}, {0.4, 0.1, 0}}};
    const Mesh m = solidify(ls, {.radius = 1, .sides = 8});
    checkSolid(m, 1);
    CHECK(relDiff(signedVolume(m), prismVolume(ls[0], 1, 8)) < 1e-9);
  }
  SUBCASE("between two junctions") {
    // A zig-zag whose middle strut (0.5 long, radius 1) joins two 3-valent nodes.
    const V3 A{0, 0, 0}, B{0.5, 0, 0};
    const Lines ls = {{A, B}, {A, {-10, 8, 0}}, {A, {-10, -8, 1}}, {B, {10, 8, 0}}, {B, {10, -8, -1}}};
    SolidifyStats st;
    CHECK(unionVolumeError(ls, 8, st) < 0.06);
    CHECK(st.mergedNodes == 2);
  }
  SUBCASE("a stub at a node") {
    // A strut carved to a stub 0.3 long next to a 6-valent node.
    Lines ls;
    for (V3 d : {V3{1, 0, 0}, V3{-1, 0, 0}, V3{0, 1, 0}, V3{0, -1, 0}, V3{0, 0, 1}}) ls.push_back({{0, 0, 0}, d * 15});
    ls.push_back({{0, 0, 0}, {0, 0, -0.3}});
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = 6}, &st);
    checkSolid(m, 1);
    CHECK(st.mergedNodes == 2);
  }
}

TEST_CASE("solidify: radius varying per end") {
  const Lines one = {{{0, 0, 0}, {0, 0, 12}, 0.5, 1.5}};
  const Mesh m1 = solidify(one, {.radius = 1, .sides = 12});
  checkSolid(m1, 1);
  CHECK(relDiff(signedVolume(m1), prismVolume(one[0], 1, 12)) < 1e-12);
  // A node joining a thin and a thick end, and a graded chain.
  const Lines ls = {{{0, 0, 0}, {20, 0, 0}, 2, 0.5}, {{0, 0, 0}, {0, 20, 0}, 2, 1}, {{0, 0, 0}, {-14, -14, 3}, 0.7, 0}};
  SolidifyStats st;
  CHECK(unionVolumeError(ls, 8, st) < 0.08);
  CHECK(st.fallbackNodes == 0);
}

TEST_CASE("solidify: a crossing of two segments in their middles") {
  const Lines ls = {{{-10, 0, 0}, {10, 0, 0}}, {{0, -10, 0}, {0, 10, 0}}};
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
  checkSolid(m, 1);
  CHECK(st.crossings == 1);
  CHECK(st.nodes == 1);
  CHECK(st.struts == 4);
  CHECK(st.ends == 4);
  const UnionVolumeInfo uv = unionVolume(ls, 1, 8);
  CHECK(relDiff(signedVolume(m), uv.volume) < 0.03);
  // Near misses within the tolerance are crossings too; farther ones are not.
  const Lines near = {{{-10, 0, 0}, {10, 0, 0}}, {{0, -10, 1e-7}, {0, 10, 1e-7}}};
  CHECK(analyze(solidify(near, {.radius = 1, .sides = 8})).components == 1);
  const Lines apart = {{{-10, 0, 0}, {10, 0, 0}}, {{0, -10, 3}, {0, 10, 3}}};
  CHECK(analyze(solidify(apart, {.radius = 1, .sides = 8})).components == 2);
}

TEST_CASE("solidify: a randomly jittered octet lattice") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Lines ls = octetStruts(2, 10, 0.4, seed);
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 0.6, .sides = 6}, &st);
    CAPTURE(seed);
    checkSolid(m, 1, true, &ls, 0.6);
    CHECK(st.fallbackNodes == 0);
    const UnionVolumeInfo uv = unionVolume(ls, 0.6, 6);
    CHECK(relDiff(signedVolume(m), uv.volume) < 0.06);
    MESSAGE("jittered octet: struts ", st.struts, " nodes ", st.nodes, " volume ", signedVolume(m), " union ",
            uv.volume);
  }
}

TEST_CASE("solidify: octet lattice lines as the frame script makes them") {
  const Lines ls = octetLines(2, 10);
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 0.75, .sides = 8}, &st);
  checkSolid(m, 1);
  CHECK(st.fallbackNodes == 0);
  CHECK(st.crossings > 0);
  const UnionVolumeInfo uv = unionVolume(ls, 0.75, 8);
  CHECK(relDiff(signedVolume(m), uv.volume) < 0.06);
}

TEST_CASE("solidify: ends on the flush plane end flat on it") {
  const Lines ls = octetLines(2, 10);
  for (double z : {2.5, 10.0}) {  // between node layers, and through one
    const Plane pl{{0, 0, z}, {0, 0, 1}};
    auto [below, above] = split(ls, pl);
    SolidifyOptions o{.radius = 0.75, .sides = 8, .flushPlane = &pl};
    SolidifyStats sb, sa;
    const Mesh mb = solidify(below, o, &sb), ma = solidify(above, o, &sa);
    CAPTURE(z);
    checkSolid(mb, sb.pieces, true, &below, 0.75);
    checkSolid(ma, sa.pieces, true, &above, 0.75);
    CHECK(sb.flushEnds + sb.flushNodes > 0);
    // The base stays below the plane and reaches it with flat faces.
    CHECK(mb.bbox().max.z <= z + 1e-9);
    double flatArea = 0;
    for (auto& f : mb.F) {
      const V3 a = mb.V[f[0]], b = mb.V[f[1]], c = mb.V[f[2]];
      if (std::fabs(a.z - z) < 1e-9 && std::fabs(b.z - z) < 1e-9 && std::fabs(c.z - z) < 1e-9) {
        const V3 nn = cross(b - a, c - a);
        CHECK(nn.z > 0);  // facing up, out of the base
        flatArea += norm(nn) / 2;
      }
    }
    CHECK(flatArea > 0);
    if (z == 2.5) CHECK(ma.bbox().min.z >= z - 1e-9);
  }
}

TEST_CASE("solidify: ends eroded just short of a node are hulled together") {
  // Six lines through X, each stopping 0.02..0.4 short of it (X itself was eroded): their
  // caps would overlap. They touch each other's struts, so they share one hull.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> gap(0.02, 0.4);
  for (int trial = 0; trial < 5; ++trial) {
    Lines ls;
    for (V3 d0 : kDirs110) {
      const V3 d = normalized(d0);
      ls.push_back({d * gap(rng), d * 12});
      if (trial % 2) ls.push_back({d * -gap(rng), d * -12});
    }
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 0.75, .sides = 8}, &st);
    CAPTURE(trial);
    checkSolid(m, 1, true, &ls, 0.75);
    CHECK(st.pieces == 1);
    CHECK(st.joinedEnds == ls.size());
    CHECK(st.clashes == 0);
  }
  // Ends that only pass near a strut far from its nodes are left (and counted).
  const Lines tee = {{{-20, 0, 0}, {20, 0, 0}}, {{0, 1, 0}, {0, 15, 0}}};
  SolidifyStats st;
  const Mesh m = solidify(tee, {.radius = 0.75, .sides = 8}, &st);
  CHECK(st.clashes == 1);
  CHECK(analyze(m).components == 2);
}

TEST_CASE("solidify: a junction on the flush plane with a short stub stays on its side") {
  // A node on z = 0 with four struts going down at 45 degrees, one of them a 0.1 stub (eroded),
  // and a dangling end 0.05 below the plane.
  const Plane pl{{0, 0, 0}, {0, 0, 1}};
  const double s = std::sqrt(0.5);
  Lines ls = {{{0, 0, 0}, {-10 * s, 0, -10 * s}},
              {{0, 0, 0}, {0, 10 * s, -10 * s}},
              {{0, 0, 0}, {0, -10 * s, -10 * s}},
              {{0, 0, 0}, {0.1 * s, 0, -0.1 * s}},
              {{0, -10 * s, -10 * s}, {-10 * s + 0.05, -10 * s, -0.05}}};
  SolidifyStats st;
  const Mesh m = solidify(ls, {.radius = 0.75, .sides = 8, .flushPlane = &pl}, &st);
  checkSolid(m, 1, true, &ls, 0.75);
  CHECK(m.bbox().max.z <= 1e-9);
  CHECK(st.flushNodes >= 1);
  CHECK(st.fallbackNodes == 0);
}

TEST_CASE("solidify: a frame carved and eroded around a sphere, split, loose pieces removed") {
  // The frame pipeline in small: lattice lines, carve, erode (radius + clearance), split,
  // keepConnected, solidify each half flush on the plane.
  const double r = 0.75;
  const Mesh ball = sphereBall();
  Scene scene(ball);
  const Plane pl = kSphereFramePlane;
  auto [below, above] = split(sphereFrame(scene, r), pl);
  Box box;
  box.add({-15, -15, -15});
  box.add({15, 15, 15});
  for (const Lines* half : {&below, &above}) {
    const Lines kept = keepConnected(*half, box, 0);
    SolidifyStats st;
    const Mesh m = solidify(kept, {.radius = r, .sides = 6, .flushPlane = &pl}, &st);
    checkSolid(m, 1, true, &kept, r);
    CHECK(st.pieces == 1);
    CHECK(st.fallbackNodes == 0);
    CHECK(st.clashes == 0);
    if (half == &below)
      CHECK(m.bbox().max.z <= 1.3 + 1e-9);
    else
      CHECK(m.bbox().min.z >= 1.3 - 1e-9);
    // the solid keeps the prisms' clearance from the artefact
    double clear = INFINITY;
    for (const V3& p : m.V) clear = std::min(clear, scene.distance(p));
    CHECK(clear >= 1 - 1e-6);
    MESSAGE("carved half: struts ", st.struts, ", joined ends ", st.joinedEnds, ", merged nodes ", st.mergedNodes,
            ", flush ends ", st.flushEnds, ", triangles ", m.F.size());
  }
}

TEST_CASE("solidify: high valence with random directions and shallow angles stays closed") {
  std::mt19937 rng(9);
  std::normal_distribution<double> gn;
  for (int trial = 0; trial < 10; ++trial) {
    Lines ls;
    const int k = 6 + trial * 3;
    for (int i = 0; i < k; ++i) {
      V3 d{gn(rng), gn(rng), gn(rng)};
      ls.push_back({{0, 0, 0}, normalized(d) * (trial % 2 ? 8.0 : 40.0)});
    }
    SolidifyStats st;
    const Mesh m = solidify(ls, {.radius = 1, .sides = 6}, &st);
    CAPTURE(trial);
    checkSolid(m, 1, true, &ls, 1);
    CHECK(st.fallbackNodes == 0);
  }
}

TEST_CASE("solidify: bad parameters are refused") {
  const Lines ls = {{{0, 0, 0}, {1, 0, 0}}};
  CHECK_THROWS_AS(solidify(ls, {.radius = 1, .sides = 2}), GeomError);
  CHECK_THROWS_AS(solidify(ls, {.radius = 0, .sides = 8}), GeomError);
  CHECK(solidify({}, {.radius = 1, .sides = 8}).F.empty());
  const Lines junk = {{{0, 0, 0}, {0, 0, 0}}, {{NAN, 0, 0}, {1, 1, 1}}};
  CHECK(solidify(junk, {.radius = 1, .sides = 8}).F.empty());
}

// ---------------------------------------------------------------------------- keepConnected

TEST_CASE("solidify: keepConnected drops exactly the floating piece") {
  Lines ls = octetLines(2, 10);
  const size_t n0 = ls.size();
  // A loose triangle in the middle of a cell, touching no lattice line.
  ls.push_back({{4, 6, 1.2}, {6, 6, 1.2}});
  ls.push_back({{6, 6, 1.2}, {5, 7, 1.2}});
  ls.push_back({{5, 7, 1.2}, {4, 6, 1.2}});
  Box box;
  box.add({0, 0, 0});
  box.add({20, 20, 20});
  size_t pieces = 0, struts = 0;
  const Lines kept = keepConnected(ls, box, 0, &pieces, &struts);
  CHECK(pieces == 1);
  CHECK(struts == 3);
  CHECK(kept.size() == n0);
  std::vector<uint32_t> pieceOf;
  const auto info = framePieces(ls, box, 0, &pieceOf);
  CHECK(info.size() == 2);
}
