// lattice_ops.h: what lattice.cpp's table and solids.cpp share: the solid-making operators of the
// lattice family (bodies in solids.cpp, rows in lattice.cpp's table) and the strut operands' check.
#pragma once
#include <cstdint>

namespace gml {
class Interp;

// A strut radius that is positive and finite, and 3 to 64 sides, or rangecheck.
void checkStrut(double r, int64_t sides);

void op_solidify(Interp& I);
void op_solidifyat(Interp& I);
void op_keepconnected(Interp& I);
void op_keeplargest(Interp& I);
void op_clipmesh(Interp& I);
void op_clipmeshkeep(Interp& I);
void op_pastplane(Interp& I);
}  // namespace gml
