// test_holes.cpp: capped holes (ops/kernel/holes.cpp, fit.h), checked by closed meshes and volumes.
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
  b.F.erase(b.F.begin(), b.F.begin() + 2);  // bottom of b open (z = 1, corner (1,1,1) is vertex 0)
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
