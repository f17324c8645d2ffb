// test_lattice_erode.cpp: unit tests of erode and minSurfaceDistance (ops/kernel/lattice_erode.cpp),
// and of carve and erode together on real scans.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <filesystem>

#include "lattice.h"
#include "mesh_check.h"
#include "mesh_io.h"
#include "test_lines.h"
#include "test_meshes.h"

using namespace gk;
using namespace testlines;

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

// ---------------------------------------------------------------------------- minSurfaceDistance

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
    for (V3 q : {(a + b + c) / 3.0, (a + b) * 0.5, (b + c) * 0.5, (c + a) * 0.5})
      want = std::min(want, scene.distance(q));
  }
  REQUIRE(std::isfinite(want));
  for (unsigned t : {1u, 2u, 3u}) {
    setLatticeThreads(t);
    CHECK(minSurfaceDistance(part, scene) == want);
  }
  setLatticeThreads(0);
  CHECK(minSurfaceDistance(Mesh{}, scene) == INFINITY);
}
