// test_interp.cpp: unit tests of the machine: the reader, the loop's limits, errors leaving
// operands in place, the registry's consistency, dictionaries and the garbage collector.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "interp.h"
#include "names.h"

using namespace gml;

namespace {

// Runs code and returns the operand stack as == text, bottom first, space-separated.
std::string stackAfter(Interp& I, const std::string& code, RunResult* res = nullptr) {
  RunResult r = I.runSource(code, "test");
  if (res) *res = r;
  std::string s;
  for (size_t k = 0; k < I.depth(); k++) {
    if (k) s += ' ';
    s += repr(I.stackBase()[k]);
  }
  return s;
}

// Each program run on an empty stack leaves the stack given (as == text, bottom first).
void checkStacks(Interp& I, std::initializer_list<std::pair<const char*, const char*>> cases) {
  for (const auto& [code, stack] : cases) {
    CAPTURE(code);
    I.truncate(0);
    CHECK(stackAfter(I, code) == stack);
  }
}

}  // namespace

TEST_CASE("interp: arithmetic, vectors and registers") {
  Interp I;
  checkStacks(I, {{"1 2 add 2.5 mul", "7.5"},
                  {"(1,2,3) (1,1,1) add 2 mul", "(4,6,8)"},
                  {"(1,2,3) (4,5,6) mul", "32.0"},
                  {"{usereg 5 !x {:x 1 add !x} 7 !x exec :x} exec", "8"},
                  {"9223372036854775807 1 add type", "realtype"}});
}

TEST_CASE("interp: the reader keeps positions and rejects ( strings") {
  Interp I;
  RunResult r;
  stackAfter(I, "1 2\n  3 \"x\" add", &r);
  CHECK_FALSE(r.ok);
  CHECK(r.err == Err::typecheck);
  CHECK(r.message.find("test:2:9: typecheck in 'add'") == 0);
  CHECK(I.depth() == 4);  // 1 2 3 "x": the failing add consumed nothing
  I.truncate(0);
  stackAfter(I, "(hello world)", &r);
  CHECK(r.err == Err::syntaxerror);
  CHECK(r.message.find("double quotes") != std::string::npos);
}

TEST_CASE("interp: deep nesting and deep recursion do not crash") {
  Interp I;
  std::string deep(200000, '{');
  RunResult r;
  stackAfter(I, deep, &r);
  CHECK(r.err == Err::syntaxerror);  // unterminated, reported, no stack overflow in C++
  I.truncate(0);
  std::string nested = std::string(100000, '{') + std::string(100000, '}');
  stackAfter(I, nested + " pop", &r);
  CHECK(r.ok);
  stackAfter(I, "/f {f 1 pop} def f", &r);
  CHECK(r.err == Err::execstackoverflow);
  CHECK(I.estack.size() == 0);
  I.truncate(0);
  // A tail call takes no stack: a million-deep tail recursion finishes.
  stackAfter(I, "/n 0 def /g {/n n 1 add def n 1000000 lt {g} if} def g n", &r);
  CHECK(r.ok);
  CHECK(I.top().i == 1000000);
}

TEST_CASE("interp: every operator checks arity and types before it runs, leaving the stack") {
  Interp I;
  std::set<std::string> seen;
  for (const OpTable& t : allOpTables()) {
    for (size_t k = 0; k < t.count; k++) {
      const OpDef& op = t.ops[k];
      CHECK_MESSAGE(seen.insert(op.name).second, "duplicate operator ", std::string(op.name));
      CHECK_MESSAGE(std::string(op.effect).size() > 0, std::string(op.name));
      CHECK_MESSAGE(std::string(op.doc).size() > 5, std::string(op.name));
      CHECK(op.nargs >= 0);
      CHECK(op.nargs <= 4);
      if (op.nargs == 0) continue;
      // Too few operands: stackunderflow, nothing popped.
      I.truncate(0);
      for (int a = 0; a < op.nargs - 1; a++) I.push(Value::Int(1));
      RunResult r = I.runValue(Value::Op(&op));
      CHECK_MESSAGE(r.err == Err::stackunderflow, std::string(op.name));
      CHECK_MESSAGE(I.depth() == size_t(op.nargs - 1), std::string(op.name));
      // A mark where the op wants something else: typecheck, operands untouched.
      bool takesMark = false;
      for (int a = 0; a < op.nargs; a++) takesMark |= (op.types[a] & bit(T::Mark)) != 0;
      if (takesMark) continue;
      I.truncate(0);
      I.push(Value::Int(-7));
      for (int a = 0; a < op.nargs; a++) I.push(Value::Mark());
      r = I.runValue(Value::Op(&op));
      CHECK_MESSAGE(r.err == Err::typecheck, std::string(op.name));
      CHECK_MESSAGE(I.depth() == size_t(op.nargs + 1), std::string(op.name));
      CHECK_MESSAGE(I.stackBase()[0].i == -7, std::string(op.name));
    }
  }
  CHECK(seen.size() > 100);
}

TEST_CASE("interp: dictionaries grow and keep every key") {
  Interp I;
  Value d = I.newDict(1);
  for (int k = 0; k < 5000; k++) d.dict()->put(Value::Int(k), Value::Int(k * 2));
  for (int k = 0; k < 5000; k += 7) {
    std::string key = std::to_string(k);
    key.insert(0, 1, 'n');
    d.dict()->put(Value::Name(intern(key)), Value::Int(k));
  }
  CHECK(d.dict()->count == 5000 + 715);
  for (int k = 0; k < 5000; k++) {
    Value* v = d.dict()->find(Value::Int(k));
    REQUIRE(v);
    CHECK(v->i == k * 2);
  }
  CHECK(d.dict()->remove(Value::Int(10)));
  CHECK_FALSE(d.dict()->find(Value::Int(10)));
  CHECK(d.dict()->find(Value::Int(11)));
  // Strings and integral reals are normalised: (abc) and /abc, 2.0 and 2 are one key.
  CHECK(normKey(Value::Real(2.0)).type == T::Int);
  CHECK(normKey(I.newString("abc")).type == T::Name);
}

TEST_CASE("interp: the collector frees garbage and keeps what is reachable") {
  Interp I;
  RunResult r;
  stackAfter(I, "/keep [1 2 3] def 0 1 200000 {pop 100 string pop} for", &r);
  CHECK(r.ok);
  I.collectGarbage();
  size_t live = I.heap.objects();
  CHECK(live < 2000);  // 200000 strings were made; nearly all are gone
  stackAfter(I, "keep 2 get", &r);
  CHECK(r.ok);
  CHECK(I.top().i == 3);
}

TEST_CASE("interp: stopped catches errors and $error names them") {
  Interp I;
  checkStacks(I, {{"{1 \"a\" add} stopped $error /errorname get", "1 \"a\" true /typecheck"},
                  {"{1 2 3 stop 4} stopped", "1 2 3 true"},
                  {"1 1 10 {dup 3 eq {exit} if} for", "1 2 3"}});
}
