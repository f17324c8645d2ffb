// cli.cpp: -D parameter values and the check that every -D names a declared parameter.
#include "cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "names.h"

namespace gml {

bool numberShaped(const std::string& t) {
  if (t.empty() || t.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  if (t.find_first_of("0123456789") == std::string::npos) return false;
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  return *end == '\0';
}

bool parseParamValue(Interp& I, const std::string& text, Value& out, std::string& err) {
  if (text == "true" || text == "false") {
    out = Value::Bool(text == "true");
    return true;
  }
  // 1e400 (or 400 digits) is no number a double holds: kept as its text, which `default` refuses
  // for any parameter but a string one (Ghostscript's reader gives limitcheck).
  if (parseNumber(text, out) && (out.type == T::Int || std::isfinite(out.r))) return true;
  if (!text.empty() && (text[0] == '(' || text[0] == '"')) {
    SourceObj src;
    src.text = text;
    SrcPos pos;
    try {
      Value v;
      if (!I.readObject(src, v, pos)) {
        err = "empty value";
        return false;
      }
      Value rest;
      if (I.readObject(src, rest, pos)) {
        err = "give one value";
        return false;
      }
      if (!(v.isVec() || v.type == T::String)) {
        err = "not a value";
        return false;
      }
      out = v;
      return true;
    } catch (const Error& e) {
      err = e.msg;
      return false;
    }
  }
  out = I.newString(text);  // a bare word such as cm or auto
  return true;
}

std::string helpOverview() {
  std::string s = "help NAME shows an operator's stack effect and doc. Operator families:\n";
  for (auto& t : allOpTables()) {
    s += "  " + std::string(t.family) + ":";
    for (size_t i = 0; i < t.count; i++) s += std::string(" ") + t.ops[i].name;
    s += "\n";
  }
  return s;
}

int checkParams(Interp& I, const std::vector<std::pair<std::string, std::string>>& defines, bool exitNow) {
  for (auto& d : defines) {
    uint32_t id = intern(d.first);
    if (std::find(I.declaredParams.begin(), I.declaredParams.end(), id) != I.declaredParams.end()) continue;
    std::string known;
    for (uint32_t k : I.declaredParams) known += (known.empty() ? "" : ", ") + std::string(nameStr(k));
    I.out.flush();
    std::fprintf(stderr, "gmlrun: unknown parameter '%s' (-D %s=%s); the script's parameters are: %s\n",
                 d.first.c_str(), d.first.c_str(), d.second.c_str(), known.empty() ? "(none)" : known.c_str());
    if (exitNow) std::exit(2);
    return 2;
  }
  return 0;
}

}  // namespace gml
