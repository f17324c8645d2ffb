// solidify_test_util.h: what the solidify unit test files share.
#pragma once

#include "lattice.h"
#include "octet_lines.h"
#include "scene.h"
#include "test_meshes.h"

namespace solidify_test {

using namespace gk;

// The frame pipeline in small, shared by the tests below: a 3-cell octet lattice of 10 mm cells
// around sphereBall(), carved and eroded for struts of radius r and 1 mm clearance, to be split
// on kSphereFramePlane.
inline const Plane kSphereFramePlane{{0, 0, 1.3}, {0, 0, 1}};
inline Mesh sphereBall() { return testmesh::icosphere(9, 3); }
inline Lines sphereFrame(const Scene& scene, double r) {
  return erode(carve(translate(testmesh::octetLines(3, 10), {-15, -15, -15}), scene), scene, r + 1);
}

}  // namespace solidify_test
