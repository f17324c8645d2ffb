// math.cpp: arithmetic and math operators. Integers are 64-bit and overflow into reals, as in
// PostScript; add sub mul div broadcast over 2D/3D vectors, and mul of two vectors is the dot.
#include <limits>

#include "opkit.h"

namespace gml {
namespace {

enum class Ar { Add, Sub, Mul, Div };

double apply(Ar o, double a, double b) {
  switch (o) {
    case Ar::Add:
      return a + b;
    case Ar::Sub:
      return a - b;
    case Ar::Mul:
      return a * b;
    case Ar::Div:
      return a / b;
  }
  return 0;
}

// The shared body of add, sub, mul and div, with scalar/vector broadcasting.
void arith(Interp& I, Ar o) {
  Value& a = I.top(1);
  const Value& b = I.top(0);
  if (a.type == T::Int && b.type == T::Int && o != Ar::Div) {
    int64_t r;
    bool over = o == Ar::Add   ? __builtin_add_overflow(a.i, b.i, &r)
                : o == Ar::Sub ? __builtin_sub_overflow(a.i, b.i, &r)
                               : __builtin_mul_overflow(a.i, b.i, &r);
    a = over ? Value::Real(apply(o, double(a.i), double(b.i))) : Value::Int(r);
    I.pop();
    return;
  }
  if (a.isNum() && b.isNum()) {
    double y = b.num();
    if (o == Ar::Div && y == 0) raise(Err::undefinedresult, "division by zero");
    Value r = finiteReal(apply(o, a.num(), y), "the result");
    a = r;
    I.pop();
    return;
  }
  if (a.isVec() && b.isVec()) {
    if (a.type != b.type)
      raise(Err::typecheck, std::string("cannot combine a ") + typeWord(a) + " with a " + typeWord(b));
    int n = vdim(a);
    if (o == Ar::Mul) {
      double d = 0;
      for (int k = 0; k < n; k++) d += a.v[k] * b.v[k];
      a = Value::Real(d);
      I.pop();
      return;
    }
    if (o == Ar::Div) raise(Err::typecheck, "cannot divide a vector by a vector");
    Value r = a;
    for (int k = 0; k < n; k++) r.v[k] = apply(o, a.v[k], b.v[k]);
    a = r;
    I.pop();
    return;
  }
  // one vector, one scalar: broadcast
  bool vecFirst = a.isVec();
  const Value& vec = vecFirst ? a : b;
  double s = vecFirst ? b.num() : a.num();
  Value r = vec;
  for (int k = 0; k < vdim(vec); k++) {
    double x = vecFirst ? apply(o, vec.v[k], s) : apply(o, s, vec.v[k]);
    if (!std::isfinite(x)) raise(Err::undefinedresult, o == Ar::Div ? "division by zero" : "the result is not finite");
    r.v[k] = x;
  }
  a = r;
  I.pop();
}

void op_add(Interp& I) { arith(I, Ar::Add); }
void op_sub(Interp& I) { arith(I, Ar::Sub); }
void op_mul(Interp& I) { arith(I, Ar::Mul); }
void op_div(Interp& I) { arith(I, Ar::Div); }

void op_idiv(Interp& I) {
  int64_t a = I.top(1).i, b = I.top().i;
  if (b == 0) raise(Err::undefinedresult, "division by zero");
  if (a == std::numeric_limits<int64_t>::min() && b == -1)
    raise(Err::undefinedresult, "the quotient does not fit in an integer");
  I.top(1) = Value::Int(a / b);
  I.pop();
}

void op_mod(Interp& I) {
  int64_t a = I.top(1).i, b = I.top().i;
  if (b == 0) raise(Err::undefinedresult, "modulo by zero");
  I.top(1) = Value::Int(b == -1 ? 0 : a % b);
  I.pop();
}

void op_abs(Interp& I) {
  Value& a = I.top();
  if (a.type == T::Int) {
    if (a.i == std::numeric_limits<int64_t>::min())
      a = Value::Real(-double(a.i));
    else if (a.i < 0)
      a.i = -a.i;
  } else if (a.type == T::Real) {
    a.r = std::fabs(a.r);
  } else {
    double s = 0;
    for (int k = 0; k < vdim(a); k++) s += a.v[k] * a.v[k];
    a = Value::Real(std::sqrt(s));
  }
}

void op_neg(Interp& I) {
  Value& a = I.top();
  if (a.type == T::Int) {
    if (a.i == std::numeric_limits<int64_t>::min())
      a = Value::Real(-double(a.i));
    else
      a.i = -a.i;
  } else if (a.type == T::Real) {
    a.r = -a.r;
  } else {
    for (int k = 0; k < 3; k++) a.v[k] = -a.v[k];
  }
}

template <double (*F)(double)>
void rounding(Interp& I) {
  Value& a = I.top();
  if (a.type == T::Real) a.r = F(a.r);
}
double roundHalfUp(double x) { return std::floor(x + 0.5); }
void op_ceiling(Interp& I) { rounding<std::ceil>(I); }
void op_floor(Interp& I) { rounding<std::floor>(I); }
void op_round(Interp& I) { rounding<roundHalfUp>(I); }
void op_truncate(Interp& I) { rounding<std::trunc>(I); }

void op_sqrt(Interp& I) {
  double x = I.top().num();
  if (x < 0) raise(Err::rangecheck, "square root of a negative number");
  I.top() = Value::Real(std::sqrt(x));
}

void op_exp(Interp& I) {
  double b = I.top(1).num(), e = I.top().num();
  if (b == 0 && e < 0) raise(Err::undefinedresult, "0 raised to a negative power");
  if (b < 0 && e != std::floor(e)) raise(Err::undefinedresult, "a negative number raised to a fractional power");
  Value r = finiteReal(std::pow(b, e), "the power");
  I.pop();
  I.top() = r;
}

void op_ln(Interp& I) {
  double x = I.top().num();
  if (x <= 0) raise(Err::rangecheck, "logarithm of a number that is not positive");
  I.top() = Value::Real(std::log(x));
}

void op_log(Interp& I) {
  double x = I.top().num();
  if (x <= 0) raise(Err::rangecheck, "logarithm of a number that is not positive");
  I.top() = Value::Real(std::log10(x));
}

// Sine and cosine in degrees, exact at multiples of 90.
double sinDeg(double d) {
  double m = std::fmod(d, 360.0);
  if (m < 0) m += 360;
  if (m == 0 || m == 180) return 0;
  if (m == 90) return 1;
  if (m == 270) return -1;
  if (m == 30 || m == 150) return 0.5;
  if (m == 210 || m == 330) return -0.5;
  return std::sin(m * M_PI / 180);
}
void op_sin(Interp& I) { I.top() = Value::Real(sinDeg(I.top().num())); }
void op_cos(Interp& I) { I.top() = Value::Real(sinDeg(I.top().num() + 90)); }

void op_atan(Interp& I) {
  double num = I.top(1).num(), den = I.top().num();
  if (num == 0 && den == 0) raise(Err::undefinedresult, "atan of 0/0");
  double a = std::atan2(num, den) * 180 / M_PI;
  if (a < 0) a += 360;
  I.pop();
  I.top() = Value::Real(a);
}

// Park and Miller's minimal standard generator, as Ghostscript uses.
void op_rand(Interp& I) {
  I.randState = (I.randState * 16807) % 2147483647;
  I.push(Value::Int(int64_t(I.randState)));
}
void op_srand(Interp& I) {
  int64_t s = I.top().i;
  if (s < 1) s = -(s % 0x7ffffffe) + 1;
  if (s > 0x7ffffffe) s = 0x7ffffffe;
  I.randState = uint64_t(s);
  I.pop();
}
void op_rrand(Interp& I) { I.push(Value::Int(int64_t(I.randState))); }

// Number syntax for cvi/cvr on strings: the reader's rules, white space around allowed.
bool parseNum(std::string_view s, Value& out) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\n')) b++;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\n')) e--;
  return parseNumber(s.substr(b, e - b), out);
}

// A string's number, charging a step per 64 characters read; the message quotes at most 40.
Value numberOf(Interp& I, const Value& s) {
  I.chargeSteps(s.len / 64);
  Value v;
  if (!parseNum(s.sv(), v)) {
    std::string_view t = s.sv();
    raise(Err::typecheck, "\"" + std::string(t.substr(0, 40)) + (t.size() > 40 ? "...\"" : "\"") + " is not a number");
  }
  return v;
}

void op_cvi(Interp& I) {
  Value v = I.top();
  if (v.type == T::String) v = numberOf(I, v);
  if (v.type == T::Int) {
    I.top() = v;
    return;
  }
  double t = std::trunc(v.r);
  if (!(t >= -9.2233720368547758e18 && t < 9.2233720368547758e18))
    raise(Err::rangecheck, "the number is too large for an integer");
  I.top() = Value::Int(int64_t(t));
}

void op_cvr(Interp& I) {
  Value v = I.top();
  if (v.type == T::String) v = numberOf(I, v);
  I.top() = Value::Real(v.num());
}

void op_min(Interp& I) {
  Value& a = I.top(1);
  const Value& b = I.top();
  if (b.num() < a.num()) a = b;
  I.pop();
}
void op_max(Interp& I) {
  Value& a = I.top(1);
  const Value& b = I.top();
  if (b.num() > a.num()) a = b;
  I.pop();
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(mathOps, "math",
  {"add", "a b → a+b", "Adds numbers, or vectors component-wise; a scalar broadcasts over a vector.", op_add, 2, 1,
   {tm::NUMVEC, tm::NUMVEC}, Inl::Add},
  {"sub", "a b → a-b", "Subtracts, with the same broadcasting as add.", op_sub, 2, 1, {tm::NUMVEC, tm::NUMVEC},
   Inl::Sub},
  {"mul", "a b → a*b", "Multiplies; a vector times a scalar scales it, two vectors give their dot product.", op_mul, 2,
   1, {tm::NUMVEC, tm::NUMVEC}, Inl::Mul},
  {"div", "a b → a/b", "Divides, always giving a real; a vector divided by a scalar is scaled.", op_div, 2, 1,
   {tm::NUMVEC, tm::NUMVEC}},
  {"idiv", "int1 int2 → quotient", "Integer division, truncating toward zero.", op_idiv, 2, 1, {tm::INT, tm::INT}},
  {"mod", "int1 int2 → remainder", "Remainder of integer division; it has the sign of int1.", op_mod, 2, 1,
   {tm::INT, tm::INT}},
  {"abs", "num → |num| | vec → length", "Absolute value of a number, or the length of a vector.", op_abs, 1, 1,
   {tm::NUMVEC}},
  {"neg", "a → -a", "Negates a number or a vector.", op_neg, 1, 1, {tm::NUMVEC}},
  {"ceiling", "num → num'", "Rounds up to an integral value of the same type.", op_ceiling, 1, 1, {tm::NUM}},
  {"floor", "num → num'", "Rounds down to an integral value of the same type.", op_floor, 1, 1, {tm::NUM}},
  {"round", "num → num'", "Rounds to the nearest integral value, halves up.", op_round, 1, 1, {tm::NUM}},
  {"truncate", "num → num'", "Rounds toward zero to an integral value.", op_truncate, 1, 1, {tm::NUM}},
  {"sqrt", "num → real", "Square root.", op_sqrt, 1, 1, {tm::NUM}},
  {"exp", "base exponent → real", "Raises base to the power exponent.", op_exp, 2, 1, {tm::NUM, tm::NUM}},
  {"ln", "num → real", "Natural logarithm.", op_ln, 1, 1, {tm::NUM}},
  {"log", "num → real", "Base-10 logarithm.", op_log, 1, 1, {tm::NUM}},
  {"sin", "degrees → real", "Sine of an angle in degrees.", op_sin, 1, 1, {tm::NUM}},
  {"cos", "degrees → real", "Cosine of an angle in degrees.", op_cos, 1, 1, {tm::NUM}},
  {"atan", "num den → degrees", "Angle of the vector (den, num) in degrees, from 0 up to 360.", op_atan, 2, 1,
   {tm::NUM, tm::NUM}},
  {"rand", "→ int", "A pseudo-random integer from 0 to 2^31-2 (Park-Miller, as Ghostscript).", op_rand, 0, 1, {}},
  {"srand", "int →", "Seeds the random generator.", op_srand, 1, 0, {tm::INT}},
  {"rrand", "→ int", "The random generator's current state.", op_rrand, 0, 1, {}},
  {"cvi", "num|string → int", "Converts to an integer, truncating.", op_cvi, 1, 1, {tm::NUM | tm::STR}},
  {"cvr", "num|string → real", "Converts to a real.", op_cvr, 1, 1, {tm::NUM | tm::STR}},
  {"min", "a b → min", "The smaller of two numbers.", op_min, 2, 1, {tm::NUM, tm::NUM}},
  {"max", "a b → max", "The larger of two numbers.", op_max, 2, 1, {tm::NUM, tm::NUM}},
);
// clang-format on

}  // namespace gml
