// vectors.cpp: GML's vector operators: dot cross normalize dist getX getY getZ putX putY putZ
// vector2 vector3. add sub mul div neg and abs also take vectors (math.cpp).
#include "opkit.h"

namespace gml {
namespace {

void sameDim(const Value& a, const Value& b) {
  if (a.type != b.type)
    raise(Err::typecheck, std::string("needs two vectors of one size, got ") + typeWord(a) + " and " + typeWord(b));
}

void op_dot(Interp& I) {
  const Value &a = I.top(1), &b = I.top();
  sameDim(a, b);
  double d = a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2];
  I.pop();
  I.top() = Value::Real(d);
}

void op_cross(Interp& I) {
  const Value &a = I.top(1), &b = I.top();
  Value r = Value::Vec3(a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2],
                        a.v[0] * b.v[1] - a.v[1] * b.v[0]);
  I.pop();
  I.top() = r;
}

void op_normalize(Interp& I) {
  Value& a = I.top();
  double n = std::sqrt(a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2]);
  if (n == 0) raise(Err::undefinedresult, "cannot normalize a zero vector");
  for (int k = 0; k < 3; k++) a.v[k] /= n;
}

void op_dist(Interp& I) {
  const Value &a = I.top(1), &b = I.top();
  sameDim(a, b);
  double s = 0;
  for (int k = 0; k < 3; k++) s += (a.v[k] - b.v[k]) * (a.v[k] - b.v[k]);
  I.pop();
  I.top() = Value::Real(std::sqrt(s));
}

template <int K>
void op_get(Interp& I) {
  I.top() = Value::Real(I.top().v[K]);
}

template <int K>
void op_put(Interp& I) {
  double x = I.top().num();
  I.pop();
  I.top().v[K] = x;
}

void op_vector2(Interp& I) {
  Value r = Value::Vec2(I.top(1).num(), I.top().num());
  I.pop();
  I.top() = r;
}

void op_vector3(Interp& I) {
  Value r = Value::Vec3(I.top(2).num(), I.top(1).num(), I.top().num());
  I.pop(2);
  I.top() = r;
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(vectorOps, "vectors",
  {"dot", "v1 v2 → real", "Dot product of two vectors of one size.", op_dot, 2, 1, {tm::VEC, tm::VEC}},
  {"cross", "v1 v2 → v3", "Cross product of two 3D vectors.", op_cross, 2, 1, {tm::VEC3, tm::VEC3}},
  {"normalize", "v → v'", "The vector scaled to length 1.", op_normalize, 1, 1, {tm::VEC}},
  {"dist", "v1 v2 → real", "Distance between two points.", op_dist, 2, 1, {tm::VEC, tm::VEC}},
  {"getX", "v → x", "The x component.", op_get<0>, 1, 1, {tm::VEC}},
  {"getY", "v → y", "The y component.", op_get<1>, 1, 1, {tm::VEC}},
  {"getZ", "v → z", "The z component of a 3D vector.", op_get<2>, 1, 1, {tm::VEC3}},
  {"putX", "v x → v'", "The vector with its x component replaced.", op_put<0>, 2, 1, {tm::VEC, tm::NUM}},
  {"putY", "v y → v'", "The vector with its y component replaced.", op_put<1>, 2, 1, {tm::VEC, tm::NUM}},
  {"putZ", "v z → v'", "The 3D vector with its z component replaced.", op_put<2>, 2, 1, {tm::VEC3, tm::NUM}},
  {"vector2", "x y → (x,y)", "Makes a 2D vector.", op_vector2, 2, 1, {tm::NUM, tm::NUM}},
  {"vector3", "x y z → (x,y,z)", "Makes a 3D vector.", op_vector3, 3, 1, {tm::NUM, tm::NUM, tm::NUM}},
);
// clang-format on

}  // namespace gml
