// test_lattice_prism.cpp: unit tests of prism and prismVolume (ops/kernel/lattice_prism.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <numbers>

#include "lattice.h"
#include "mesh_check.h"
#include "test_lines.h"
#include "test_meshes.h"

using namespace gk;
using namespace testlines;

// ---------------------------------------------------------------------------- prism

TEST_CASE("lattice: prism builds one closed outward prism per segment") {
  Lines in = {{{0, 0, 0}, {0, 0, 5}, 0, 0},       // along z
              {{1, 0, 0}, {4, 0, 0}, 0, 0},       // along x
              {{0, 3, 0}, {0, -2, 0}, 0.5, 0.5},  // along -y, own radius
              {{2, 2, 2}, {5, 1, 7}, 0.3, 0.6},   // tapered
              {{9, 9, 9}, {9, 9, 9}, 0, 0}};      // degenerate: skipped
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
    CHECK(signedVolume(one) ==
          doctest::Approx(0.5 * n * 0.25 * 0.25 * std::sin(2 * std::numbers::pi / n) * 3).epsilon(1e-9));
  }
  CHECK_THROWS_AS(prism(in, 0.25, 2), GeomError);
  CHECK_THROWS_AS(prism(in, 0.25, 65), GeomError);
  CHECK_THROWS_AS(prism(in, 0, 6), GeomError);  // segments without a radius of their own
  CHECK(prism(Lines{}, 1, 6).F.empty());
}
