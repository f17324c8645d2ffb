// test_clearance.cpp: support near the artefact (ops/kernel/clearance.cpp, fit.h), by lengths.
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

TEST_CASE("supportLength counts the centre line within reach") {
  Scene cube(testmesh::cube({0, 0, 0}, {10, 10, 10}));
  Lines l = {{{0, 0, 11}, {10, 0, 11}}, {{0, 0, 15}, {10, 0, 15}}};  // 1 mm and 5 mm above the top
  CHECK(supportLength(l, cube, 2) == doctest::Approx(10).epsilon(0.02));
  CHECK(supportLength(l, cube, 6) == doctest::Approx(20).epsilon(0.02));
  CHECK(supportLength(l, cube, 0.5) == 0);
}
