// test_shadow.cpp: shadows and demoulding (ops/kernel/shadow.cpp, fit.h): the demoulding
// guarantee checked against sampled surface points.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "fit.h"
#include "lattice.h"
#include "scene.h"
#include "mesh_check.h"
#include "test_meshes.h"

using namespace gk;
using testmesh::grid;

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
      if (s + t > 1) {
        s = 1 - s;
        t = 1 - t;
      }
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

double length(const Lines& l) {
  double s = 0;
  for (const Seg& g : l) s += norm(g.b - g.a);
  return s;
}

}  // namespace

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
