// test_lattice.cpp: unit tests of the lattice kernels (ops/kernel/lattice.h): clip, carve,
// erode, split, prism and unionVolume, checked through invariants rather than coordinates.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include <filesystem>

#include "lattice.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "test_meshes.h"

using namespace gk;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const V3 kGeneric = normalized(V3{0.3141, -0.5927, 0.7416});

V3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    V3 v{g(rng), g(rng), g(rng)};
    if (norm(v) > 1e-3) return normalized(v);
  }
}

// Random segments of length ~2*reach through points near c.
Lines randomLines(std::mt19937& rng, int n, V3 c, double spread, double reach) {
  std::uniform_real_distribution<double> u(-1, 1);
  Lines out;
  for (int i = 0; i < n; ++i) {
    V3 p = c + V3{u(rng), u(rng), u(rng)} * spread, d = randomUnit(rng);
    out.push_back({p - d * reach, p + d * reach, 0, 0});
  }
  return out;
}

// Points strictly inside every segment, `per` of them evenly, skipping the very ends.
template <class F>
void samplePoints(const Lines& ls, int per, F f) {
  for (const Seg& s : ls)
    for (int k = 0; k < per; ++k) {
      double t = (k + 0.5) / per;
      f(s.a + (s.b - s.a) * t);
    }
}

bool insideByParity(const Scene& sc, V3 p) { return sc.hits(p, kGeneric, 0, kInf).size() % 2 == 1; }

}  // namespace

// ---------------------------------------------------------------------------- clip

TEST_CASE("lattice: clip rays keeps exactly the chord inside the box") {
  std::mt19937 rng(11);
  const V3 lo{-1, 2, 0}, hi{3, 5, 1};
  const V3 c = (lo + hi) * 0.5, hs = (hi - lo) * 0.5;
  std::vector<Ray> rays;
  double expected = 0;
  for (int i = 0; i < 300; ++i) {
    V3 d = randomUnit(rng);
    rays.push_back({c - d * 20, d * 2.5});  // through the centre, from outside
    expected += 2 * std::min({hs.x / std::fabs(d.x), hs.y / std::fabs(d.y), hs.z / std::fabs(d.z)});
  }
  rays.push_back({{10, 10, 10}, {1, 0, 0}});   // misses
  rays.push_back({c, {0, 0, 0}});              // no direction
  rays.push_back({c, {1, 0, 0}});              // starts inside: to the exit
  expected += hs.x;
  rays.push_back({{-5, 2, 0.5}, {1, 0, 0}});  // in a face plane: kept (closed box)
  expected += 4;
  Lines ls = clip(rays, hi, lo);  // corners in either order
  CHECK(ls.size() == 302);
  CHECK(totalLength(ls) == doctest::Approx(expected).epsilon(1e-12));
  Box b = bounds(ls);
  CHECK(b.min.x >= lo.x);
  CHECK(b.min.y >= lo.y);
  CHECK(b.min.z >= lo.z);
  CHECK(b.max.x <= hi.x);
  CHECK(b.max.y <= hi.y);
  CHECK(b.max.z <= hi.z);
}

TEST_CASE("lattice: clip segments keeps the inside part and interpolates radii") {
  Lines in = {{{-1, 0.5, 0.5}, {3, 0.5, 0.5}, 1, 5},  // crosses x in [0, 1]: radii 2 .. 3
              {{0.2, 0.2, 0.2}, {0.4, 0.4, 0.4}, 0, 0},  // inside
              {{2, 2, 2}, {3, 3, 3}, 0, 0},              // outside
              {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0, 0}};  // degenerate
  Lines out = clip(in, {0, 0, 0}, {1, 1, 1});
  REQUIRE(out.size() == 2);
  CHECK(norm(out[0].b - out[0].a) == doctest::Approx(1));
  CHECK(out[0].ra == doctest::Approx(2));
  CHECK(out[0].rb == doctest::Approx(3));
  CHECK(out[1].a.x == 0.2);  // untouched end points are kept bit for bit
  CHECK(out[1].b.x == 0.4);
}

// ---------------------------------------------------------------------------- carve

TEST_CASE("lattice: carve on a closed sphere leaves nothing inside") {
  const V3 c{1, 2, 3};
  const double r = 5;
  Scene sc(testmesh::icosphere(r, 4, c));
  std::mt19937 rng(5);
  Lines in = randomLines(rng, 400, c, 6, 12);
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(in, sc, mode);
    int inside = 0, total = 0;
    samplePoints(out, 50, [&](V3 p) {
      ++total;
      inside += insideByParity(sc, p);
    });
    CHECK(inside == 0);
    CHECK(total > 0);
    // The removed length is the sum of the (polyhedral) chords.
    double chords = 0;
    for (const Seg& s : in) {
      const double L = norm(s.b - s.a);
      auto h = sc.hits(s.a, s.b - s.a, -kInf, kInf);
      if (h.size() == 2) chords += std::max(0.0, std::min(h[1], L) - std::max(h[0], 0.0));
    }
    CHECK(totalLength(in) - totalLength(out) == doctest::Approx(chords).epsilon(1e-9));
    for (const Seg& s : out) CHECK(norm(s.b - s.a) > 1e-6 * sc.scale());
  }
}

TEST_CASE("lattice: carve does not depend on where a segment starts") {
  Scene sc(testmesh::icosphere(2, 3));
  // A segment ending inside the sphere: its supporting line still decides.
  Lines one = {{{-5, 0.3, 0.1}, {0.5, 0.3, 0.1}, 0, 0}};
  Lines out = carve(one, sc);
  REQUIRE(out.size() == 1);
  CHECK(out[0].b.x < -1.9);
  // Splitting a segment first gives the same pieces.
  Lines whole = {{{-5, 0.3, 0.1}, {5, 0.3, 0.1}, 0, 0}};
  Lines halves = {{{-5, 0.3, 0.1}, {0, 0.3, 0.1}, 0, 0}, {{0, 0.3, 0.1}, {5, 0.3, 0.1}, 0, 0}};
  CHECK(totalLength(carve(whole, sc)) == doctest::Approx(totalLength(carve(halves, sc))).epsilon(1e-12));
  CHECK(carve(halves, sc).size() == 2);
  // A segment wholly inside disappears; one wholly outside is untouched.
  CHECK(carve(Lines{{{-0.5, 0, 0}, {0.5, 0, 0}, 0, 0}}, sc).empty());
  Lines far = {{{-5, 4, 0}, {5, 4, 0}, 0.1, 0.2}};
  Lines kept = carve(far, sc);
  REQUIRE(kept.size() == 1);
  CHECK(kept[0].a.x == -5);
  CHECK(kept[0].rb == 0.2);
}

TEST_CASE("lattice: carve on an open (holed) sphere") {
  const double r = 3;
  // Top cap above z = 0.6 r removed: a round hole.
  Scene sc(testmesh::uvSphere(r, 32, 48, {0, 0, 0}, 0.6));
  // Horizontal lines cross the shell twice: the inside goes, in both modes.
  Lines h = {{{-10, 0.1, 0.2}, {10, 0.1, 0.2}, 0, 0}};
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(h, sc, mode);
    REQUIRE(out.size() == 2);
    CHECK(totalLength(out) == doctest::Approx(20 - 2 * r).epsilon(1e-2));  // a coarse UV sphere
  }
  // A vertical line through the hole meets the shell once: Outer keeps it whole (nothing
  // lies between a first and a last hit). Parity has no crossing where the line leaves
  // through the hole, so it classifies each whole interval by inside() at its middle.
  Lines v = {{{0.1, 0.2, -10}, {0.1, 0.2, 10}, 0, 0}};
  CHECK(sc.hits(v[0].a, v[0].b - v[0].a, -kInf, kInf).size() == 1);
  Lines outer = carve(v, sc, CarveMode::Outer);
  REQUIRE(outer.size() == 1);
  CHECK(totalLength(outer) == doctest::Approx(20));
  Lines par = carve(v, sc, CarveMode::Parity);
  CHECK(totalLength(par) <= 20);
  for (const Seg& s : par) CHECK(norm(s.b - s.a) > 0);
  // ...so a segment from the bottom to the hole's middle is carved out.
  Lines inner = carve(Lines{{{0.1, 0.2, -10}, {0.1, 0.2, 0.5}, 0, 0}}, sc, CarveMode::Parity);
  REQUIRE(inner.size() == 1);
  CHECK(totalLength(inner) == doctest::Approx(10 - r).epsilon(1e-2));
  // Random lines: the result is always part of the input, with no zero-length pieces.
  std::mt19937 rng(9);
  Lines in = randomLines(rng, 300, {0, 0, 0}, 3, 8);
  for (CarveMode mode : {CarveMode::Outer, CarveMode::Parity}) {
    Lines out = carve(in, sc, mode);
    CHECK(totalLength(out) <= totalLength(in) + 1e-9);
    for (const Seg& s : out) CHECK(norm(s.b - s.a) >= 1e-6 * sc.scale());
  }
}

TEST_CASE("lattice: carve on two disjoint spheres: Outer removes the gap, Parity keeps it") {
  const double r = 1;
  Mesh two = testmesh::concat(testmesh::icosphere(r, 4, {0, 0, 0}), testmesh::icosphere(r, 4, {4, 0, 0}));
  Scene sc(two);
  Lines line = {{{-3, 0.01, 0.02}, {7, 0.01, 0.02}, 0, 0}};
  Lines outer = carve(line, sc, CarveMode::Outer);
  REQUIRE(outer.size() == 2);
  CHECK(totalLength(outer) == doctest::Approx(10 - 6).epsilon(2e-3));
  Lines par = carve(line, sc, CarveMode::Parity);
  REQUIRE(par.size() == 3);
  CHECK(totalLength(par) == doctest::Approx(10 - 4).epsilon(2e-3));
  int inside = 0;
  samplePoints(par, 100, [&](V3 p) { inside += insideByParity(sc, p); });
  CHECK(inside == 0);
}

TEST_CASE("lattice: carve on an unwelded soup matches the welded mesh") {
  Mesh m = testmesh::icosphere(2, 3);
  Scene welded(m), soup(testmesh::soup(m));
  std::mt19937 rng(2);
  Lines in = randomLines(rng, 300, {0, 0, 0}, 2, 6);
  Lines a = carve(in, welded), b = carve(in, soup);
  CHECK(a.size() == b.size());
  CHECK(totalLength(a) == doctest::Approx(totalLength(b)).epsilon(1e-12));
}

// ---------------------------------------------------------------------------- erode

// Whether p lies on one of the pieces (within 1e-9).
static bool onSomePiece(const Lines& pieces, V3 p) {
  for (const Seg& s : pieces) {
    V3 ab = s.b - s.a;
    double t = std::clamp(dot(p - s.a, ab) / dot(ab, ab), 0.0, 1.0);
    if (norm(s.a + ab * t - p) < 1e-9) return true;
  }
  return false;
}

TEST_CASE("lattice: erode keeps every point at least d from the surface") {
  const V3 c{0, 0, 0};
  const double r = 5, d = 0.8;
  Scene sc(testmesh::icosphere(r, 4, c));
  std::mt19937 rng(21);
  Lines in = carve(randomLines(rng, 300, c, 6, 10), sc);
  Lines out = erode(in, sc, d);
  REQUIRE(!out.empty());
  const double tol = 1e-6 * sc.scale();
  double worst = kInf;
  for (const Seg& s : out) {
    double L = norm(s.b - s.a);
    int n = std::max(2, int(L / 0.02));
    for (int k = 0; k <= n; ++k) worst = std::min(worst, sc.distance(s.a + (s.b - s.a) * (double(k) / n)));
  }
  CHECK(worst >= d - tol);
  // And it is not wasteful: points of an input segment clearly farther than d (by more than
  // two resolutions) lie on one of the pieces eroded from that segment.
  int lost = 0, checked = 0;
  for (const Seg& s0 : in) {
    const Lines mine = erode(Lines{s0}, sc, d);
    samplePoints(Lines{s0}, 40, [&](V3 p) {
      if (sc.distance(p) < d * 1.01) return;
      ++checked;
      lost += !onSomePiece(mine, p);
    });
  }
  CHECK(checked > 1000);
  CHECK(lost == 0);
}

TEST_CASE("lattice: erode with own radii keeps every point d plus its radius from the surface") {
  const V3 c{0, 0, 0};
  const double r = 5, d = 0.5;
  Scene sc(testmesh::icosphere(r, 4, c));
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> rad(0.1, 2.0);
  Lines in = carve(randomLines(rng, 300, c, 6, 10), sc);
  for (Seg& s : in) s.ra = rad(rng), s.rb = rad(rng);  // tapered struts, up to 20:1
  Lines out = erode(in, sc, d, 0, true);
  REQUIRE(!out.empty());
  const double tol = 1e-6 * sc.scale();
  double worst = kInf;
  size_t tapered = 0;
  for (const Seg& s : out) {
    tapered += s.ra != s.rb;
    const int n = std::max(2, int(norm(s.b - s.a) / 0.02));
    for (int k = 0; k <= n; ++k) {
      const double f = double(k) / n;
      worst = std::min(worst, sc.distance(s.a + (s.b - s.a) * f) - (d + s.ra + (s.rb - s.ra) * f));
    }
  }
  CHECK(tapered > 100);
  CHECK(worst >= -tol);
  // Not wasteful either: a point of an input segment that clears its own distance by 2 % is kept.
  int lost = 0, checked = 0;
  for (const Seg& s0 : in) {
    const Lines mine = erode(Lines{s0}, sc, d, 0, true);
    const V3 ab0 = s0.b - s0.a;
    samplePoints(Lines{s0}, 40, [&](V3 p) {
      const double f = dot(p - s0.a, ab0) / dot(ab0, ab0);
      if (sc.distance(p) < (d + s0.ra + (s0.rb - s0.ra) * f) * 1.02) return;
      ++checked;
      lost += !onSomePiece(mine, p);
    });
  }
  CHECK(checked > 1000);
  CHECK(lost == 0);
}

TEST_CASE("lattice: tile makes a strut two cells share once, and gabriel drops a blocked diagonal") {
  Lines cube;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      cube.push_back({{0, double(a), double(b)}, {1, double(a), double(b)}});
      cube.push_back({{double(a), 0, double(b)}, {double(a), 1, double(b)}});
      cube.push_back({{double(a), double(b), 0}, {double(a), double(b), 1}});
    }
  // n^3 cells of a cube's edges: 3 n (n+1)^2 distinct struts
  for (int n : {1, 2, 3, 5}) CHECK(tile(cube, {1, 2, 3}, n, n, n, 0.1).size() == size_t(3 * n * (n + 1) * (n + 1)));
  // a jittered grid's Gabriel graph: every edge's diametral ball empty, checked by brute force
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> j(-0.25, 0.25);
  std::vector<V3> pts;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z) pts.push_back({x + j(rng), y + j(rng), z + j(rng)});
  auto edges = gabriel(pts, 2);
  CHECK(edges.size() > pts.size());
  size_t bad = 0, missed = 0;
  std::set<std::pair<uint32_t, uint32_t>> got(edges.begin(), edges.end());
  for (uint32_t a = 0; a < pts.size(); ++a)
    for (uint32_t b = a + 1; b < pts.size(); ++b) {
      const V3 m = (pts[a] + pts[b]) * 0.5;
      const double r2 = dot(pts[b] - m, pts[b] - m);
      bool empty = true;
      for (uint32_t k = 0; k < pts.size() && empty; ++k)
        if (k != a && k != b && dot(pts[k] - m, pts[k] - m) < r2 * (1 - 1e-9)) empty = false;
      const bool has = got.count({a, b}) > 0;
      bad += has && !empty;
      missed += empty && !has && norm(pts[b] - pts[a]) <= 2;
    }
  CHECK(bad == 0);
  CHECK(missed == 0);
}

TEST_CASE("lattice: erode splits a segment that grazes the artefact without crossing it") {
  const double r = 4, d = 1;
  Scene sc(testmesh::icosphere(r, 5));
  // Passes at r + d/2 from the centre: never inside, but closer than d.
  Lines graze = {{{-10, r + d / 2, 0}, {10, r + d / 2, 0}, 0.5, 0.5}};
  REQUIRE(carve(graze, sc).size() == 1);
  Lines out = erode(graze, sc, d);
  REQUIRE(out.size() == 2);
  // The gap is where |p| < r + d: half-width sqrt((r+d)^2 - (r+d/2)^2), up to the polyhedron.
  double gap = norm(out[1].a - out[0].b);
  CHECK(gap == doctest::Approx(2 * std::sqrt((r + d) * (r + d) - (r + d / 2) * (r + d / 2))).epsilon(1e-2));
  CHECK(out[0].rb == 0.5);
  for (const Seg& s : out) {
    CHECK(sc.distance(s.a) >= d - 1e-9);
    CHECK(sc.distance(s.b) >= d - 1e-9);
  }
  // One farther than d is untouched; d <= 0 changes nothing.
  Lines clear = {{{-10, r + 1.5 * d, 0}, {10, r + 1.5 * d, 0}, 0, 0}};
  CHECK(erode(clear, sc, d).size() == 1);
  CHECK(totalLength(erode(clear, sc, d)) == doctest::Approx(20));
  CHECK(erode(graze, sc, 0).size() == 1);
}

TEST_CASE("lattice: erode on a cube, with segments parallel to its faces") {
  Scene sc(testmesh::cube({0, 0, 0}, {10, 10, 10}));
  const double d = 1;
  // Runs along the top face at height 0.5 (too close all along), at 1.5 (clear), and ends
  // stuck into the face after carving.
  Lines in = {{{-5, 5, 10.5}, {15, 5, 10.5}, 0, 0},
              {{-5, 5, 11.5}, {15, 5, 11.5}, 0, 0},
              {{5, 5, 20}, {5, 5, -10}, 0, 0},
              {{-5, -5, -5}, {15, 15, 15}, 0, 0}};
  Lines out = erode(carve(in, sc), sc, d);
  double worst = kInf;
  for (const Seg& s : out)
    for (int k = 0; k <= 2000; ++k) worst = std::min(worst, sc.distance(s.a + (s.b - s.a) * (k / 2000.0)));
  CHECK(worst >= d - 1e-9);
  // First: only the parts beyond x < -sqrt(d^2 - 0.25) and x > 10 + ... survive.
  double len0 = 0, len1 = 0;
  for (const Seg& s : out) {
    if (s.a.z == 10.5 && s.b.z == 10.5) len0 += norm(s.b - s.a);
    if (s.a.z == 11.5 && s.b.z == 11.5) len1 += norm(s.b - s.a);
  }
  CHECK(len0 == doctest::Approx(10 - 2 * std::sqrt(0.75)).epsilon(1e-3));
  CHECK(len1 == doctest::Approx(20));
}

TEST_CASE("lattice: carve and erode on real (open, multi-shell, unwelded) scans") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GML_SOURCE_DIR) / ".." / "shared" / "artefacts";
  if (!fs::is_directory(dir)) {
    MESSAGE("skipped: no artefacts folder at " << dir.string());
    return;
  }
  int scans = 0;
  for (const char* name : {"stanford_bunny.obj", "greek_helmet.obj", "pig.stl", "demosthenes_lowres.obj"}) {
    if (!fs::exists(dir / name)) continue;
    CAPTURE(name);
    ++scans;
    Scene sc(loadMesh((dir / name).string()));
    const Box b = sc.bounds();
    const double size = norm(b.size()), tol = 1e-6 * sc.scale();
    std::mt19937 rng(17);
    Lines in = randomLines(rng, 100, (b.min + b.max) * 0.5, 0.3 * size, 0.8 * size);
    // Outer: when a line crosses the surface more than once, no kept piece has a crossing
    // strictly inside it. (A line that meets an open scan once keeps its crossing: nothing
    // lies between a first and a last hit. erode() then clears it from the surface.)
    Lines carved = carve(in, sc);
    int crossed = 0, multi = 0;
    for (const Seg& s0 : in) {
      if (sc.hits(s0.a, s0.b - s0.a, -kInf, kInf).size() < 2) continue;
      ++multi;
      for (const Seg& s : carve(Lines{s0}, sc)) {
        const double L = norm(s.b - s.a);
        crossed += !sc.hits(s.a, s.b - s.a, 10 * tol, L - 10 * tol).empty();
      }
    }
    CHECK(multi > 30);
    CHECK(crossed == 0);
    CHECK(totalLength(carved) < totalLength(in));
    // Erode: dense sampling finds no point closer than d.
    const double d = 0.02 * size;
    Lines eroded = erode(carved, sc, d);
    double worst = kInf;
    for (const Seg& s : eroded) {
      const int n = std::max(2, int(norm(s.b - s.a) / (0.1 * d)));
      for (int k = 0; k <= n; ++k) worst = std::min(worst, sc.distance(s.a + (s.b - s.a) * (double(k) / n)));
    }
    CHECK(worst >= d - tol);
  }
  CHECK(scans > 0);  // the folder is there: at least one of the four must be
}

// ---------------------------------------------------------------------------- split

TEST_CASE("lattice: split puts pieces on their sides and cut ends exactly on the plane") {
  std::mt19937 rng(4);
  Lines in = randomLines(rng, 500, {1, 2, 3}, 5, 4);
  for (auto& s : in) {
    s.ra = 1;
    s.rb = 2;
  }
  const Plane pl{{1.3, 2.1, 2.7}, {0.3, -1.2, 2.0}};  // not unit
  const V3 n = normalized(pl.normal);
  auto [below, above] = split(in, pl);
  const double sc = norm(bounds(in).size());
  auto sd = [&](V3 p) { return dot(p - pl.point, n); };
  int cuts = 0;
  for (const Seg& s : below) {
    CHECK(std::max(sd(s.a), sd(s.b)) <= 1e-9 * sc);
    cuts += std::fabs(sd(s.a)) < 1e-9 * sc || std::fabs(sd(s.b)) < 1e-9 * sc;
  }
  for (const Seg& s : above) CHECK(std::min(sd(s.a), sd(s.b)) >= -1e-9 * sc);
  CHECK(cuts > 50);
  CHECK(below.size() + above.size() == in.size() + size_t(cuts));
  CHECK(totalLength(below) + totalLength(above) == doctest::Approx(totalLength(in)).epsilon(1e-12));
  // Radii are interpolated: along each piece, r stays in [1, 2] and grows from a to b.
  for (const auto* side : {&below, &above})
    for (const Seg& s : *side) {
      CHECK(s.ra >= 1 - 1e-12);
      CHECK(s.rb <= 2 + 1e-12);
      CHECK(s.ra <= s.rb);
    }
  // In-plane segments go above; touching ones to their other end's side.
  Plane z0{{0, 0, 0}, {0, 0, 1}};
  auto [b2, a2] = split(Lines{{{0, 0, 0}, {1, 1, 0}, 0, 0}, {{0, 0, 0}, {0, 0, -1}, 0, 0}, {{0, 0, 0}, {0, 0, 1}, 0, 0}}, z0);
  CHECK(b2.size() == 1);
  CHECK(a2.size() == 2);
  CHECK_THROWS_AS(split(in, Plane{{0, 0, 0}, {0, 0, 0}}), GeomError);
}

// ---------------------------------------------------------------------------- prism

TEST_CASE("lattice: prism builds one closed outward prism per segment") {
  Lines in = {{{0, 0, 0}, {0, 0, 5}, 0, 0},          // along z
              {{1, 0, 0}, {4, 0, 0}, 0, 0},          // along x
              {{0, 3, 0}, {0, -2, 0}, 0.5, 0.5},     // along -y, own radius
              {{2, 2, 2}, {5, 1, 7}, 0.3, 0.6},      // tapered
              {{9, 9, 9}, {9, 9, 9}, 0, 0}};         // degenerate: skipped
  for (int n : {3, 4, 7, 16, 64}) {
    CAPTURE(n);
    Mesh m = prism(in, 0.25, n);
    CHECK(m.V.size() == 4 * size_t(2 * n));
    CHECK(m.F.size() == 4 * size_t(4 * n - 4));
    for (const V3& p : m.V) CHECK(std::isfinite(p.x + p.y + p.z));
    MeshStats st = analyze(m);
    CHECK(st.closed());
    CHECK(st.manifold());
    CHECK(st.oriented);
    CHECK(st.components == 4);
    CHECK(st.degenerate == 0);
    double expect = 0;
    for (const Seg& s : in) expect += prismVolume(s, 0.25, n);
    CHECK(st.volume == doctest::Approx(expect).epsilon(1e-9));
    // Each single prism on its own: positive volume = n-gon area x length.
    Mesh one = prism(Lines{in[1]}, 0.25, n);
    CHECK(signedVolume(one) == doctest::Approx(0.5 * n * 0.25 * 0.25 * std::sin(2 * std::numbers::pi / n) * 3).epsilon(1e-9));
  }
  CHECK_THROWS_AS(prism(in, 0.25, 2), GeomError);
  CHECK_THROWS_AS(prism(in, 0.25, 65), GeomError);
  CHECK_THROWS_AS(prism(in, 0, 6), GeomError);  // segments without a radius of their own
  CHECK(prism(Lines{}, 1, 6).F.empty());
}

// ---------------------------------------------------------------------------- unionVolume

TEST_CASE("lattice: unionVolume of overlapping prisms") {
  const double r = 0.5;
  const int n = 12;
  Seg a{{0, 0, 0}, {6, 0, 0}, 0, 0};
  const double va = prismVolume(a, r, n);
  SUBCASE("one prism") {
    auto u = unionVolume(Lines{a}, r, n);
    CHECK(u.volume == doctest::Approx(va).epsilon(0.01));
    CHECK(u.prisms == 1);
    CHECK(u.spacing == doctest::Approx(r / 8));
  }
  SUBCASE("two disjoint prisms add up") {
    Seg b{{0, 3, 0}, {0, 3, 4}, 0, 0};
    auto u = unionVolume(Lines{a, b}, r, n);
    CHECK(u.volume == doctest::Approx(va + prismVolume(b, r, n)).epsilon(0.01));
  }
  SUBCASE("two identical prisms are one") {
    auto u = unionVolume(Lines{a, a}, r, n);
    CHECK(u.volume == doctest::Approx(va).epsilon(0.01));
    CHECK(u.sumVolume == doctest::Approx(2 * va));
  }
  SUBCASE("a crossing pair is less than the sum") {
    Seg b{{3, -3, 0}, {3, 3, 0}, 0, 0};
    auto u = unionVolume(Lines{a, b}, r, n);
    const double sum = va + prismVolume(b, r, n);
    CHECK(u.volume < sum - 0.5 * r * r * r);
    CHECK(u.volume > std::max(va, prismVolume(b, r, n)));
    CHECK(u.errorEstimate < 0.02 * u.overlap);
  }
  SUBCASE("two perpendicular near-cylinders overlap by Steinmetz's 16/3 r^3") {
    const int m = 64;
    Seg x{{-3, 0, 0}, {3, 0, 0}, 0, 0}, y{{0, -3, 0}, {0, 3, 0}, 0, 0};
    auto u = unionVolume(Lines{x, y}, r, m);
    CHECK(u.overlap == doctest::Approx(16.0 / 3 * r * r * r).epsilon(0.01));
  }
  SUBCASE("own radii, tapered, and many prisms") {
    std::mt19937 rng(8);
    Lines ls = randomLines(rng, 200, {0, 0, 0}, 3, 2);
    for (auto& s : ls) {
      s.ra = 0.1;
      s.rb = 0.2;
    }
    auto u = unionVolume(ls, 1, 8);
    CHECK(u.volume <= u.sumVolume);
    CHECK(u.volume > 0.5 * u.sumVolume);
    auto fine = unionVolume(ls, 1, 8, 0.005);
    CHECK(u.volume == doctest::Approx(fine.volume).epsilon(0.01));
  }
  CHECK_THROWS_AS(unionVolume(Lines{a}, r, 2), GeomError);
  CHECK(unionVolume(Lines{}, r, 6).volume == 0);
}

// ---------------------------------------------------------------------------- helpers

TEST_CASE("lattice: bounds, length, translate and scale") {
  Lines ls = {{{0, 0, 0}, {3, 4, 0}, 1, 2}, {{-1, 2, 5}, {-1, 2, 6}, 0, 0}};
  CHECK(totalLength(ls) == doctest::Approx(6));
  Box b = bounds(ls);
  CHECK(b.min.x == -1);
  CHECK(b.max.z == 6);
  Lines t = translate(ls, {1, 1, 1});
  CHECK(bounds(t).min.x == 0);
  CHECK(totalLength(t) == doctest::Approx(6));
  Lines s = scale(ls, 2.0);
  CHECK(totalLength(s) == doctest::Approx(12));
  CHECK(s[0].rb == 4);
  Lines s2 = scale(ls, 10.0, {-1, 2, 5});
  CHECK(s2[1].a.x == -1);
  Lines s3 = scale(ls, V3{2, 2, 2});
  CHECK(totalLength(s3) == doctest::Approx(12));
  CHECK(s3[0].ra == doctest::Approx(2));
  CHECK(bounds(Lines{}).empty());
}

TEST_CASE("lattice: minSurfaceDistance is the smallest sampled distance, on any thread count") {
  const Mesh ball = testmesh::icosphere(10, 3);
  Scene scene(ball);
  // A frame of prisms around the ball: some close, most far.
  Lines ls;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const V3 d = normalized(V3{u(rng), u(rng), u(rng)});
    const V3 p = d * (11.5 + 6 * (u(rng) + 1));
    ls.push_back({p, p + normalized(V3{u(rng), u(rng), u(rng)}) * 4});
  }
  const Mesh part = prism(ls, 0.5, 6);
  double want = INFINITY;
  for (const V3& p : part.V) want = std::min(want, scene.distance(p));
  for (const auto& f : part.F) {
    const V3 a = part.V[f[0]], b = part.V[f[1]], c = part.V[f[2]];
    for (V3 q : {(a + b + c) / 3.0, (a + b) * 0.5, (b + c) * 0.5, (c + a) * 0.5}) want = std::min(want, scene.distance(q));
  }
  REQUIRE(std::isfinite(want));
  for (unsigned t : {1u, 2u, 3u}) {
    setLatticeThreads(t);
    CHECK(minSurfaceDistance(part, scene) == want);
  }
  setLatticeThreads(0);
  CHECK(minSurfaceDistance(Mesh{}, scene) == INFINITY);
}
