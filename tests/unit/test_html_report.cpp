// test_html_report.cpp: the self-contained HTML page (html_report.cpp). The page must parse (every
// element closed in order, scripts and styles skipped whole), hold the figures it was given (the
// tables' rows, each picture's bytes, each histogram's counts, the report's JSON, the 3D view's
// meshes and struts) and load nothing from outside; base64 and the escaper against the RFC's
// vectors and a decoder of the test's own; the view's simplification within its budget.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstring>
#include <random>
#include <regex>
#include <set>
#include <string>

#include "html_report.h"
#include "mesh_check.h"
#include "test_meshes.h"

using namespace gk;

namespace {

std::string unbase64(const std::string& s, bool* ok = nullptr) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  bool good = s.size() % 4 == 0;
  for (size_t i = 0; good && i < s.size(); i += 4) {
    int v[4], pad = 0;
    for (int k = 0; k < 4; ++k) {
      v[k] = s[i + k] == '=' && i + 4 == s.size() && k >= 2 ? (pad++, 0) : val(s[i + k]);
      good = good && v[k] >= 0;
    }
    const unsigned w = unsigned(v[0]) << 18 | unsigned(v[1]) << 12 | unsigned(v[2]) << 6 | unsigned(v[3]);
    out += char(w >> 16);
    if (pad < 2) out += char(w >> 8 & 0xff);
    if (pad < 1) out += char(w & 0xff);
  }
  if (ok) *ok = good;
  return out;
}

// Checks that the page's elements nest: each opened one closed in order (void elements and
// self-closing ones stand alone; a script's or style's content is skipped). Returns what is
// wrong, empty when nothing is.
std::string nesting(const std::string& h) {
  static const std::set<std::string> kVoid{"meta", "img", "input", "br", "hr", "link"};
  std::vector<std::string> open;
  size_t i = 0;
  if (h.rfind("<!doctype html>", 0) != 0) return "no doctype first";
  i = h.find('>') + 1;
  while ((i = h.find('<', i)) != std::string::npos) {
    const size_t end = h.find('>', i);
    if (end == std::string::npos) return "a tag never ends";
    const bool closing = h[i + 1] == '/';
    const size_t n0 = i + (closing ? 2 : 1);
    size_t n1 = n0;
    while (n1 < end && (std::isalnum(static_cast<unsigned char>(h[n1])) != 0)) n1++;
    const std::string name = h.substr(n0, n1 - n0);
    if (name.empty()) return "a '<' that opens no tag at " + std::to_string(i);
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes " + (open.empty() ? "nothing" : open.back());
      open.pop_back();
      i = end + 1;
    } else if (kVoid.count(name) || h[end - 1] == '/') {
      i = end + 1;
    } else if (name == "script" || name == "style") {
      const size_t close = h.find("</" + name + ">", end);
      if (close == std::string::npos) return "an unclosed " + name;
      i = close + name.size() + 3;
    } else {
      open.push_back(name);
      i = end + 1;
    }
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

// Every match of a regex's first group, in order.
std::vector<std::string> all(const std::string& s, const std::string& re) {
  std::vector<std::string> out;
  const std::regex r(re);
  for (auto it = std::sregex_iterator(s.begin(), s.end(), r); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

std::string between(const std::string& s, const std::string& a, const std::string& b) {
  const size_t i = s.find(a);
  if (i == std::string::npos) return "";
  const size_t j = s.find(b, i + a.size());
  return j == std::string::npos ? "" : s.substr(i + a.size(), j - i - a.size());
}

template <class T>
std::vector<T> arrayOf(const std::string& b64) {
  const std::string bytes = unbase64(b64);
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

struct Page {
  Mesh cube = testmesh::cube({0, 0, 0}, {2, 3, 4});
  Lines struts{{{0, 0, 0}, {0, 0, 10}, 0.5, 1.5}, {{1, 1, 1}, {1, 1, 1}, 1, 1}, {{0, 0, 0}, {5, 0, 0}, 0, 0}};
  HtmlReportInput in;
  Page() {
    std::mt19937 rng(5);
    in.title = "The <Amphora> & 'co'";
    in.sections = {{"Set", {{"clearance", "1.000 mm"}, {"cell", "10 mm"}}}, {"Fit & finish", {{"removable", "yes"}}}};
    in.tableHead = {"part", "volume mm3", "mass g"};
    in.tableRows = {{"base", "1234.5", "1.6"}, {"summit", "987.0", "1.3"}};
    for (int k = 0; k < 2; ++k) {
      std::string png(200 + 37 * k, '\0');
      for (char& c : png) c = char(rng() & 0xff);
      in.images.push_back({k ? "from above" : "the frame", png});
    }
    in.histograms = {{{3, 0, 7, 12, 1}, 0.5, 2.5, 4, 1.0, "base"}, {{0, 5, 5}, 0, 3, 0, -1, "summit"}};
    in.parts = {{"artefact", {0.9, 0.85, 0.7}, &cube, nullptr, 1, false},
                {"summit", {0.2, 0.5, 0.85}, nullptr, &struts, 0.75, true}};
    in.pull = {0, 0.6, 0.8};
    in.reportJson = R"({"name":"</script><b>x</b>","parts":[1,2,3]})";
    in.threeJs = "/* three */";
    in.orbitJs = "/* orbit */";
  }
};

}  // namespace

TEST_CASE("html report: escaping and base64 against the RFC 4648 vectors and a round trip") {
  CHECK(htmlEscape(R"(a<b>&"c"'d)") == "a&lt;b&gt;&amp;&quot;c&quot;&#39;d");
  CHECK(htmlEscape("plain text, 1.5 mm") == "plain text, 1.5 mm");
  const std::pair<const char*, const char*> rfc[] = {{"", ""},
                                                     {"f", "Zg=="},
                                                     {"fo", "Zm8="},
                                                     {"foo", "Zm9v"},
                                                     {"foob", "Zm9vYg=="},
                                                     {"fooba", "Zm9vYmE="},
                                                     {"foobar", "Zm9vYmFy"}};
  for (auto [plain, coded] : rfc) CHECK(base64(plain, std::strlen(plain)) == coded);
  std::mt19937 rng(9);
  for (size_t n = 0; n < 70; ++n) {
    std::string bytes(n, '\0');
    for (char& c : bytes) c = char(rng() & 0xff);
    bool ok = false;
    CHECK(unbase64(base64(bytes.data(), n), &ok) == bytes);
    CHECK(ok);
  }
  bool ok = true;
  unbase64("Zm9v!", &ok);  // the decoder's control: it refuses what is not base64
  CHECK_FALSE(ok);
}

TEST_CASE("html report: the page parses and holds the tables, pictures, histograms and report given") {
  Page p;
  const std::string h = htmlReport(p.in);
  const std::string why = nesting(h);
  CHECK_MESSAGE(why.empty(), why);
  // the checker's control: a page with an element left open does not pass
  CHECK(nesting(h.substr(0, h.find("</main>"))) != "");
  // the title, escaped, never raw
  const std::string title = htmlEscape(p.in.title);
  CHECK(between(h, "<title>", "</title>") == title);
  CHECK(between(h, "<h1>", "</h1>") == title);
  CHECK(h.find("<Amphora>") == std::string::npos);
  // every section under its heading with its rows
  for (const auto& s : p.in.sections) {
    const std::string table = between(h, "<h2>" + htmlEscape(s.title) + "</h2>\n<table>", "</table>");
    CHECK(all(table, "(<tr>)").size() == s.rows.size());
    for (const auto& [k, v] : s.rows)
      CHECK(table.find("<tr><th>" + k + "</th><td>" + v + "</td></tr>") != std::string::npos);
  }
  // the parts table: a head and one row per part, numbers right-aligned
  const std::string parts = between(h, "<h2>Parts</h2>\n<table>", "</table>");
  CHECK(all(parts, "(<tr>)").size() == p.in.tableRows.size() + 1);
  CHECK(all(parts, "<th>([^<]*)</th>") == p.in.tableHead);
  CHECK(all(parts, "<td class=\"n\">([^<]*)</td>").size() == 4);
  // the pictures, byte for byte, in order, with their captions
  const auto srcs = all(h, "src=\"data:image/png;base64,([A-Za-z0-9+/=]*)\"");
  REQUIRE(srcs.size() == p.in.images.size());
  for (size_t k = 0; k < srcs.size(); ++k) CHECK(unbase64(srcs[k]) == p.in.images[k].second);
  CHECK(all(h, "<img alt=\"([^\"]*)\"") == std::vector<std::string>{"the frame", "from above"});
  // each histogram: one bar per bin holding its count and its range, the marker where it is set
  const auto svgs = all(h, "(<svg[\\s\\S]*?</svg>)");
  REQUIRE(svgs.size() == p.in.histograms.size());
  for (size_t k = 0; k < svgs.size(); ++k) {
    const HtmlHistogram& hist = p.in.histograms[k];
    const auto counts = all(svgs[k], "<title>[-0-9.]+-[-0-9.]+ mm: ([0-9]+)</title>");
    REQUIRE(counts.size() == hist.counts.size());
    for (size_t b = 0; b < counts.size(); ++b) CHECK(std::stod(counts[b]) == hist.counts[b]);
    CHECK(all(svgs[k], "<title>([-0-9.]+)-").front() == std::to_string(hist.lo).substr(0, 4));
    CHECK(all(svgs[k], "-([-0-9.]+) mm: ").back() == std::to_string(hist.hi).substr(0, 4));
    CHECK((svgs[k].find("clearance set") != std::string::npos) == (hist.marker >= hist.lo && hist.marker <= hist.hi));
  }
  // the report's JSON, whole, though it holds "</script>"
  const std::string json = between(h, "<script type=\"application/json\" id=\"report\">", "</script>");
  CHECK(nlohmann::json::parse(json) == nlohmann::json::parse(p.in.reportJson));
  // nothing from outside
  CHECK_FALSE(std::regex_search(h, std::regex(R"((src|href)\s*=\s*["']?(https?:|//))")));
}

TEST_CASE("html report: the 3D view's data are the meshes and struts given, and without three.js no view") {
  Page p;
  const std::string h = htmlReport(p.in);
  CHECK(h.find("<script>\n/* three */\n</script>") != std::string::npos);
  CHECK(h.find("<script>\n/* orbit */\n</script>") != std::string::npos);
  const auto parts = nlohmann::json::parse(between(h, "var PARTS = ", ";\nvar PULL"));
  REQUIRE(parts.size() == 2);
  CHECK(parts[0]["name"] == "artefact");
  CHECK(parts[1]["lifts"] == true);
  CHECK(parts[1]["color"] == "#3380d9");  // 0.2, 0.5, 0.85 of 255, rounded
  const auto& mesh = parts[0]["mesh"];
  CHECK(mesh["triangles"] == p.cube.F.size());
  const auto v = arrayOf<float>(mesh["v"]);
  const auto f = arrayOf<uint32_t>(mesh["f"]);
  REQUIRE(v.size() == 3 * p.cube.V.size());
  REQUIRE(f.size() == 3 * p.cube.F.size());
  for (size_t i = 0; i < p.cube.V.size(); ++i) CHECK(norm(V3(v[3 * i], v[3 * i + 1], v[3 * i + 2]) - p.cube.V[i]) == 0);
  for (size_t i = 0; i < p.cube.F.size(); ++i)
    for (int k = 0; k < 3; ++k) CHECK(f[3 * i + size_t(k)] == p.cube.F[i][size_t(k)]);
  // struts: seven floats each (ends and mean radius), the zero-length one left out, a zero
  // radius replaced by the part's
  const auto s = arrayOf<float>(parts[1]["struts"]);
  REQUIRE(s.size() == 14);
  CHECK(s[5] == 10);
  CHECK(s[6] == doctest::Approx(1.0));
  CHECK(s[10] == 5);
  CHECK(s[13] == doctest::Approx(0.75));
  CHECK(all(h, "var PULL = \\[([^\\]]*)\\]").front() == "0.000000,0.600000,0.800000");
  // no three.js: a note, no viewer, and the page still parses
  p.in.threeJs.clear();
  const std::string bare = htmlReport(p.in);
  CHECK(nesting(bare).empty());
  CHECK(bare.find("var PARTS") == std::string::npos);
  CHECK(bare.find("No 3D view") != std::string::npos);
  CHECK(all(bare, "(<script)").size() == 1);  // the report's JSON only
}

TEST_CASE("html report: the view's simplification stays within its budget and the mesh's box") {
  const Mesh ball = testmesh::icosphere(10, 4);                  // 5120 triangles
  CHECK(simplifyForView(ball, 6000).F.size() == ball.F.size());  // within the budget: as it is
  for (size_t budget : {2000, 500, 50}) {
    CAPTURE(budget);
    const Mesh m = simplifyForView(ball, budget);
    CHECK(m.F.size() <= budget);
    CHECK(m.F.size() > budget / 8);  // simplified, not emptied
    const Box b = ball.bbox(), c = m.bbox();
    for (int k = 0; k < 3; ++k) {
      CHECK(c.min[k] >= b.min[k]);
      CHECK(c.max[k] <= b.max[k]);
    }
    for (const auto& t : m.F) CHECK((t[0] != t[1] && t[1] != t[2] && t[0] != t[2]));
  }
}
