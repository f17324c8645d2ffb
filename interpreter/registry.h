// registry.h: the operator registry, the single source of truth for every built-in. Each entry
// has a name, a stack effect, operand types, a one-line doc, the C++ body and its traits (cost
// unit or inline code); the dispatcher checks arity and types from it and meters the work of
// geometry operators in their unit, and --ops, `help` and the README reference are printed from it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "value.h"
#include "work.h"

namespace gml {

class Interp;
using OpFn = void (*)(Interp&);

// Type masks: one bit per T, plus a bit for executable arrays (procedures).
constexpr uint32_t bit(T t) { return 1u << unsigned(t); }
constexpr uint32_t PROC_BIT = 1u << 31;
namespace tm {
constexpr uint32_t ANY = 0xffffffffu;
constexpr uint32_t INT = bit(T::Int);
constexpr uint32_t NUM = bit(T::Int) | bit(T::Real);
constexpr uint32_t BOOL = bit(T::Bool);
constexpr uint32_t NAME = bit(T::Name);
constexpr uint32_t STR = bit(T::String);
constexpr uint32_t ARR = bit(T::Array) | PROC_BIT;
constexpr uint32_t PROC = PROC_BIT;
constexpr uint32_t DICT = bit(T::Dict);
constexpr uint32_t VEC = bit(T::Vec2) | bit(T::Vec3);
constexpr uint32_t VEC3 = bit(T::Vec3);
constexpr uint32_t NUMVEC = NUM | VEC;
constexpr uint32_t BOOLINT = BOOL | INT;
constexpr uint32_t STRNAME = STR | NAME;
constexpr uint32_t ARRSTR = ARR | STR;
constexpr uint32_t MESH = bit(T::Mesh);
constexpr uint32_t LINES = bit(T::Lines);
constexpr uint32_t RAY = bit(T::Ray);
constexpr uint32_t PLANE = bit(T::Plane);
constexpr uint32_t BREP = bit(T::Brep);
constexpr uint32_t EDGE = bit(T::Edge);
constexpr uint32_t BALLS = bit(T::Balls);
constexpr uint32_t POINTS = bit(T::Points);
}  // namespace tm

inline uint32_t typeBit(const Value& v) { return (v.type == T::Array && (v.flags & F_EXEC)) ? PROC_BIT : bit(v.type); }

// Operators the execution loop runs inline on their commonest operands (interp_loop.cpp, Interp::loop).
// Any other case goes through callOp and the body in the table, so behaviour is the table's.
enum class Inl : uint8_t {
  None,
  Add,
  Sub,
  Mul,
  Lt,
  Le,
  Gt,
  Ge,
  Eq,
  Ne,
  Dup,
  Exch,
  Pop,
  Index,
  If,
  IfElse,
  Get,
  Put,
  Count
};

using gk::Cost;

// What a row says beyond its operands, as its last element: a geometry operator's cost unit
// (`Cost::Walk`: what a unit of the work its kernels report costs against --max-steps, see
// work.h), or a core operator's inline fast path in the execution loop (`Inl::Add`).
struct OpTraits {
  Cost cost = Cost::Unset;
  Inl inl = Inl::None;
  constexpr OpTraits() = default;
  constexpr OpTraits(Cost c) : cost(c) {}
  constexpr OpTraits(Inl i) : inl(i) {}
};

struct OpDef {
  const char* name;
  const char* effect;  // e.g. "num1 num2 → sum"
  const char* doc;     // one line
  OpFn fn;             // after registration, for a metered row: the dispatcher's meter, which runs body
  int8_t nargs;        // operands the dispatcher checks (top nargs of the stack)
  int8_t nres;         // results it leaves in their place; -1 when it varies
  uint32_t types[4];   // masks for operands 1..nargs, in reading order (1 is deepest)
  OpTraits traits = {};
  const char* family = "";  // set at registration
  OpFn body = nullptr;      // set at registration: the row's own function
  bool anyTypes = false;    // set at registration: every operand may be anything, skip the check
  uint8_t procArgs = 0;     // set at registration: bit k when operand k must be a procedure
  uint32_t fast[4] = {};    // set at registration: types, with procedure widened to array
  uint8_t inl = 0;          // set at registration from traits: read by the loop through Value::aux
};

inline Value Value::Op(const OpDef* op) {
  Value v;
  v.type = T::Op;
  v.op = op;
  v.flags = F_EXEC;
  v.aux = op->inl;
  return v;
}

struct OpTable {
  const char* family;  // "stack", "math", ...
  const OpDef* ops;
  size_t count;
  bool geometry = false;  // set at registration: its rows must declare a cost unit, and are metered
  const OpDef* begin() const { return ops; }
  const OpDef* end() const { return ops + count; }
};

// All operator tables, in the order they are documented (the one list is in registry.cpp).
const std::vector<OpTable>& allOpTables();
const OpDef* findOp(std::string_view name);

// Human words for messages: "a number", "vec3".
std::string maskPhrase(uint32_t mask);
const char* typeWord(const Value& v);
const char* typeWord(T t);
// The type operator's answer: "integertype".
const char* typeName(T t);

// The generated reference: plain text for --ops, Markdown for the README.
std::string opsText();
std::string opsMarkdown();

}  // namespace gml
