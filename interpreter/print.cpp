// print.cpp: how values print. `==` writes a value so that it reads back (repr); `=` and `cvs`
// write text, with --nostringval-- for composites as Ghostscript does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "interp.h"
#include "names.h"
#include "registry.h"

namespace gml {

void formatReal(std::string& out, double r) {
  char buf[40];
  if (std::isnan(r)) {
    out += "nan";
    return;
  }
  if (std::isinf(r)) {
    out += r > 0 ? "inf" : "-inf";
    return;
  }
  if (r == 0) r = 0;  // -0.0 prints as 0.0, as in Ghostscript
  if (r == std::floor(r) && std::fabs(r) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.1f", r);
  } else {
    std::snprintf(buf, sizeof buf, "%.12g", r);
    bool plain = true;
    for (char* c = buf; *c; c++)
      if (*c == '.' || *c == 'e' || *c == 'n' || *c == 'i') plain = false;
    if (plain) {  // 12 digits would make a fraction look integral: print all it needs
      std::snprintf(buf, sizeof buf, "%.17g", r);
      out += buf;
      if (!std::strchr(buf, '.') && !std::strchr(buf, 'e')) out += ".0";
      return;
    }
  }
  out += buf;
}

static void formatComponent(std::string& out, double r) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", r);
  out += buf;
}

static void writeVec(std::string& out, const Value& v) {
  out += '(';
  int n = v.type == T::Vec2 ? 2 : 3;
  for (int i = 0; i < n; i++) {
    if (i) out += ',';
    formatComponent(out, v.v[i]);
  }
  out += ')';
}

static void writeQuoted(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    const auto* e = std::find_if(std::begin(kStringEscapes), std::end(kStringEscapes),
                                 [c](const StringEscape& k) { return k.c == c; });
    if (e == std::end(kStringEscapes)) {
      out += c;
    } else {
      out += '\\';
      out += e->letter;
    }
  }
  out += '"';
}

std::string describeEdge(const Value& v);  // ops/brep.cpp

static bool writeSimple(std::string& out, const Value& v) {
  switch (v.type) {
    case T::Null:
      out += "null";
      return true;
    case T::Int:
      out += std::to_string(v.i);
      return true;
    case T::Real:
      formatReal(out, v.r);
      return true;
    case T::Bool:
      out += v.b ? "true" : "false";
      return true;
    case T::Vec2:
    case T::Vec3:
      writeVec(out, v);
      return true;
    case T::Mesh:
    case T::Lines:
    case T::Balls:
    case T::Points:
    case T::Ray:
    case T::Plane:
    case T::Brep:
      out += v.ref.obj->describe();
      return true;
    case T::Edge:
      out += describeEdge(v);
      return true;
    default:
      return false;
  }
}

void writeRepr(std::string& out, const Value& v, int depth) {
  if (writeSimple(out, v)) return;
  switch (v.type) {
    case T::Mark:
      out += "-mark-";
      return;
    case T::Name:
      if (!(v.flags & F_EXEC)) out += '/';
      out += nameStr(v.name);
      return;
    case T::Op:
      out += "--";
      out += v.op->name;
      out += "--";
      return;
    case T::String:
      writeQuoted(out, v.sv());
      return;
    case T::Dict:
      out += "-dict-";
      return;
    case T::RegLoad:
      out += v.aux ? ';' : ':';
      out += nameStr(v.name);
      return;
    case T::RegStore:
      out += '!';
      out += nameStr(v.name);
      return;
    case T::Path:
      for (uint32_t k : static_cast<const PathObj*>(v.ref.obj)->keys) {
        out += '.';
        out += nameStr(k);
      }
      return;
    case T::Array: {
      bool ex = v.flags & F_EXEC;
      if (depth > 50) {
        out += ex ? "{...}" : "[...]";
        return;
      }
      out += ex ? '{' : '[';
      const Value* e = v.elems();
      for (uint32_t i = 0; i < v.len; i++) {
        if (i) out += ' ';
        writeRepr(out, e[i], depth + 1);
      }
      out += ex ? '}' : ']';
      return;
    }
    default:
      out += "-?-";
      return;
  }
}

void writeText(std::string& out, const Value& v) {
  if (v.type == T::Null) {
    out += "--nostringval--";
    return;
  }  // as Ghostscript's = and cvs
  if (writeSimple(out, v)) return;
  switch (v.type) {
    case T::String:
      out += v.sv();
      return;
    case T::Name:
      out += nameStr(v.name);
      return;
    case T::Op:
      out += v.op->name;
      return;
    default:
      out += "--nostringval--";
      return;
  }
}

std::string repr(const Value& v) {
  std::string s;
  writeRepr(s, v);
  return s;
}
std::string text(const Value& v) {
  std::string s;
  writeText(s, v);
  return s;
}

}  // namespace gml
