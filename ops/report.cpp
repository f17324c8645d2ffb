// report.cpp: what scripts need to write reports: writejson (a dictionary or array as JSON,
// atomically), fixed (a number as text with n decimals), pathstem, realtime and warn.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "geomvalues.h"
#include "mesh_io.h"
#include "report.h"
#include "sandbox.h"

namespace gml {
namespace {

void jsonString(std::string& o, std::string_view s) {
  o += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (c < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += char(c);
        }
    }
  }
  o += '"';
}

void jsonNumber(std::string& o, double d) {
  if (!std::isfinite(d)) { o += "null"; return; }
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", d);
  o += b;
}

// Iterative depth limit: reports are shallow; refuse absurd nesting rather than recurse deeply.
void toJson(std::string& o, const Value& v, int depth, int indent) {
  if (depth > 64) raise(Err::limitcheck, "JSON nesting deeper than 64");
  std::string pad(size_t(indent) * 2, ' ');
  switch (v.type) {
    case T::Null: o += "null"; return;
    case T::Bool: o += v.b ? "true" : "false"; return;
    case T::Int: o += std::to_string(v.i); return;
    case T::Real: jsonNumber(o, v.r); return;
    case T::String: jsonString(o, v.sv()); return;
    case T::Name: jsonString(o, nameStr(v.name)); return;
    case T::Vec2:
    case T::Vec3: {
      o += '[';
      for (int k = 0; k < vdim(v); k++) {
        if (k) o += ", ";
        jsonNumber(o, v.v[k]);
      }
      o += ']';
      return;
    }
    case T::Array: {
      if (v.len == 0) { o += "[]"; return; }
      o += "[\n";
      for (uint32_t k = 0; k < v.len; k++) {
        o += pad + "  ";
        toJson(o, v.elems()[k], depth + 1, indent + 1);
        o += k + 1 < v.len ? ",\n" : "\n";
      }
      o += pad + "]";
      return;
    }
    case T::Dict: {
      std::vector<std::pair<std::string, Value>> items;
      for (auto& s : v.dict()->slots)
        if (s.key.type != T::Null) items.emplace_back(text(s.key), s.val);
      std::sort(items.begin(), items.end(), [](auto& a, auto& b) { return a.first < b.first; });
      if (items.empty()) { o += "{}"; return; }
      o += "{\n";
      for (size_t k = 0; k < items.size(); k++) {
        o += pad + "  ";
        jsonString(o, items[k].first);
        o += ": ";
        toJson(o, items[k].second, depth + 1, indent + 1);
        o += k + 1 < items.size() ? ",\n" : "\n";
      }
      o += pad + "}";
      return;
    }
    default: jsonString(o, text(v)); return;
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

std::string jsonText(const Value& v) {
  std::string o;
  toJson(o, v, 0, 0);
  o += '\n';
  return o;
}

GML_TABLE(reportOps, "reports",
  {"writejson", "dict|array path →", "Writes a value as JSON (keys sorted, vectors as lists) via a temporary file.", op_writejson, 2, 0, {tm::DICT | tm::ARR, tm::STR}, Cost::Test},
  {"fixed", "num n → string", "The number as text with n decimals.", op_fixed, 2, 1, {tm::NUM, tm::INT}, Cost::Call},
  {"pathstem", "path → string", "The file name without folder and extension.", op_pathstem, 1, 1, {tm::STR}, Cost::Call},
  {"realtime", "→ ms", "Milliseconds on a monotonic clock, for timing.", op_realtime, 0, 1, {}, Cost::Call},
  {"warn", "string →", "Prints a warning line on standard error.", op_warn, 1, 0, {tm::STR}, Cost::Call},
);

}  // namespace gml
