// types.cpp: type and attribute operators: type cvlit cvx xcheck cvn cvs length null.
#include "geomvalues.h"

namespace gml {
namespace {

void op_type(Interp& I) { I.top() = Value::Name(intern(typeName(I.top().type)), true); }
void op_cvlit(Interp& I) { I.top().flags &= uint8_t(~F_EXEC); }
void op_cvx(Interp& I) { I.top().flags |= F_EXEC; }
void op_xcheck(Interp& I) { I.top() = Value::Bool(I.top().exec()); }

void op_cvn(Interp& I) {
  Value& s = I.top();
  s = Value::Name(internLimited(s.sv()), s.exec());
  I.noteNames();
}

void op_cvs(Interp& I) {
  Value& dst = I.top();
  std::string t = text(I.top(1));
  if (t.size() > dst.len)
    raise(Err::rangecheck,
          "the text needs " + std::to_string(t.size()) + " characters, the string has " + std::to_string(dst.len));
  std::memcpy(dst.chars(), t.data(), t.size());
  Value r = dst;
  r.len = uint32_t(t.size());
  I.pop(2);
  I.push(r);
}

void op_length(Interp& I) {
  Value& v = I.top();
  int64_t n;
  switch (v.type) {
    case T::Dict:
      n = v.dict()->count;
      break;
    case T::Name:
      n = int64_t(nameStr(v.name).size());
      break;
    case T::Lines:
      n = int64_t(linesOf(v)->lines.size());
      break;
    case T::Balls:
      n = int64_t(ballsOf(v).size());
      break;
    case T::Points:
      n = int64_t(pointsOf(v).size());
      break;
    case T::Mesh:
      n = int64_t(meshOf(v)->mesh.F.size());
      break;
    default:
      n = v.len;
  }
  v = Value::Int(n);
}

void op_null(Interp& I) { I.push(Value::Null()); }

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(typeOps, "types",
  {"type", "any → name", "The type of a value as a name: integertype, realtype, vec3type, meshtype...", op_type, 1, 1,
   {tm::ANY}},
  {"cvlit", "any → any", "Makes a value literal: a procedure becomes an array, a name becomes /name.", op_cvlit, 1, 1,
   {tm::ANY}},
  {"cvx", "any → any", "Makes a value executable: an array becomes a procedure.", op_cvx, 1, 1, {tm::ANY}},
  {"xcheck", "any → bool", "Whether a value is executable.", op_xcheck, 1, 1, {tm::ANY}},
  {"cvn", "string → name", "Converts a string to a name.", op_cvn, 1, 1, {tm::STR}},
  {"cvs", "any string → substring", "Writes the text form of any into string; returns the part used.", op_cvs, 2, 1,
   {tm::ANY, tm::STR}},
  {"length", "array|string|dict|name|lines|balls|points|mesh → int",
   "Number of elements, characters, entries, segments, balls, points or triangles.", op_length, 1, 1,
   {tm::ARR | tm::STR | tm::DICT | tm::NAME | tm::LINES | tm::BALLS | tm::POINTS | tm::MESH}},
  {"null", "→ null", "Pushes the null object.", op_null, 0, 1, {}},
);
// clang-format on

}  // namespace gml
