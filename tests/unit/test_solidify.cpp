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

using namespace gk;
using testmesh::kDirs110;
using testmesh::octetLines;
using testmesh::relDiff;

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
// outside the prisms (beyond snapping, or beyond reachTol when given: a union's cut loops lie on
// chords of its surface).
void checkSolid(const Mesh& m, size_t components, bool bruteForce = true, const Lines* ls = nullptr, double radius = 0,
                double reachTol = -1) {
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
  if (ls) CHECK(reachPastPrisms(m, *ls, radius) < (reachTol >= 0 ? reachTol : 1e-6 * norm(m.bbox().size())));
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
    const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
    checkSolid(m, 1);
    CHECK(st.mergedNodes == 2);
    const UnionVolumeInfo uv = unionVolume(ls, 1, 8);
    CHECK(relDiff(signedVolume(m), uv.volume) < 0.06);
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
  const Mesh m = solidify(ls, {.radius = 1, .sides = 8}, &st);
  checkSolid(m, 1);
  CHECK(st.fallbackNodes == 0);
  const UnionVolumeInfo uv = unionVolume(ls, 1, 8);
  CHECK(relDiff(signedVolume(m), uv.volume) < 0.08);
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

// The frame pipeline in small, shared by the tests below: a 3-cell octet lattice of 10 mm cells
// around sphereBall(), carved and eroded for struts of radius r and 1 mm clearance, to be split
// on kSphereFramePlane.
const Plane kSphereFramePlane{{0, 0, 1.3}, {0, 0, 1}};
static Mesh sphereBall() { return testmesh::icosphere(9, 3); }
static Lines sphereFrame(const Scene& scene, double r) {
  return erode(carve(translate(octetLines(3, 10), {-15, -15, -15}), scene), scene, r + 1);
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
    // Where the node's rings would lie past the ends, the node and the ends are one union.
    checkSolid(m, 1, true, &ls, 1, st.unionClusters ? 0.02 : -1);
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
