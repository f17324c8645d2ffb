// test_meshclip.cpp: unit tests of clipBelow (a closed mesh cut by a plane and capped) and
// pastPlane, checked through invariants: closed, manifold, one shell per piece, both sides'
// volumes adding up to the whole, every vertex on its side (the caps' polygon fill is tested in
// test_polyfill.cpp).
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "lattice.h"
#include "mesh_check.h"
#include "meshclip.h"
#include "solidify.h"
#include "test_meshes.h"

using namespace gk;

namespace {

// The largest h = (p - point).n / |n| over the vertices (how far the mesh reaches past the plane).
double reach(const Mesh& m, const Plane& pl) {
  double r = -INFINITY;
  for (auto& p : m.V) r = std::max(r, dot(p - pl.point, pl.normal) / norm(pl.normal));
  return r;
}

// Checks the two sides of m cut by pl: each closed, oriented, manifold, on its side, and their
// volumes adding up to m's; returns the volumes below and above.
std::pair<double, double> checkBothSides(const Mesh& m, const Plane& pl, double relTol = 1e-9) {
  ClipStats sb, sa;
  const Mesh below = clipBelow(m, pl, 0, &sb);
  const Mesh above = clipBelow(m, Plane{pl.point, -pl.normal}, 0, &sa);
  const double whole = signedVolume(m);
  double vols[2] = {0, 0};
  int k = 0;
  for (const Mesh* h : {&below, &above}) {
    const MeshStats st = analyze(*h);
    CHECK(st.boundary_edges == 0);
    CHECK(st.nonmanifold_edges == 0);
    CHECK(st.nonmanifold_vertices == 0);
    CHECK(st.oriented);
    vols[k++] = st.volume;
  }
  CHECK(sb.capForced == 0);
  CHECK(sa.capForced == 0);
  CHECK(sb.openEdges + sa.openEdges == 0);
  if (!below.V.empty()) CHECK(reach(below, pl) <= 1e-12 * (1 + norm(pl.point)));
  if (!above.V.empty()) CHECK(reach(above, Plane{pl.point, -pl.normal}) <= 1e-12 * (1 + norm(pl.point)));
  CHECK(std::fabs(vols[0] + vols[1] - whole) <= relTol * std::fabs(whole));
  // pastPlane measures, on the whole mesh, what the clip removed
  CHECK(std::fabs(pastPlane(m, pl).volume - vols[1]) <= relTol * std::fabs(whole));
  return {vols[0], vols[1]};
}

// An L-shaped prism: the polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) in x-z, extruded over y in
// [0,1]. Its right half's top face lies in the plane z = 1, with two vertices on it.
Mesh lShape() {
  const double P[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  Mesh m;
  for (int y = 0; y < 2; ++y)
    for (auto& p : P) m.V.push_back({p[0], double(y), p[1]});
  // wound inward here (counter-clockwise in (x, z) faces -y); flipped below by the volume's sign
  const uint32_t fan[4][3] = {{3, 4, 5}, {3, 5, 0}, {3, 0, 1}, {3, 1, 2}};
  for (auto& t : fan) {
    m.F.push_back({t[0], t[2], t[1]});              // y = 0 face, outward -y
    m.F.push_back({t[0] + 6, t[1] + 6, t[2] + 6});  // y = 1 face, outward +y
  }
  for (uint32_t i = 0; i < 6; ++i) {
    const uint32_t j = (i + 1) % 6;
    m.F.push_back({i, j, j + 6});
    m.F.push_back({i, j + 6, i + 6});
  }
  if (signedVolume(m) < 0)
    for (auto& f : m.F) std::swap(f[1], f[2]);
  return m;
}

}  // namespace

TEST_CASE("meshclip: a cube cut through its middle, and at faces and corners") {
  const Mesh c = testmesh::cube({0, 0, 0}, {1, 1, 1});
  auto [lo, hi] = checkBothSides(c, Plane{{0, 0, 0.5}, {0, 0, 1}});
  CHECK(lo == doctest::Approx(0.5));
  CHECK(hi == doctest::Approx(0.5));
  // tilted through two opposite edges: two prisms of half the cube
  auto [a, b] = checkBothSides(c, Plane{{0.5, 0.5, 0.5}, {1, 0, 1}});
  CHECK(a == doctest::Approx(0.5));
  // through three corners: a corner tetrahedron of 1/6
  auto [t0, t1] = checkBothSides(c, Plane{{1, 0, 0}, {1, 1, 1}});
  CHECK(t0 == doctest::Approx(1.0 / 6));
  // the whole mesh on one side: unchanged, or empty
  ClipStats st;
  const Mesh same = clipBelow(c, Plane{{0, 0, 1}, {0, 0, 1}}, 0, &st);
  CHECK(st.unchanged);
  CHECK(same.F.size() == c.F.size());
  const Mesh none = clipBelow(c, Plane{{0, 0, 0}, {0, 0, 1}}, 0, &st);
  CHECK(none.F.empty());
  CHECK(none.V.empty());
  CHECK(st.dropped == c.F.size());
}

TEST_CASE("meshclip: faces lying in the plane and vertices exactly on it") {
  const Mesh l = lShape();
  REQUIRE(signedVolume(l) == doctest::Approx(3));
  auto [lo, hi] = checkBothSides(l, Plane{{0, 0, 1}, {0, 0, 1}});
  CHECK(lo == doctest::Approx(2));
  CHECK(hi == doctest::Approx(1));
  // the faces in the plane are dropped and capped anew; the sides' vertices on it are reused
  ClipStats st;
  const Mesh below = clipBelow(l, Plane{{0, 0, 1}, {0, 0, 1}}, 0, &st);
  CHECK(st.dropped >= 2);
  CHECK(st.capLoops == 1);
  // vertices within the tolerance are moved onto the plane, the rest stays
  Mesh nudged = l;
  for (auto& p : nudged.V)
    if (p.z == 1) p.z += 1e-12;
  const Mesh nb = clipBelow(nudged, Plane{{0, 0, 1}, {0, 0, 1}}, 1e-9, &st);
  CHECK(st.snapped == 4);
  CHECK(analyze(nb).closed());
  CHECK(reach(nb, Plane{{0, 0, 1}, {0, 0, 1}}) == 0);
  CHECK(signedVolume(nb) == doctest::Approx(2));
}

TEST_CASE("meshclip: spheres at random planes, and two overlapping shells each stay closed") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Mesh s = testmesh::icosphere(10, 4, {1, 2, 3});
  for (int k = 0; k < 12; ++k) {
    const V3 n{u(rng), u(rng), u(rng)};
    const V3 p = V3{1, 2, 3} + V3{u(rng), u(rng), u(rng)} * 8;
    checkBothSides(s, Plane{p, n});
  }
  // two cubes overlapping, as prisms do: the clip must not merge their caps
  const Mesh two = testmesh::concat(testmesh::cube({0, 0, 0}, {2, 1, 1}), testmesh::cube({1, 0.5, 0}, {3, 2, 1}));
  ClipStats st;
  const Mesh cut = clipBelow(two, Plane{{0, 0, 0.5}, {0, 0, 1}}, 0, &st);
  const MeshStats ms = analyze(cut);
  CHECK(ms.closed());
  CHECK(ms.components == 2);
  CHECK(ms.volume == doctest::Approx(0.5 * signedVolume(two)));
}

namespace {
// n x n square cells of struts in z = 0, solidified
Mesh strutGrid(int n) {
  Lines segs;
  for (int i = 0; i <= n; ++i) {
    segs.push_back({{0, 10.0 * i, 0}, {10.0 * n, 10.0 * i, 0}});
    segs.push_back({{10.0 * i, 0, 0}, {10.0 * i, 10.0 * n, 0}});
  }
  SolidifyOptions opt;
  opt.radius = 1;
  opt.sides = 8;
  return solidify(segs, opt);
}
}  // namespace

TEST_CASE("meshclip: a strut grid lying in the plane gives a cap with many holes, fast") {
  // cut along the struts' axes: one outer loop and n^2 holes
  const int n = 30;
  const Mesh grid = strutGrid(n);
  REQUIRE(analyze(grid).closed());
  const auto t0 = std::chrono::steady_clock::now();
  ClipStats st;
  const Mesh below = clipBelow(grid, Plane{{0, 0, 0}, {0, 0, 1}}, 0, &st);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  CHECK(st.capHoles == size_t(n * n));
  CHECK(st.capForced == 0);
  const MeshStats bs = analyze(below);
  CHECK(bs.closed());
  CHECK(bs.manifold());
  CHECK(bs.components == 1);
  checkBothSides(grid, Plane{{0, 0, 0}, {0, 0, 1}});
  checkBothSides(grid, Plane{{0, 0, 0.3}, {0, 0, 1}});
  MESSAGE("cap of " << st.capHoles << " holes, " << st.capTriangles << " triangles: " << ms << " ms");
  CHECK(ms < 5000);
  // the fill's work per cap triangle as the holes grow fourfold: a search over the whole ring
  // for each hole or ear (quadratic) would multiply it by ~4; the grid keeps it under 3 (it
  // grows ~1.5 times: ear clipping leaves some long diagonals)
  ClipStats small;
  clipBelow(strutGrid(n / 2), Plane{{0, 0, 0}, {0, 0, 1}}, 0, &small);
  const double per = double(st.capTests) / double(st.capTriangles),
               perSmall = double(small.capTests) / double(small.capTriangles);
  MESSAGE("fill tests per cap triangle: " << perSmall << " at " << small.capHoles << " holes, " << per << " at "
                                          << st.capHoles);
  CHECK(per < 3 * perSmall);
  CHECK(per < 200);
}

TEST_CASE("meshclip: octet struts cut at a node layer, solidified and as prisms") {
  // every octet direction through a 3 x 3 x 2 block of cells, cut at the node layer z = 10
  const V3 dirs[6] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
  Lines segs;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j)
      for (int k = 0; k <= 4; ++k) {
        if ((i + j + k) % 2) continue;
        const V3 a{5.0 * i, 5.0 * j, 5.0 * k};
        for (auto d : dirs) {
          const V3 b = a + d * 5;
          if (b.x < 0 || b.y < 0 || b.z < 0 || b.x > 30 || b.y > 30 || b.z > 20) continue;
          segs.push_back({a, b});
        }
      }
  SolidifyOptions opt;
  opt.radius = 0.75;
  const Mesh solid = solidify(segs, opt);
  REQUIRE(analyze(solid).closed());
  for (double z : {10.0, 10.4, 12.5}) checkBothSides(solid, Plane{{0, 0, z}, {0, 0, 1}});
  checkBothSides(solid, Plane{{15, 15, 10}, {0.2, 0.1, 1}});
  const Mesh prisms = prism(segs, 0.75, 8);
  ClipStats st;
  const Mesh pb = clipBelow(prisms, Plane{{0, 0, 10}, {0, 0, 1}}, 0, &st);
  const MeshStats ps = analyze(pb);
  CHECK(ps.closed());
  CHECK(ps.nonmanifold_vertices == 0);
  CHECK(st.capForced == 0);
}

TEST_CASE("meshclip: with keep, an across strut runs through the plane uncut and the rest is capped") {
  // a square of struts 2 mm above the plane z = 0, the half kept above it (normal -z); from one
  // corner a strut down to z = -8 (kept: an across feeler), from another one to z = -3 (cut)
  const Lines segs{{{0, 0, 2}, {20, 0, 2}},   {{0, 0, 2}, {0, 20, 2}}, {{20, 0, 2}, {20, 20, 2}},
                   {{0, 20, 2}, {20, 20, 2}}, {{0, 0, 2}, {0, 0, -8}}, {{20, 20, 2}, {20, 20, -3}}};
  SolidifyOptions opt;
  opt.radius = 0.75;
  const Mesh solid = solidify(segs, opt);
  REQUIRE(analyze(solid).closed());
  const Plane pl{{0, 0, 0}, {0, 0, -1}};
  const Lines keep{{{0, 0, 2}, {0, 0, -8}, 0.75, 0.75}};
  ClipStats sk, s0;
  const Mesh kept = clipBelow(solid, pl, 0, &sk, &keep);
  const Mesh plain = clipBelow(solid, pl, 0, &s0);
  for (const Mesh* m : {&kept, &plain}) {
    const MeshStats st = analyze(*m);
    CHECK(st.closed());
    CHECK(st.manifold());
    CHECK(st.oriented);
    CHECK(st.components == 1);
  }
  CHECK_FALSE(sk.keepFailed);
  CHECK(sk.keptPast > 0);
  CHECK(sk.capLoops == s0.capLoops - 1);  // the kept strut needs no cap, the other one does
  // the control: without keep nothing lies past the plane; with it, the kept strut (down to
  // -8, its end capped flat) and only it, within its radius of its axis
  CHECK(reach(plain, pl) <= 1e-12);
  CHECK(reach(kept, pl) > 8 - 1e-9);
  size_t stray = 0;
  for (const V3& v : kept.V) stray += v.z < 0 && segmentDistance(v, keep[0]) > 0.75 + 1e-9;
  CHECK(stray == 0);
  // the volume kept past the plane: the strut's 8 mm, an octagon of circumradius r
  const double extra = analyze(kept).volume - analyze(plain).volume, octagon = 2 * std::sqrt(2.0) * 0.75 * 0.75;
  CHECK(extra > 8 * octagon * 0.99);
  CHECK(extra < 8 * octagon * 1.01);
  // a zone that holds a corner of the other strut's end but not its neighbours: the surface leaves
  // it past the plane, so nothing is kept and the mesh is cut as without keep
  const Lines partial{{{20.75, 20, -3}, {20.75, 20, -3.01}, 0.1, 0.1}};
  ClipStats sp;
  const Mesh cut = clipBelow(solid, pl, 0, &sp, &partial);
  CHECK(sp.keepFailed);
  CHECK(cut.F.size() == plain.F.size());
  CHECK(analyze(cut).volume == doctest::Approx(analyze(plain).volume));
}
