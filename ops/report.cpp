// report.cpp: what scripts need to write reports: writejson (a dictionary or array as JSON,
// by nlohmann-json, atomically), fixed (a number as text with n decimals), pathstem, realtime and warn.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "geomvalues.h"
#include "json_out.h"
#include "mesh_io.h"
#include "report.h"
#include "sandbox.h"

namespace gml {
namespace {

// Reals with 10 significant digits, as the report always had them (gk::jsonNumber).
nlohmann::json jsonReal(double d) { return gk::jsonNumber(d, 10); }

// Reports are shallow: refuse absurd nesting rather than recurse deeply.
nlohmann::json toJson(const Value& v, int depth) {
  if (depth > 64) raise(Err::limitcheck, "JSON nesting deeper than 64");
  switch (v.type) {
    case T::Null:
      return nullptr;
    case T::Bool:
      return v.b;
    case T::Int:
      return v.i;
    case T::Real:
      return jsonReal(v.r);
    case T::String:
      return std::string(v.sv());
    case T::Name:
      return std::string(nameStr(v.name));
    case T::Vec2:
    case T::Vec3: {
      nlohmann::json a = nlohmann::json::array();
      for (int k = 0; k < vdim(v); k++) a.push_back(jsonReal(v.v[k]));
      return a;
    }
    case T::Array: {
      nlohmann::json a = nlohmann::json::array();
      for (uint32_t k = 0; k < v.len; k++) a.push_back(toJson(v.elems()[k], depth + 1));
      return a;
    }
    case T::Dict: {
      nlohmann::json o = nlohmann::json::object();  // keys sorted, as std::map keeps them
      for (auto& s : v.dict()->slots)
        if (s.key.type != T::Null) o[text(s.key)] = toJson(s.val, depth + 1);
      return o;
    }
    default:
      return text(v);
  }
}

void op_writejson(Interp& I) {
  if (I.beforeWrite) I.beforeWrite();
  std::string o = jsonText(I.top(1));
  gk::tick(o.size());
  std::string path(I.top().sv());
  gk::OutputPlace place = sandbox().openWrite(path);
  kernel(Err::ioerror, [&] { gk::writeFileAtomic(path, o, &place); });
  I.pop(2);
}

void op_fixed(Interp& I) {
  double x = I.top(1).num();
  int64_t n = I.top().i;
  if (n < 0 || n > 17) raise(Err::rangecheck, "decimals must be 0 to 17");
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", int(n), x);
  I.pop();
  I.top() = I.newString(b);
}

void op_pathstem(Interp& I) { I.top() = I.newString(std::filesystem::path(std::string(I.top().sv())).stem().string()); }

void op_realtime(Interp& I) {
  using namespace std::chrono;
  I.push(Value::Int(duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count()));
}

void op_warn(Interp& I) {
  I.out.flush();
  std::fprintf(stderr, "gmlrun: warning: %.*s\n", int(I.top().len), I.top().chars());
  I.pop();
}

}  // namespace

std::string jsonText(const Value& v) { return gk::jsonDump(toJson(v, 0), 2) + '\n'; }

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(reportOps, "reports",
  {"writejson", "dict|array path →", "Writes a value as JSON (keys sorted, vectors as lists) via a temporary file.",
   op_writejson, 2, 0, {tm::DICT | tm::ARR, tm::STR}, Cost::Test},
  {"fixed", "num n → string", "The number as text with n decimals.", op_fixed, 2, 1, {tm::NUM, tm::INT}, Cost::Call},
  {"pathstem", "path → string", "The file name without folder and extension.", op_pathstem, 1, 1, {tm::STR}, Cost::Call},
  {"realtime", "→ ms", "Milliseconds on a monotonic clock, for timing.", op_realtime, 0, 1, {}, Cost::Call},
  {"warn", "string →", "Prints a warning line on standard error.", op_warn, 1, 0, {tm::STR}, Cost::Call},
);
// clang-format on

}  // namespace gml
