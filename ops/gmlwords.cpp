// gmlwords.cpp: GML core-library words no PostScript operator has the name of: higher-order
// array words, array and dictionary helpers, vector words, and the trigonometry GML adds (in
// degrees, as PostScript's sin, cos and atan). The higher-order words build a small procedure
// and push it as a frame, so nothing here recurses: map is `mark array proc forall ]`.
#include <algorithm>

#include "geom.h"
#include "opkit.h"

namespace gml {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Value opValue(const char* name) { return Value::Op(findOp(name)); }

// A procedure of the given elements, run next.
void runProc(Interp& I, std::initializer_list<Value> elems) {
  Value p = I.newArray(elems.size(), true);
  std::copy(elems.begin(), elems.end(), p.elems());
  I.pushProc(p);
}

void op_map(Interp& I) {
  Value a = I.top(1), proc = I.top();
  I.pop(2);
  I.push(Value::Mark());
  runProc(I, {a, proc, opValue("forall"), opValue("]")});
}

void op_twoforall(Interp& I) {
  Value a = I.top(2), b = I.top(1), proc = I.top();
  int64_t n = std::min(a.len, b.len);
  I.pop(3);
  if (n == 0) return;
  Value body = I.newArray(10, true);
  Value* e = body.elems();
  e[0] = opValue("dup"), e[1] = a, e[2] = opValue("exch"), e[3] = opValue("get"), e[4] = opValue("exch");
  e[5] = b, e[6] = opValue("exch"), e[7] = opValue("get"), e[8] = proc, e[9] = opValue("exec");
  runProc(I, {Value::Int(0), Value::Int(1), Value::Int(n - 1), body, opValue("for")});
}

void op_twomap(Interp& I) {
  Value a = I.top(2), b = I.top(1), proc = I.top();
  I.pop(3);
  I.push(Value::Mark());
  runProc(I, {a, b, proc, opValue("twoforall"), opValue("]")});
}

// a s b proc → : for, without the limit (GML's forx counts from a by s up to b - 1).
void op_forx(Interp& I) {
  Value& lim = I.top(1);
  if (lim.type == T::Int)
    lim.i -= 1;
  else
    lim.r -= 1;
  findOp("for")->fn(I);
}

bool truth(const Value& v) { return v.type == T::Bool ? v.b : v.num() != 0; }

void op_ifpop(Interp& I) {
  bool f = truth(I.top());
  Value r = f ? I.top(1) : I.top(2);
  I.pop(2);
  I.top() = r;
}

Value copyOf(Interp& I, const Value* src, size_t n) {
  I.chargeSteps(n / 8);
  Value a = I.newArray(n);
  std::copy(src, src + n, a.elems());
  return a;
}

void op_arrayappend(Interp& I) {
  Value a = I.top(1), b = I.top();
  I.chargeSteps((size_t(a.len) + b.len) / 8);
  Value r = I.newArray(size_t(a.len) + b.len);
  std::copy(a.elems(), a.elems() + a.len, r.elems());
  std::copy(b.elems(), b.elems() + b.len, r.elems() + a.len);
  I.pop();
  I.top() = r;
}

// An index into n elements, counted round (GML wraps: -1 is the last).
size_t wrapIndex(int64_t i, size_t n) {
  if (n == 0) raise(Err::rangecheck, "the array is empty");
  int64_t m = i % int64_t(n);
  return size_t(m < 0 ? m + int64_t(n) : m);
}

void op_arrayremove(Interp& I) {
  Value a = I.top(1);
  size_t k = wrapIndex(I.top().i, a.len);
  Value r = I.newArray(a.len - 1);
  std::copy(a.elems(), a.elems() + k, r.elems());
  std::copy(a.elems() + k + 1, a.elems() + a.len, r.elems() + k);
  I.pop();
  I.top() = r;
}

void op_reverse(Interp& I) {
  Value a = I.top();
  Value r = copyOf(I, a.elems(), a.len);
  std::reverse(r.elems(), r.elems() + r.len);
  I.top() = r;
}

void op_flatten(Interp& I) {
  Value a = I.top();
  size_t n = 0;
  for (uint32_t i = 0; i < a.len; i++) n += a.elems()[i].type == T::Array ? a.elems()[i].len : 1;
  I.chargeSteps(n / 8);
  Value r = I.newArray(n);
  Value* o = r.elems();
  for (uint32_t i = 0; i < a.len; i++) {
    const Value& x = a.elems()[i];
    if (x.type == T::Array)
      o = std::copy(x.elems(), x.elems() + x.len, o);
    else
      *o++ = x;
  }
  I.top() = r;
}

void op_slice(Interp& I) {
  Value a = I.top(2);
  int64_t from = I.top(1).i, to = I.top().i;
  if (to < from)
    raise(Err::rangecheck, "the end " + std::to_string(to) + " is before the start " + std::to_string(from));
  if (to - from > int64_t(I.limits.ostack) * 64)
    raise(Err::limitcheck, "" + std::to_string(to - from) + " elements is too many");
  I.checkAlloc(size_t(to - from) * sizeof(Value));
  Value r = I.newArray(size_t(to - from));
  for (int64_t i = from; i < to; i++) r.elems()[i - from] = a.elems()[wrapIndex(i, a.len)];
  I.pop(2);
  I.top() = r;
}

// [k0 v0 k1 v1 ..] → dict, or [..] dict → dict with the pairs put into it.
void op_dictfromarray(Interp& I) {
  Value d, a;
  bool into = I.top().type == T::Dict;
  if (into) {
    I.need(2);
    d = I.top();
    a = I.top(1);
    if (a.type != T::Array)
      raise(Err::typecheck, std::string("needs an array below the dictionary, not ") + typeWord(a));
    checkWritable(I, d.dict());
  } else {
    a = I.top();
  }
  if (a.len % 2) raise(Err::rangecheck, "needs key value pairs, got an odd count of " + std::to_string(a.len));
  for (uint32_t k = 0; k < a.len; k += 2)
    if (a.elems()[k].type == T::Null) raise(Err::typecheck, "null cannot be a key");
  if (!into) d = I.newDict(a.len / 2);
  for (uint32_t k = 0; k < a.len; k += 2) I.dictPut(d.dict(), normKey(a.elems()[k]), a.elems()[k + 1]);
  I.noteNames();
  if (into) I.pop();
  I.top() = d;
}

template <bool Keys>
void keysOrValues(Interp& I) {
  DictObj* d = I.top().dict();
  Value r = I.newArray(d->count);
  Value* o = r.elems();
  for (const auto& s : d->slots)
    if (s.key.type != T::Null) *o++ = Keys ? s.key : s.val;
  I.chargeSteps(d->slots.size() / 8);
  I.top() = r;
}

// ---------------------------------------------------------------- vectors

gk::V3 v3(const Value& v) { return {v.v[0], v.v[1], v.type == T::Vec3 ? v.v[2] : 0.0}; }

// v axis alpha → v': v turned by alpha degrees about axis (right-handed; Rodrigues' formula).
void op_rot_vec(Interp& I) {
  gk::V3 v = v3(I.top(2)), k = v3(I.top(1));
  double a = I.top().num() * kDeg, l = gk::norm(k);
  if (l == 0) raise(Err::undefinedresult, "the axis is a zero vector");
  k = k / l;
  gk::V3 r = v * std::cos(a) + gk::cross(k, v) * std::sin(a) + k * (gk::dot(k, v) * (1 - std::cos(a)));
  I.pop(2);
  I.top() = Value::Vec3(r.x, r.y, r.z);
}

void op_aNormal(Interp& I) {
  Value& a = I.top();
  double l = std::sqrt(a.v[0] * a.v[0] + a.v[1] * a.v[1] + a.v[2] * a.v[2]);
  if (l == 0) raise(Err::undefinedresult, "a zero vector has no normal");
  if (a.type == T::Vec2) {
    a = Value::Vec2(0.0 - a.v[1] / l, a.v[0] / l + 0.0);  // + 0.0: no -0 printed
    return;
  }
  gk::V3 v = v3(a) / l;
  gk::V3 axis = std::fabs(v.x) <= std::fabs(v.y) && std::fabs(v.x) <= std::fabs(v.z) ? gk::V3(1, 0, 0)
                : std::fabs(v.y) <= std::fabs(v.z)                                   ? gk::V3(0, 1, 0)
                                                                                     : gk::V3(0, 0, 1);
  gk::V3 n = gk::normalized(gk::cross(v, axis));
  a = Value::Vec3(n.x, n.y, n.z);
}

void op_planemul(Interp& I) {
  const Value &u = I.top(2), &v = I.top(1), &p = I.top();
  if (u.type != v.type) raise(Err::typecheck, "u and v must be vectors of one size");
  Value r = makeVec(vdim(u), p.v[0] * u.v[0] + p.v[1] * v.v[0], p.v[0] * u.v[1] + p.v[1] * v.v[1],
                    p.v[0] * u.v[2] + p.v[1] * v.v[2]);
  I.pop(2);
  I.top() = r;
}

// a b → det (2D) | a b c → det (3D): the determinant of the vectors as rows.
void op_determinant(Interp& I) {
  const Value &b = I.top(), &a = I.top(1);
  if (b.type == T::Vec2) {
    if (a.type != T::Vec2) raise(Err::typecheck, "needs two vec2 or three vec3");
    double d = a.v[0] * b.v[1] - a.v[1] * b.v[0];
    I.pop();
    I.top() = Value::Real(d);
    return;
  }
  I.need(3);
  const Value& c = I.top(2);
  if (a.type != T::Vec3 || c.type != T::Vec3) raise(Err::typecheck, "needs two vec2 or three vec3");
  double d = gk::dot(gk::cross(v3(c), v3(a)), v3(b));
  I.pop(2);
  I.top() = Value::Real(d);
}

// ---------------------------------------------------------------- math

template <double (*F)(double), bool InDeg, bool OutDeg>
void unary(Interp& I) {
  double x = I.top().num();
  I.top() = finiteReal(F(InDeg ? x * kDeg : x) / (OutDeg ? kDeg : 1.0), "the result");
}

double asin_(double x) {
  if (x < -1 || x > 1) raise(Err::rangecheck, "" + std::to_string(x) + " is outside -1..1");
  return std::asin(x);
}
double acos_(double x) {
  if (x < -1 || x > 1) raise(Err::rangecheck, "" + std::to_string(x) + " is outside -1..1");
  return std::acos(x);
}
double tan_(double x) { return std::tan(x); }

void op_atan2(Interp& I) {
  double y = I.top(1).num(), x = I.top().num();
  if (x == 0 && y == 0) raise(Err::undefinedresult, "both arguments are zero");
  I.pop();
  I.top() = Value::Real(std::atan2(y, x) / kDeg);
}

void op_pi(Interp& I) { I.push(Value::Real(3.14159265358979323846)); }

void op_pow(Interp& I) {
  double x = I.top(1).num(), y = I.top().num();
  I.pop();
  I.top() = finiteReal(std::pow(x, y), "pow");
}

void op_clamp(Interp& I) {
  double x = I.top(1).num(), lo = I.top().v[0], hi = I.top().v[1];
  if (lo > hi) raise(Err::rangecheck, "the range's low end is above its high end");
  I.pop();
  I.top() = Value::Real(std::clamp(x, lo, hi));
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(gmlWordOps, "GML core words",
  {"map", "array proc → array'", "Runs proc on each element; the values it leaves make the new array.", op_map, 2, 1,
   {tm::ARR, tm::PROC}},
  {"twomap", "a1 a2 proc → array",
   "Runs proc on each pair a1[i] a2[i] (as far as the shorter goes); the values left make the array.", op_twomap, 3, 1,
   {tm::ARR, tm::ARR, tm::PROC}},
  {"forx", "a s b proc →", "for without its limit: a, a+s, ... up to b-1 (GML's forx).", op_forx, 4, 0,
   {tm::NUM, tm::NUM, tm::NUM, tm::PROC}},
  {"twoforall", "a1 a2 proc →", "Runs proc on each pair a1[i] a2[i], as far as the shorter array goes.", op_twoforall, 3,
   0, {tm::ARR, tm::ARR, tm::PROC}},
  {"ifpop", "x y flag → x|y", "y when flag is true (or a nonzero number), else x.", op_ifpop, 3, 1,
   {tm::ANY, tm::ANY, tm::BOOL | tm::NUM}},
  {"arrayappend", "a1 a2 → a3", "A new array of a1's elements then a2's.", op_arrayappend, 2, 1, {tm::ARR, tm::ARR}},
  {"arrayremove", "array n → array'", "A new array without element n (counted round: -1 is the last).", op_arrayremove,
   2, 1, {tm::ARR, tm::INT}},
  {"dictfromarray", "[k v ..] → dict | [k v ..] dict → dict",
   "A dictionary of the key value pairs, or the pairs put into the dictionary given.", op_dictfromarray, 1, -1,
   {tm::ARR | tm::DICT}},
  {"keys", "dict → array", "The dictionary's keys.", keysOrValues<true>, 1, 1, {tm::DICT}},
  {"values", "dict → array", "The dictionary's values, in the order keys gives their keys.", keysOrValues<false>, 1, 1,
   {tm::DICT}},
  {"reverse", "array → array'", "A new array of the elements in reverse order.", op_reverse, 1, 1, {tm::ARR}},
  {"flatten", "array → array'", "A new array with the elements of the arrays inside spliced in (one level).", op_flatten,
   1, 1, {tm::ARR}},
  {"slice", "array n k → array'", "Elements n up to k-1, counted round the array (indices wrap).", op_slice, 3, 1,
   {tm::ARR, tm::INT, tm::INT}},
  {"rot_vec", "v axis alpha → v'", "v turned by alpha degrees about axis (right-handed).", op_rot_vec, 3, 1,
   {tm::VEC, tm::VEC, tm::NUM}},
  {"aNormal", "v → n", "A unit vector perpendicular to v (in 2D, v turned a quarter counter-clockwise).", op_aNormal, 1,
   1, {tm::VEC}},
  {"planemul", "u v p → w", "p's two coordinates in the frame u v: p.x u + p.y v.", op_planemul, 3, 1,
   {tm::VEC, tm::VEC, tm::VEC}},
  {"determinant", "a b → d | a b c → d", "The determinant of two vec2 or three vec3 as rows.", op_determinant, 2, -1,
   {tm::VEC, tm::VEC}},
  {"asin", "x → deg", "Arc sine in degrees.", unary<asin_, false, true>, 1, 1, {tm::NUM}},
  {"acos", "x → deg", "Arc cosine in degrees.", unary<acos_, false, true>, 1, 1, {tm::NUM}},
  {"tan", "deg → x", "Tangent of an angle in degrees.", unary<tan_, true, false>, 1, 1, {tm::NUM}},
  {"atan2", "y x → deg", "The angle of (x, y) in degrees, -180 to 180 (PostScript's atan gives 0 to 360).", op_atan2, 2,
   1, {tm::NUM, tm::NUM}},
  {"pi", "→ pi", "3.14159...", op_pi, 0, 1, {}},
  {"pow", "x y → x^y", "x to the power y, as a real (PostScript's exp, under GML's name).", op_pow, 2, 1,
   {tm::NUM, tm::NUM}},
  {"clamp", "x (lo,hi) → y", "x limited to lo..hi.", op_clamp, 2, 1, {tm::NUM, bit(T::Vec2)}},
);
// clang-format on

}  // namespace gml
