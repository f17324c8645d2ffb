// test_solidify.cpp: unit tests of solidify (node hulls, sleeves, caps, flush cuts), its exact
// hull and node finding, and keepConnected; checked through invariants and volumes.
#include <doctest/doctest.h>

#include "solidify_test_util.h"

using namespace soltest;
using testmesh::kDirs110;
using testmesh::relDiff;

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
    const Mesh m = solidify(ls, {.radius = 1, .sides = sides, .joints = SolidifyJoints::exact}, &st);
    CAPTURE(sides);
    checkSolid(m, 1, sides <= 16, &ls, 1);
    CHECK(st.nodes == 1);
    CHECK(st.ends == 12);
    CHECK(st.fallbackNodes == 0);
    CHECK(st.mergedNodes == 0);
    const UnionVolumeInfo uv = unionVolume(ls, 1, sides);
    CHECK(relDiff(signedVolume(m), uv.volume) < 0.002);  // the exact union
    // The node hull fills between the struts.
    const Mesh hm = solidify(ls, {.radius = 1, .sides = sides, .joints = SolidifyJoints::hull});
    CHECK(signedVolume(hm) > uv.volume);
    CHECK(relDiff(signedVolume(hm), uv.volume) < (sides == 3 ? 0.04 : 0.03));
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
    CHECK(solidifyNearUnion(ls, 0.06).mergedNodes == 2);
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
  CHECK(solidifyNearUnion(ls, 0.08).fallbackNodes == 0);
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
  // An end whose capsule meets a strut far from its nodes (its flat end stops 0.25 short of
  // the strut's side): the exact joints take both into one union about the contact, which
  // finds them apart (two shells, no overlap); the node hulls leave them (and count the clash).
  const Lines tee = {{{-20, 0, 0}, {20, 0, 0}}, {{0, 1, 0}, {0, 15, 0}}};
  SolidifyStats st;
  const Mesh m = solidify(tee, {.radius = 0.75, .sides = 8, .joints = SolidifyJoints::exact}, &st);
  checkSolid(m, 2, true, &tee, 0.75);
  CHECK(st.clashes == 0);
  CHECK(st.jointUnions == 1);
  const Lines touching = {{{-20, 0, 0}, {20, 0, 0}}, {{0, 0.5, 0}, {0, 15, 0}}};
  const Mesh mt = solidify(touching, {.radius = 0.75, .sides = 8, .joints = SolidifyJoints::exact}, &st);
  checkSolid(mt, 1, true, &touching, 0.75);
  CHECK(st.joinedEnds == 2);  // both dangling ends of the union: the tee's and the x strut's nearer
  const Mesh mh = solidify(tee, {.radius = 0.75, .sides = 8, .joints = SolidifyJoints::hull}, &st);
  CHECK(st.clashes == 1);
  CHECK(analyze(mh).components == 2);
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
