// test_fit.cpp: unit tests of ops/kernel/fit.h: capped holes, shadows and demoulding, the ray
// test for removability, support and parting-plane candidates. Checked by invariants: closed
// meshes and volumes, the demoulding guarantee against sampled surface points, lengths.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "fit.h"
#include "lattice.h"
#include "scene.h"
#include "mesh_check.h"
#include "test_meshes.h"

using namespace gk;

namespace {

// Points spread over the mesh's triangles (vertices, edge midpoints, centroids, random points).
std::vector<V3> surfaceSamples(const Mesh& m, int perTriangle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<V3> out;
  for (const auto& f : m.F) {
    V3 a = m.V[f[0]], b = m.V[f[1]], c = m.V[f[2]];
    out.push_back(a);
    out.push_back((a + b) * 0.5);
    out.push_back((a + b + c) / 3.0);
    for (int k = 0; k < perTriangle; k++) {
      double s = u(rng), t = u(rng);
      if (s + t > 1) { s = 1 - s; t = 1 - t; }
      out.push_back(a + (b - a) * s + (c - a) * t);
    }
  }
  return out;
}

// The demoulding guarantee for point p: no surface sample a within d of the half-line from p
// along dir (cylinder of radius d around it, reaching d behind p).
bool clearAlong(V3 p, V3 dir, double d, const std::vector<V3>& surface) {
  V3 w = normalized(dir);
  for (V3 a : surface) {
    V3 r = a - p;
    double along = dot(r, w);
    double across = norm(r - w * along);
    if (across < d && along > -d) return false;
  }
  return true;
}

Lines grid(V3 lo, V3 hi, double step) {
  // Lines along x, y and z through a regular grid of points.
  Lines l;
  for (double a = lo.x; a <= hi.x + 1e-9; a += step)
    for (double b = lo.y; b <= hi.y + 1e-9; b += step) l.push_back({{a, b, lo.z}, {a, b, hi.z}});
  for (double a = lo.x; a <= hi.x + 1e-9; a += step)
    for (double c = lo.z; c <= hi.z + 1e-9; c += step) l.push_back({{a, lo.y, c}, {a, hi.y, c}});
  for (double b = lo.y; b <= hi.y + 1e-9; b += step)
    for (double c = lo.z; c <= hi.z + 1e-9; c += step) l.push_back({{lo.x, b, c}, {hi.x, b, c}});
  return l;
}

double length(const Lines& l) {
  double s = 0;
  for (const Seg& g : l) s += norm(g.b - g.a);
  return s;
}

}  // namespace

TEST_CASE("capHoles closes an open box and an open sphere, and leaves a closed mesh alone") {
  Mesh box = testmesh::cube({0, 0, 0}, {10, 10, 10});
  HoleInfo none;
  Mesh same = capHoles(box, &none);
  CHECK(none.loops == 0);
  CHECK(same.F.size() == box.F.size());
  Mesh untouched;
  CHECK_FALSE(capHolesInto(box, untouched));  // closed: nothing capped, nothing copied
  CHECK(untouched.F.empty());

  Mesh open = box;
  open.F.erase(open.F.begin() + 2, open.F.begin() + 4);  // the top face (z = 10)
  MeshStats before = analyze(open);
  REQUIRE(before.boundary_edges == 4);
  HoleInfo hi;
  Mesh capped;
  CHECK(capHolesInto(open, capped, &hi));
  MeshStats after = analyze(capped);
  CHECK(hi.loops == 1);
  CHECK(after.closed());
  CHECK(after.oriented);
  CHECK(after.volume == doctest::Approx(1000).epsilon(1e-9));
  CHECK(hi.capArea == doctest::Approx(100).epsilon(1e-9));
  CHECK(hi.capFlatness < 1e-9);
  CHECK_FALSE(hi.ambiguous());

  // A sphere with a round hole at the top: one loop, closed after capping, volume a little
  // under the full sphere's.
  Mesh sph = testmesh::uvSphere(10, 24, 48, {0, 0, 0}, 0.8);
  REQUIRE(analyze(sph).boundary_edges > 0);
  Mesh sc = capHoles(sph, &hi);
  MeshStats s = analyze(sc);
  CHECK(hi.loops == 1);
  CHECK(s.closed());
  CHECK(s.oriented);
  double full = 4.0 / 3 * M_PI * 1000;
  CHECK(s.volume > 0.9 * full);
  CHECK(s.volume < full);
}

TEST_CASE("capHoles splits loops that touch at a vertex and calls a wide mouth ambiguous") {
  // Two open boxes sharing one corner vertex of their openings: the boundary walk passes that
  // vertex twice and must cap two square loops, not one figure-eight.
  Mesh a = testmesh::cube({0, 0, 0}, {1, 1, 1});
  a.F.erase(a.F.begin() + 2, a.F.begin() + 4);  // top of a open (z = 1, corner (1,1,1) is vertex 7)
  Mesh b = testmesh::cube({1, 1, 1}, {2, 2, 2});
  b.F.erase(b.F.begin(), b.F.begin() + 2);      // bottom of b open (z = 1, corner (1,1,1) is vertex 0)
  Mesh both = testmesh::concat(a, b);
  // weld b's vertex 0 onto a's vertex 7
  for (auto& f : both.F)
    for (auto& i : f)
      if (i == 8) i = 7;
  HoleInfo hi;
  Mesh c = capHoles(both, &hi);
  CHECK(hi.loops == 2);
  CHECK(hi.capArea == doctest::Approx(2).epsilon(1e-9));
  CHECK(analyze(c).boundary_edges == 0);

  // A box open on five sides is mostly hole: capping it decides what "inside" is.
  Mesh plate = testmesh::cube({0, 0, 0}, {10, 10, 10});
  plate.F.resize(2);  // the bottom face only
  Mesh pc = capHoles(plate, &hi);
  CHECK(hi.loops == 1);
  CHECK(hi.ambiguous());
  CHECK(pc.F.size() > plate.F.size());
}

TEST_CASE("demould keeps exactly what the moving artefact cannot touch") {
  Mesh art = testmesh::icosphere(5, 3, {0, 0, 0});
  std::vector<V3> surf = surfaceSamples(art, 2);
  const double d = 1.75;
  Lines l = grid({-12, -12, -12}, {12, 12, 12}, 2);
  // Keep only what is at least d from the sphere (as erode would), roughly: drop lines through it.
  for (V3 dir : {V3{0, 0, -1}, V3{0, 0, 1}, normalized(V3{1, 0.3, -0.5})}) {
    DemouldStats st;
    Lines kept = demould(l, art, dir, d, &st);
    CHECK(st.segments == l.size());
    CHECK(st.trimmed > 0);
    CHECK(st.lengthRemoved == doctest::Approx(length(l) - length(kept)).epsilon(1e-9));
    // The guarantee, on points spread along every kept piece.
    size_t bad = 0, pts = 0;
    for (const Seg& g : kept)
      for (int k = 0; k <= 8; k++, pts++)
        if (!clearAlong(g.a + (g.b - g.a) * (k / 8.0), dir, d, surf)) bad++;
    CHECK(pts > 1000);
    CHECK(bad == 0);
    // Not much more is taken than needed: points clear by a margin of 1 mm are all kept.
    Shadow sh(art, dir, d);
    size_t lostClear = 0, clear = 0;
    for (const Seg& g : l)
      for (int k = 0; k <= 16; k++) {
        V3 p = g.a + (g.b - g.a) * (k / 16.0);
        if (clearAlong(p, dir, d + 1.0, surf)) {
          clear++;
          if (sh.blocked(p)) lostClear++;
        }
      }
    CHECK(clear > 1000);
    CHECK(lostClear == 0);
  }
  // A shadow made as the opposite of another blocks exactly as one made on its own.
  {
    Shadow down2, up(art, {0, 0, 1}, d, 0, &down2), down(art, {0, 0, -1}, d);
    size_t same = 0, total = 0, blockedAny = 0;
    for (const Seg& g : l)
      for (int k = 0; k <= 16; k++, total++) {
        V3 p = g.a + (g.b - g.a) * (k / 16.0);
        bool a = down.blocked(p), b = down2.blocked(p);
        same += a == b;
        blockedAny += a;
      }
    CHECK(blockedAny > 100);
    // the grids differ (frames of u, v), so a point near a boundary may differ; nearly all agree
    CHECK(same > 0.98 * total);
    // and keeps the guarantee
    size_t bad = 0;
    for (const Seg& g : demould(l, down2))
      for (int k = 0; k <= 8; k++)
        if (!clearAlong(g.a + (g.b - g.a) * (k / 8.0), {0, 0, -1}, d, surf)) bad++;
    CHECK(bad == 0);
  }
  // For the base (dir = -z) the struts under the sphere stay, and those over it go.
  Lines under = {{{0, 0, -9}, {0, 0, -7}}}, over = {{{0, 0, 7}, {0, 0, 9}}};
  CHECK(demould(under, art, {0, 0, -1}, d).size() == 1);
  CHECK(demould(over, art, {0, 0, -1}, d).empty());
  CHECK(demould(under, art, {0, 0, 1}, d).empty());
  CHECK(demould(over, art, {0, 0, 1}, d).size() == 1);
}

TEST_CASE("blockedVertices sees a part in the way and not one beside it") {
  Mesh art = testmesh::icosphere(5, 2);
  Mesh above = testmesh::cube({-20, -20, 8}, {20, 20, 10});
  Mesh beside = testmesh::cube({8, 0, -20}, {10, 20, 20});
  CHECK(blockedVertices(above, art, {0, 0, 1}) == art.V.size());
  CHECK(blockedVertices(above, art, {0, 0, -1}) == 0);
  CHECK(blockedVertices(beside, art, {0, 0, 1}) == 0);
  size_t some = blockedVertices(beside, art, {1, 0, 0});
  CHECK(some > 0);
  CHECK(some < art.V.size());
  // A chip a hair above the lowest vertex, under nothing else: only vertices that low are
  // blocked, so the shortcuts on the lowest vertex must not skip it.
  V3 low = art.V[0];
  for (const V3& v : art.V) if (v.z < low.z) low = v;
  Mesh chip = testmesh::cube(low + V3{-0.05, -0.05, 1e-3}, low + V3{0.05, 0.05, 2e-3});
  CHECK(blockedVertices(chip, art, {0, 0, 1}) >= 1);
  CHECK(blockedVertices(chip, art, {0, 0, 1}) < 4);
}

// Pulls art along `dirs` random directions and checks blockedVertices against Embree's
// occlusion of each vertex's ray; counts the directions where some (nonzero) and where some but
// not all (partial) vertices were blocked, so a caller can make sure the check could fail.
namespace {
struct RayAgreement { int nonzero = 0, partial = 0; };
RayAgreement checkAgainstRays(const Mesh& part, const Mesh& art, int dirs, std::mt19937& rng) {
  Scene ps(part);
  std::normal_distribution<double> g;
  RayAgreement r;
  for (int k = 0; k < dirs; k++) {
    V3 dir = normalized(V3{g(rng), g(rng), g(rng)});
    size_t expect = 0;
    for (const V3& v : art.V) expect += ps.occluded(v, dir);
    CHECK(blockedVertices(part, art, dir) == expect);
    r.nonzero += expect > 0;
    r.partial += expect > 0 && expect < art.V.size();
  }
  return r;
}
}  // namespace

TEST_CASE("blockedVertices agrees with ray casting vertex by vertex") {
  // Random small spheres around a sphere, pulled along random directions: the count must be
  // the number of vertices whose ray Embree finds occluded.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-12, 12), r(0.5, 2.5);
  Mesh art = testmesh::icosphere(5, 3);
  Mesh part;
  for (int i = 0; i < 40; i++) {
    V3 c{u(rng), u(rng), u(rng)};
    if (norm(c) < 8) continue;
    part = testmesh::concat(std::move(part), testmesh::icosphere(r(rng), 2, c));
  }
  CHECK(checkAgainstRays(part, art, 12, rng).nonzero > 3);  // the directions do meet the spheres
}

TEST_CASE("blockedVertices agrees with ray casting under long thin diagonal struts") {
  // A frame's triangles are long and thin and lie across the vertex grid at every angle; only
  // the cells they cross are tested (row spans; the lowest vertex of each cell, 8x8 block and
  // of all), so check those
  // shortcuts against Embree on struts like a lattice's, vertex by vertex.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-14, 14);
  std::normal_distribution<double> g;
  Mesh art = testmesh::icosphere(6, 4);
  Lines struts;
  for (int i = 0; i < 300; i++) {
    V3 a{u(rng), u(rng), u(rng)};
    V3 b = a + normalized(V3{g(rng), g(rng), g(rng)}) * 9.0;
    if (norm(a) < 7 || norm(b) < 7) continue;
    struts.push_back(Seg{a, b});
  }
  Mesh part = prism(struts, 0.3, 8);
  CHECK(checkAgainstRays(part, art, 8, rng).partial > 3);  // some vertices blocked, some free: the test can tell
}

TEST_CASE("supportLength counts the centre line within reach") {
  Scene cube(testmesh::cube({0, 0, 0}, {10, 10, 10}));
  Lines l = {{{0, 0, 11}, {10, 0, 11}}, {{0, 0, 15}, {10, 0, 15}}};  // 1 mm and 5 mm above the top
  CHECK(supportLength(l, cube, 2) == doctest::Approx(10).epsilon(0.02));
  CHECK(supportLength(l, cube, 6) == doctest::Approx(20).epsilon(0.02));
  CHECK(supportLength(l, cube, 0.5) == 0);
}

TEST_CASE("partingCandidates puts the plane of a double cone at its waist") {
  // Two cones base to base: widest at z = 0, the middle of its extent; split anywhere else, one
  // half's struts beside the wide waist would block demoulding and go.
  Mesh m;
  const int n = 48;
  m.V.push_back({0, 0, -10});
  m.V.push_back({0, 0, 10});
  for (int k = 0; k < n; k++) m.V.push_back({8 * std::cos(2 * M_PI * k / n), 8 * std::sin(2 * M_PI * k / n), 0});
  for (int k = 0; k < n; k++) {
    uint32_t a = 2 + k, b = 2 + (k + 1) % n;
    m.F.push_back({0, b, a});
    m.F.push_back({1, a, b});
  }
  REQUIRE(analyze(m).closed());
  Scene sc(m);
  Lines l = grid({-14, -14, -14}, {14, 14, 14}, 2);
  // Only what stays d away from the surface, as after erosion: a rough stand-in, drop segments
  // that pass near it.
  const double d = 1.75;
  Lines far;
  for (const Seg& g : l) {
    bool ok = true;
    for (int k = 0; k <= 40 && ok; k++) ok = sc.distance(g.a + (g.b - g.a) * (k / 40.0)) > d;
    if (ok) far.push_back(g);
  }
  Shadow down(m, {0, 0, -1}, d), up(m, {0, 0, 1}, d);
  auto cs = partingCandidates(far, sc, 4u, d + 3, {-8, -8, -10}, {8, 8, 10},
                              [&](int, bool isUp) -> const Shadow& { return isUp ? up : down; });
  REQUIRE(cs.size() == 91);
  CHECK(cs[0].axis == 2);
  CHECK(std::fabs(cs[0].at - 0.5) <= 0.05);
  CHECK(cs[0].support > 0);
  // Far from the waist is worse.
  for (const auto& c : cs)
    if (std::fabs(c.at - 0.5) > 0.2) CHECK(c.support < cs[0].support);
}
