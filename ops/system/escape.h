// escape.h: writing text for a format that gives some characters a meaning: each character the
// table names is written as its replacement, the rest as they are (HTML, Markdown cells, JSON in
// a script element; GML's own string escapes are in interpreter/value.h).
#pragma once
#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>

namespace gk {

struct Escape {
  char c;
  const char* as;
};

inline std::string escaped(std::string_view s, std::initializer_list<Escape> table) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    const Escape* e = std::find_if(table.begin(), table.end(), [c](const Escape& x) { return x.c == c; });
    if (e != table.end())
      o += e->as;
    else
      o += c;
  }
  return o;
}

// Text or an attribute value in HTML or XML (the report page, the 3MF model).
inline std::string markupEscaped(std::string_view s) {
  return escaped(s, {{'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&#39;"}});
}

}  // namespace gk
