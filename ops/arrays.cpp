// arrays.cpp: arrays and strings: array string get put getinterval putinterval aload astore
// [ ] and concat. Strings and arrays share storage with their intervals, as in PostScript.
#include "opkit.h"

namespace gml {
namespace {

int64_t sizeArg(const Value& v, const char* what) {
  if (v.i < 0) raise(Err::rangecheck, std::string(what) + " size " + std::to_string(v.i) + " is negative");
  return v.i;
}

void op_array(Interp& I) {
  int64_t n = sizeArg(I.top(), "array");
  if (uint64_t(n) > (uint64_t(1) << 28))
    raise(Err::limitcheck, "an array of " + std::to_string(n) + " elements is over the limit of 268435456");
  I.top() = I.newArray(size_t(n));
}

void op_string(Interp& I) {
  int64_t n = sizeArg(I.top(), "string");
  if (uint64_t(n) > (uint64_t(1) << 28))
    raise(Err::limitcheck, "a string of " + std::to_string(n) + " bytes is over the limit of 268435456");
  I.top() = I.newString(size_t(n));
}

size_t indexArg(const Value& i, uint32_t len) {
  if (i.type != T::Int) raise(Err::typecheck, std::string("the index must be an integer, got ") + typeWord(i));
  if (i.i < 0 || i.i >= int64_t(len))
    raise(Err::rangecheck, "index " + std::to_string(i.i) + " is outside 0.." + std::to_string(int64_t(len) - 1));
  return size_t(i.i);
}

void op_get(Interp& I) {
  Value& c = I.top(1);
  const Value& k = I.top();
  Value r;
  switch (c.type) {
    case T::Array:
      r = c.elems()[indexArg(k, c.len)];
      break;
    case T::String:
      r = Value::Int(uint8_t(c.chars()[indexArg(k, c.len)]));
      break;
    case T::Vec2:
    case T::Vec3:
      r = Value::Real(c.v[indexArg(k, uint32_t(vdim(c)))]);
      break;
    default: {
      if (k.type == T::Null) raise(Err::typecheck, "null cannot be a key");
      Value* v = c.dict()->find(normKey(k));
      I.noteNames();
      if (!v) raise(Err::undefined, "key " + repr(k) + " is not in the dictionary");
      r = *v;
    }
  }
  I.pop();
  I.top() = r;
}

void op_put(Interp& I) {
  Value& c = I.top(2);
  const Value& k = I.top(1);
  const Value& v = I.top();
  switch (c.type) {
    case T::Array:
      c.elems()[indexArg(k, c.len)] = v;
      break;
    case T::String: {
      size_t i = indexArg(k, c.len);
      if (v.type != T::Int)
        raise(Err::typecheck, std::string("a string element must be an integer, got ") + typeWord(v));
      if (v.i < 0 || v.i > 255) raise(Err::rangecheck, "a string element must be 0..255, got " + std::to_string(v.i));
      c.chars()[i] = char(v.i);
      break;
    }
    default:
      if (k.type == T::Null) raise(Err::typecheck, "null cannot be a key");
      checkWritable(I, c.dict());
      I.dictPut(c.dict(), normKey(k), v);
      I.noteNames();
  }
  I.pop(3);
}

void checkInterval(const Value& c, int64_t i, int64_t n) {
  if (i < 0 || n < 0 || i > int64_t(c.len) || n > int64_t(c.len) - i)  // no i + n: it can overflow
    raise(Err::rangecheck, "interval " + std::to_string(i) + "+" + std::to_string(n) + " is outside the length " +
                               std::to_string(c.len));
}

void op_getinterval(Interp& I) {
  Value c = I.top(2);
  int64_t i = I.top(1).i, n = I.top().i;
  checkInterval(c, i, n);
  c.ref.off += uint32_t(i);
  c.len = uint32_t(n);
  I.pop(2);
  I.top() = c;
}

void op_putinterval(Interp& I) {
  Value& d = I.top(2);
  int64_t i = I.top(1).i;
  const Value& s = I.top();
  if (d.type != s.type)
    raise(Err::typecheck,
          std::string("putinterval needs two arrays or two strings, got ") + typeWord(d) + " and " + typeWord(s));
  checkInterval(d, i, s.len);
  I.chargeSteps(d.type == T::Array ? s.len : s.len / 64);  // the work moved, as copy
  if (d.type == T::Array)
    std::copy(s.elems(), s.elems() + s.len, d.elems() + i);
  else
    std::memmove(d.chars() + i, s.chars(), s.len);
  I.pop(3);
}

void op_aload(Interp& I) {
  Value a = I.top();
  if (I.depth() - 1 + a.len + 1 > I.limits.ostack) raise(Err::stackoverflow, "the array does not fit on the stack");
  I.chargeSteps(a.len);
  I.pop();
  for (uint32_t k = 0; k < a.len; k++) I.push(a.elems()[k]);
  I.push(a);
}

void op_astore(Interp& I) {
  Value a = I.top();
  if (I.depth() - 1 < a.len)
    raise(Err::stackunderflow, "astore needs " + std::to_string(a.len) + " values below the array");
  I.chargeSteps(a.len);
  Value* base = I.stackBase() + I.depth() - 1 - a.len;
  std::copy(base, base + a.len, a.elems());
  I.pop(a.len + 1);
  I.push(a);
}

void op_arraystart(Interp& I) { I.push(Value::Mark()); }

void op_arrayend(Interp& I) {
  const size_t n = findMark(I, "']' has no matching '['");  // the scan charges the copy's steps too
  Value a = I.newArray(n);
  std::copy(I.stackBase() + I.depth() - n, I.stackBase() + I.depth(), a.elems());
  I.pop(n + 1);
  I.push(a);
}

void op_concat(Interp& I) {
  Value a = I.top(1), b = I.top();
  Value r;
  if (a.type == T::String && b.type == T::String) {
    r = I.newString(size_t(a.len) + b.len);
    std::memcpy(r.chars(), a.chars(), a.len);
    std::memcpy(r.chars() + a.len, b.chars(), b.len);
  } else if (a.type == T::Array && b.type == T::Array) {
    r = I.newArray(size_t(a.len) + b.len, a.exec());
    std::copy(a.elems(), a.elems() + a.len, r.elems());
    std::copy(b.elems(), b.elems() + b.len, r.elems() + a.len);
  } else {
    raise(Err::typecheck,
          std::string("concat joins two strings or two arrays, got ") + typeWord(a) + " and " + typeWord(b));
  }
  I.pop(2);
  I.push(r);
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(arrayOps, "arrays and strings",
  {"array", "n → array", "A new array of n nulls.", op_array, 1, 1, {tm::INT}},
  {"string", "n → string", "A new string of n zero bytes.", op_string, 1, 1, {tm::INT}},
  {"get", "array|string|vec index → any | dict key → any", "The element at index, or the value of key.", op_get, 2, 1,
   {tm::ARR | tm::STR | tm::DICT | tm::VEC, tm::ANY}, Inl::Get},
  {"put", "array|string index any → | dict key any →", "Stores a value at index, or under key.", op_put, 3, 0,
   {tm::ARR | tm::STR | tm::DICT, tm::ANY, tm::ANY}, Inl::Put},
  {"getinterval", "array|string index count → sub", "The count elements from index, sharing storage.", op_getinterval, 3,
   1, {tm::ARRSTR, tm::INT, tm::INT}},
  {"putinterval", "array1|string1 index array2|string2 →", "Copies the second into the first from index.",
   op_putinterval, 3, 0, {tm::ARRSTR, tm::INT, tm::ARRSTR}},
  {"aload", "array → a0..an-1 array", "Pushes every element, then the array.", op_aload, 1, -1, {tm::ARR}},
  {"astore", "a0..an-1 array → array", "Fills the array from the stack.", op_astore, 1, -1, {tm::ARR}},
  {"[", "→ mark", "Starts an array (pushes a mark).", op_arraystart, 0, 1, {}},
  {"]", "mark a0..an-1 → array", "Makes an array of the values above the mark.", op_arrayend, 0, -1, {}},
  {"concat", "a b → ab", "Joins two strings or two arrays into a new one.", op_concat, 2, 1, {tm::ARRSTR, tm::ARRSTR}},
);
// clang-format on

}  // namespace gml
