// opkit.h: what operator bodies share: the machine, names, and small helpers. The dispatcher has
// already checked the operand count and types from the table, so bodies only pop, compute, push.
#pragma once
#include <cmath>
#include <string>

#include "dict.h"
#include "interp.h"
#include "names.h"
#include "registry.h"

namespace gml {

#define GML_TABLE(var, family, ...)                                    \
  static OpDef var##_defs[] = {__VA_ARGS__}; /* family is filled in */ \
  extern const OpTable var;                                            \
  const OpTable var = {family, var##_defs, sizeof(var##_defs) / sizeof(OpDef)}

// A finite real result, or undefinedresult (PostScript's word for overflow and 0/0).
inline Value finiteReal(double d, const char* what) {
  if (!std::isfinite(d)) raise(Err::undefinedresult, std::string(what) + " is not a finite number");
  return Value::Real(d);
}

inline int vdim(const Value& v) { return v.type == T::Vec2 ? 2 : 3; }

inline Value makeVec(int dim, double x, double y, double z) {
  return dim == 2 ? Value::Vec2(x, y) : Value::Vec3(x, y, z);
}

// Refuses to change systemdict, which holds the operators.
inline void checkWritable(Interp& I, DictObj* d) {
  if (d == I.systemdict) raise(Err::invalidaccess, "systemdict is read-only; define names in userdict");
}

// How many values lie above the topmost mark; unmatchedmark with that message when none does.
size_t findMark(Interp& I, const char* noMark = "no mark on the stack");

}  // namespace gml
