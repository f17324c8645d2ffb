// json_out.h: what the JSON gmlrun writes (the report, glTF's JSON, the HTML report's data) has
// in common on top of nlohmann-json: numbers rounded to a number of significant digits, written
// as printf's %.Ng writes them, and text that stays valid JSON whatever bytes a string holds.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

namespace gk {

// x rounded to `digits` significant digits; non-finite: null. nlohmann-json writes a double by
// its shortest round trip, which for a value of at most `digits` digits is those digits, with
// %g's choice between fixed and exponent; an integral value is stored as an integer, so that it
// is written "2" as %g does, not "2.0". (Two cases differ from %g: -0 is written 0, and an
// integral value of 10^digits or more is written in full.)
template <class Json = nlohmann::json>
Json jsonNumber(double x, int digits) {
  if (!std::isfinite(x)) return nullptr;
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  const double r = std::strtod(b, nullptr);
  if (r == std::trunc(r) && std::fabs(r) < std::pow(10.0, digits)) return static_cast<int64_t>(r);
  return r;
}

// The text of j: compact (indent < 0) or indented; bytes that are not UTF-8 become U+FFFD.
template <class Json>
std::string jsonDump(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace gk
