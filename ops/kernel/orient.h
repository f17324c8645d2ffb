// orient.h: the artefact turned before framing (-D up=...): the six axis-aligned turns that
// bring an axis of the scan to +z, and how well a turned artefact stands (its footprint).
#pragma once
#include <array>
#include <string>

#include "geom.h"

namespace gk {

// A proper rotation (determinant +1, so triangles keep their winding) as three rows.
using Turn = std::array<V3, 3>;

// The rotation taking the scan's axis `up` (x, y, z, -x, -y or -z) to +z. For x and y it is a
// quarter turn about the axis perpendicular to both (y and x); for -z a half turn about x.
// Throws GeomError for any other word.
Turn turnFor(const std::string& up);

V3 applyTurn(const Turn& t, V3 p);
Mesh turnMesh(const Mesh& m, const Turn& t);

// The area of the convex hull, projected on the xy plane, of the vertices within band of the
// lowest z: the patch the artefact rests on when it stands on a flat shelf with +z up (a
// teapot on its base: the base's disc; upside down: the lid's knob).
double footprintArea(const Mesh& m, double band);

}  // namespace gk
