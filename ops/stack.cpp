// stack.cpp: operand stack operators: pop exch dup copy index roll clear count mark cleartomark
// counttomark.
#include "opkit.h"

namespace gml {
namespace {

void op_pop(Interp& I) { I.pop(); }
void op_exch(Interp& I) { std::swap(I.top(0), I.top(1)); }
void op_dup(Interp& I) {
  Value v = I.top();
  I.push(v);
}

void op_copy(Interp& I) {
  Value& t = I.top();
  if (t.type == T::Int) {
    int64_t n = t.i;
    if (n < 0) raise(Err::rangecheck, "copy count " + std::to_string(n) + " is negative");
    if (size_t(n) > I.depth() - 1)
      raise(Err::stackunderflow,
            "cannot copy " + std::to_string(n) + " values, the stack has " + std::to_string(I.depth() - 1));
    if (I.depth() - 1 + size_t(n) > I.limits.ostack) raise(Err::stackoverflow);
    I.chargeSteps(uint64_t(n));
    I.pop();
    Value* base = I.stackBase() + I.depth() - size_t(n);
    for (int64_t k = 0; k < n; k++) I.push(base[k]);
    return;
  }
  I.need(2);
  Value& s = I.top(1);
  if (t.type == T::Array && s.type == T::Array) {
    if (s.len > t.len) raise(Err::rangecheck, "destination array is shorter than the source");
    I.chargeSteps(s.len);
    std::copy(s.elems(), s.elems() + s.len, t.elems());
    Value r = t;
    r.len = s.len;
    I.pop(2);
    I.push(r);
  } else if (t.type == T::String && s.type == T::String) {
    if (s.len > t.len) raise(Err::rangecheck, "destination string is shorter than the source");
    I.chargeSteps(s.len / 64);
    std::memmove(t.chars(), s.chars(), s.len);
    Value r = t;
    r.len = s.len;
    I.pop(2);
    I.push(r);
  } else if (t.type == T::Dict && s.type == T::Dict) {
    checkWritable(I, t.dict());
    I.chargeSteps(s.dict()->slots.size());
    for (auto& sl : s.dict()->slots)
      if (sl.key.type != T::Null) I.dictPut(t.dict(), sl.key, sl.val);
    Value r = t;
    I.pop(2);
    I.push(r);
  } else {
    raise(Err::typecheck, std::string("copy takes an integer, or two arrays, strings or dictionaries; got ") +
                              typeWord(s) + " and " + typeWord(t));
  }
}

void op_index(Interp& I) {
  int64_t n = I.top().i;
  if (n < 0) raise(Err::rangecheck, "index " + std::to_string(n) + " is negative");
  if (size_t(n) >= I.depth() - 1)
    raise(Err::stackunderflow,
          "index " + std::to_string(n) + " is below the stack of " + std::to_string(I.depth() - 1));
  I.top() = I.top(size_t(n) + 1);
}

void op_roll(Interp& I) {
  int64_t n = I.top(1).i, j = I.top().i;
  if (n < 0) raise(Err::rangecheck, "roll count " + std::to_string(n) + " is negative");
  if (size_t(n) > I.depth() - 2)
    raise(Err::stackunderflow,
          "cannot roll " + std::to_string(n) + " values, the stack has " + std::to_string(I.depth() - 2));
  I.chargeSteps(uint64_t(n));
  I.pop(2);
  if (n == 0) return;
  j %= n;
  if (j < 0) j += n;
  Value* base = I.stackBase() + I.depth() - size_t(n);
  std::rotate(base, base + (n - j), base + n);
}

void op_clear(Interp& I) { I.truncate(0); }
void op_count(Interp& I) { I.push(Value::Int(int64_t(I.depth()))); }
void op_mark(Interp& I) { I.push(Value::Mark()); }

void op_cleartomark(Interp& I) { I.pop(findMark(I) + 1); }
void op_counttomark(Interp& I) { I.push(Value::Int(int64_t(findMark(I)))); }

}  // namespace

// The scan charges a step per value passed (Interp::chargeSteps): counttomark in a loop that
// grows the stack was quadratic within --max-steps (fuzz_eval: 14 s for 100 000 steps).
size_t findMark(Interp& I, const char* noMark) {
  for (size_t k = 0; k < I.depth(); k++)
    if (I.top(k).type == T::Mark) {
      I.chargeSteps(k);
      return k;
    }
  I.chargeSteps(I.depth());
  raise(Err::unmatchedmark, noMark);
}

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(stackOps, "stack",
  {"pop", "any →", "Discards the top value.", op_pop, 1, 0, {tm::ANY}, Inl::Pop},
  {"exch", "a b → b a", "Swaps the top two values.", op_exch, 2, 2, {tm::ANY, tm::ANY}, Inl::Exch},
  {"dup", "a → a a", "Duplicates the top value.", op_dup, 1, 2, {tm::ANY}, Inl::Dup},
  {"copy", "a1..an n → a1..an a1..an | src dst → dst'",
   "Copies the top n values, or an array, string or dictionary into another.", op_copy, 1, -1, {tm::ANY}},
  {"index", "an..a0 n → an..a0 an", "Pushes a copy of the value n below the top.", op_index, 1, -1, {tm::INT},
   Inl::Index},
  {"roll", "a(n-1)..a0 n j → ...", "Rotates the top n values up by j places.", op_roll, 2, -1, {tm::INT, tm::INT}},
  {"clear", "a1..an →", "Empties the operand stack.", op_clear, 0, -1, {}},
  {"count", "a1..an → a1..an n", "Pushes the number of values on the stack.", op_count, 0, 1, {}},
  {"mark", "→ mark", "Pushes a mark.", op_mark, 0, 1, {}},
  {"cleartomark", "mark a1..an →", "Pops values down to and including the topmost mark.", op_cleartomark, 0, -1, {}},
  {"counttomark", "mark a1..an → mark a1..an n", "Counts the values above the topmost mark.", op_counttomark, 0, -1, {}},
);
// clang-format on

}  // namespace gml
