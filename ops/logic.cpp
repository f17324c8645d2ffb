// logic.cpp: comparison and logic: eq ne gt ge lt le and or xor not bitshift true false.
#include <functional>

#include "opkit.h"

namespace gml {

// PostScript's eq: numbers by value, strings and names by their text, composites by identity.
bool valuesEqual(const Value& a, const Value& b) {
  if (a.isNum() && b.isNum()) {
    if (a.type == T::Int && b.type == T::Int) return a.i == b.i;
    return a.num() == b.num();
  }
  bool as = a.type == T::String || a.type == T::Name, bs = b.type == T::String || b.type == T::Name;
  if (as && bs) {
    std::string_view x = a.type == T::String ? a.sv() : nameStr(a.name);
    std::string_view y = b.type == T::String ? b.sv() : nameStr(b.name);
    return x == y;
  }
  return sameValue(a, b);
}

namespace {

// Comparing strings charges a step per 64 characters (Interp::chargeSteps), so --max-steps
// bounds the time of a loop comparing long strings.
void chargeStrings(Interp& I, const Value& a, const Value& b) {
  if (a.type == T::String || b.type == T::String) I.chargeSteps(std::min(a.len, b.len) / 64);
}

void op_eq(Interp& I) {
  chargeStrings(I, I.top(1), I.top());
  bool r = valuesEqual(I.top(1), I.top());
  I.pop();
  I.top() = Value::Bool(r);
}
void op_ne(Interp& I) {
  chargeStrings(I, I.top(1), I.top());
  bool r = !valuesEqual(I.top(1), I.top());
  I.pop();
  I.top() = Value::Bool(r);
}

// Ordering of two numbers or two strings: <0, 0, >0.
int order(const Value& a, const Value& b) {
  if (a.isNum() && b.isNum()) {
    if (a.type == T::Int && b.type == T::Int) return a.i < b.i ? -1 : a.i > b.i;
    double x = a.num(), y = b.num();
    return x < y ? -1 : x > y;
  }
  if (a.type == T::String && b.type == T::String) {
    int c = a.sv().compare(b.sv());
    return c < 0 ? -1 : c > 0;
  }
  raise(Err::typecheck,
        std::string("can only compare two numbers or two strings, got ") + typeWord(a) + " and " + typeWord(b));
}

template <bool (*P)(int)>
void compare(Interp& I) {
  const Value &a = I.top(1), &b = I.top();
  if (a.type == T::String) chargeStrings(I, a, b);
  int c = (a.type == T::Int && b.type == T::Int) ? (a.i < b.i ? -1 : a.i > b.i) : order(a, b);
  bool r = P(c);
  I.pop();
  I.top() = Value::Bool(r);
}
bool pGt(int c) { return c > 0; }
bool pGe(int c) { return c >= 0; }
bool pLt(int c) { return c < 0; }
bool pLe(int c) { return c <= 0; }

void sameKind(const Value& a, const Value& b) {
  if (a.type != b.type)
    raise(Err::typecheck,
          std::string("needs two booleans or two integers, got ") + typeWord(a) + " and " + typeWord(b));
}
// and, or, xor: booleans logically, integers bit by bit.
template <class OnBools, class OnInts>
void logical(Interp& I) {
  Value& a = I.top(1);
  const Value& b = I.top();
  sameKind(a, b);
  if (a.type == T::Bool)
    a.b = OnBools()(a.b, b.b);
  else
    a.i = OnInts()(a.i, b.i);
  I.pop();
}
void op_and(Interp& I) { logical<std::logical_and<>, std::bit_and<>>(I); }
void op_or(Interp& I) { logical<std::logical_or<>, std::bit_or<>>(I); }
void op_xor(Interp& I) { logical<std::not_equal_to<>, std::bit_xor<>>(I); }
void op_not(Interp& I) {
  Value& a = I.top();
  if (a.type == T::Bool)
    a.b = !a.b;
  else
    a.i = ~a.i;
}
void op_bitshift(Interp& I) {
  int64_t x = I.top(1).i, s = I.top().i;
  uint64_t u = uint64_t(x);
  // Left shifts are logical; right shifts keep the sign, as Ghostscript's.
  int64_t r = s >= 64 ? 0 : s >= 0 ? int64_t(u << s) : s <= -64 ? (x < 0 ? -1 : 0) : (x >> -s);
  I.pop();
  I.top() = Value::Int(r);
}
void op_true(Interp& I) { I.push(Value::Bool(true)); }
void op_false(Interp& I) { I.push(Value::Bool(false)); }

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(logicOps, "comparison and logic",
  {"eq", "a b → bool", "Equal: numbers by value, strings and names by text, vectors by components, others by identity.",
   op_eq, 2, 1, {tm::ANY, tm::ANY}, Inl::Eq},
  {"ne", "a b → bool", "Not equal.", op_ne, 2, 1, {tm::ANY, tm::ANY}, Inl::Ne},
  {"gt", "a b → bool", "Greater than, for two numbers or two strings.", compare<pGt>, 2, 1,
   {tm::NUM | tm::STR, tm::NUM | tm::STR}, Inl::Gt},
  {"ge", "a b → bool", "Greater than or equal.", compare<pGe>, 2, 1, {tm::NUM | tm::STR, tm::NUM | tm::STR}, Inl::Ge},
  {"lt", "a b → bool", "Less than.", compare<pLt>, 2, 1, {tm::NUM | tm::STR, tm::NUM | tm::STR}, Inl::Lt},
  {"le", "a b → bool", "Less than or equal.", compare<pLe>, 2, 1, {tm::NUM | tm::STR, tm::NUM | tm::STR}, Inl::Le},
  {"and", "a b → a&b", "Logical and of booleans, bitwise and of integers.", op_and, 2, 1, {tm::BOOLINT, tm::BOOLINT}},
  {"or", "a b → a|b", "Logical or of booleans, bitwise or of integers.", op_or, 2, 1, {tm::BOOLINT, tm::BOOLINT}},
  {"xor", "a b → a^b", "Exclusive or of booleans or integers.", op_xor, 2, 1, {tm::BOOLINT, tm::BOOLINT}},
  {"not", "a → ~a", "Logical not of a boolean, bitwise complement of an integer.", op_not, 1, 1, {tm::BOOLINT}},
  {"bitshift", "int shift → int'", "Shifts left by shift bits, or right when shift is negative.", op_bitshift, 2, 1,
   {tm::INT, tm::INT}},
  {"true", "→ true", "Pushes the boolean true.", op_true, 0, 1, {}},
  {"false", "→ false", "Pushes the boolean false.", op_false, 0, 1, {}},
);
// clang-format on

}  // namespace gml
