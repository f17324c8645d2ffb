// htmlreport.cpp: the report operators for people rather than programs: htmlreport (one
// self-contained HTML page: tables, pictures, a histogram, a 3D view) and distancehist.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "geomvalues.h"
#include "html_report.h"
#include "mesh_io.h"
#include "parallel.h"
#include "report.h"
#include "safefs.h"
#include "sandbox.h"

#ifndef GMLRUN_VIEWER_DIR
#define GMLRUN_VIEWER_DIR ""
#endif

namespace gml {
namespace {

const Value* field(const Value& dict, const char* key) {
  if (dict.type != T::Dict) return nullptr;
  return dict.dict()->findName(intern(key));
}

// dict "a.b.c" -> the value, or null when a step is missing
const Value* path(const Value& dict, std::initializer_list<const char*> keys) {
  const Value* v = &dict;
  for (const char* k : keys) {
    v = field(*v, k);
    if (!v) return nullptr;
  }
  return v;
}

std::string show(const Value* v, int decimals = 3) {
  if (!v) return "-";
  switch (v->type) {
    case T::Real: {
      char b[64];
      std::snprintf(b, sizeof b, "%.*f", decimals, v->r);
      return b;
    }
    case T::Bool:
      return v->b ? "yes" : "no";
    case T::String:
      return gk::htmlEscape(std::string(v->sv()));
    case T::Vec3: {
      char b[96];
      std::snprintf(b, sizeof b, "(%.*f, %.*f, %.*f)", decimals > 2 ? 2 : decimals, v->v[0],
                    decimals > 2 ? 2 : decimals, v->v[1], decimals > 2 ? 2 : decimals, v->v[2]);
      return b;
    }
    case T::Array: {
      std::string o = "[";
      for (uint32_t k = 0; k < v->len && k < 16; ++k) {
        if (k) o += ' ';
        o += show(&v->elems()[k], decimals);
      }
      return o + (v->len > 16 ? " ...]" : "]");
    }
    default:
      return gk::htmlEscape(text(*v));
  }
}

std::string yesNo(const Value* v) {
  if (!v || v->type != T::Bool) return "-";
  return v->b ? "<span class=\"good\">yes</span>" : "<span class=\"bad\">NO</span>";
}

std::string readAll(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The viewer's two sources, from the copy of three.js the build installed (GMLRUN_VIEWER_DIR,
// or the environment's, for an installed gmlrun). Not a script's file: the sandbox is not asked.
void viewerSources(std::string& three, std::string& orbit) {
  const char* env = std::getenv("GMLRUN_VIEWER_DIR");
  const std::string dir = env && *env ? env : GMLRUN_VIEWER_DIR;
  if (dir.empty()) return;
  three = readAll(dir + "/build/three.min.js");
  orbit = readAll(dir + "/examples/js/controls/OrbitControls.js");
  // A "</script" inside would end the inline script early.
  for (std::string* s : {&three, &orbit}) {
    for (size_t k = s->find("</script"); k != std::string::npos; k = s->find("</script", k + 2))
      s->replace(k, 2, "<\\/");
  }
}

gk::V3 colorOf(const Value& v) { return v.type == T::Vec3 ? gk::V3{v.v[0], v.v[1], v.v[2]} : gk::V3{0.8, 0.8, 0.8}; }

// dict path htmlreport: see the table's doc, and scripts/lib/frame.gml's write stage.
void op_htmlreport(Interp& I) {
  if (I.beforeWrite) I.beforeWrite();
  const Value& d = I.top(1);
  const std::string out(I.top().sv());
  gk::OutputPlace place = sandbox().openWrite(out);
  gk::HtmlReportInput in;
  const Value* title = field(d, "title");
  in.title = title && title->type == T::String ? std::string(title->sv()) : "gmlrun frame report";
  const Value* rep = field(d, "report");
  if (rep && rep->type == T::Dict) {
    in.reportJson = jsonText(*rep);
    // the parts table
    in.tableHead = {"part",   "file", "triangles", "volume mm³", "fill %",
                    "mass g", "cost", "removable", "pieces",     "past the plane mm"};
    if (const Value* parts = field(*rep, "parts"); parts && parts->type == T::Array) {
      for (uint32_t k = 0; k < parts->len; ++k) {
        const Value& p = parts->elems()[k];
        const Value* fill = field(p, "fill_fraction");
        const Value* pieces = path(p, {"solid", "pieces"});
        std::string file = show(field(p, "file"));
        if (size_t s = file.find_last_of('/'); s != std::string::npos) file = file.substr(s + 1);
        std::string fillPct = "-";
        if (fill && fill->type == T::Real) {
          char b[32];
          std::snprintf(b, sizeof b, "%.2f", fill->r * 100);
          fillPct = b;
        }
        in.tableRows.push_back({show(field(p, "name")), file, show(field(p, "triangles")),
                                show(field(p, "volume_mm3"), 0), fillPct, show(field(p, "mass_g"), 2),
                                show(field(p, "cost"), 2), yesNo(field(p, "removable")), pieces ? show(pieces) : "1",
                                show(field(p, "past_plane_mm"), 3)});
      }
    }
    gk::HtmlSection fit{"Fit", {}};
    fit.rows.push_back({"clearance measured", show(field(*rep, "min_clearance_mm")) + " mm"});
    fit.rows.push_back({"clearance guaranteed", yesNo(field(*rep, "clearance_guaranteed")) + " (lower bound " +
                                                    show(field(*rep, "clearance_lower_bound_mm")) + " mm; set " +
                                                    show(path(*rep, {"parameters", "clearance"})) + " mm)"});
    if (const Value* parts = field(*rep, "parts"); parts && parts->type == T::Array)
      for (uint32_t k = 0; k < parts->len; ++k)
        fit.rows.push_back({"removable: " + show(field(parts->elems()[k], "name")),
                            yesNo(field(parts->elems()[k], "removable")) + " (" +
                                show(field(parts->elems()[k], "blocked_vertices")) + " artefact vertices blocked)"});
    if (const Value* ov = field(*rep, "halves_overlap_mm3")) fit.rows.push_back({"halves overlap", show(ov) + " mm³"});
    fit.rows.push_back({"parting plane", "normal " + show(path(*rep, {"split", "normal"})) + " through " +
                                             show(path(*rep, {"split", "point"})) + " (" +
                                             show(path(*rep, {"split", "axis"})) + " at " +
                                             show(path(*rep, {"split", "at"}), 2) + ")"});
    fit.rows.push_back({"support", show(path(*rep, {"support", "support_mm"}), 0) + " mm of strut within " +
                                       show(path(*rep, {"support", "reach_mm"}), 2) + " mm of the artefact"});
    in.sections.push_back(fit);
    gk::HtmlSection art{"Artefact", {}};
    art.rows.push_back({"file", show(path(*rep, {"artefact", "path"}))});
    art.rows.push_back({"triangles", show(path(*rep, {"artefact", "triangles"}))});
    art.rows.push_back({"bounding box, mm", show(path(*rep, {"artefact", "bbox_mm"}))});
    in.sections.push_back(art);
    if (const Value* params = field(*rep, "parameters"); params && params->type == T::Dict) {
      gk::HtmlSection ps{"Parameters", {}};
      std::vector<std::pair<std::string, std::string>> rows;
      for (auto& s : params->dict()->slots)
        if (s.key.type != T::Null) rows.push_back({gk::htmlEscape(text(s.key)), show(&s.val)});
      std::sort(rows.begin(), rows.end());
      ps.rows = rows;
      in.sections.push_back(ps);
    }
  }
  if (const Value* imgs = field(d, "images"); imgs && imgs->type == T::Array) {
    for (uint32_t k = 0; k < imgs->len; ++k) {
      const Value& e = imgs->elems()[k];
      if (e.type != T::Array || e.len != 2 || e.elems()[0].type != T::String || e.elems()[1].type != T::String)
        raise(Err::typecheck, "each image is [caption path]");
      const std::string file(e.elems()[1].sv());
      // opened through the sandbox (no check-then-open), a regular file only
      gk::InputFile f = sandbox().openRead(file);
      std::string png(size_t(std::min<uint64_t>(f.size, 64u << 20)), '\0');
      size_t got = 0;
      if (!gk::readAll(f.fd.get(), png.data(), png.size(), got)) raise(Err::ioerror, "cannot read '" + file + "'");
      png.resize(got);
      if (png.size() < 8 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
        raise(Err::ioerror, "'" + file + "' is not a PNG file");
      in.images.push_back({std::string(e.elems()[0].sv()), std::move(png)});
    }
  }
  if (const Value* hs = field(d, "histograms"); hs && hs->type == T::Array) {
    for (uint32_t k = 0; k < hs->len; ++k) {
      const Value& h = hs->elems()[k];
      const Value* counts = field(h, "counts");
      if (!counts || counts->type != T::Array) raise(Err::typecheck, "a histogram is a dictionary from distancehist");
      gk::HtmlHistogram g;
      for (uint32_t i = 0; i < counts->len; ++i) g.counts.push_back(counts->elems()[i].num());
      if (const Value* v = field(h, "lo")) g.lo = v->num();
      if (const Value* v = field(h, "hi")) g.hi = v->num();
      if (const Value* v = field(h, "beyond")) g.beyond = v->num();
      if (const Value* v = field(h, "marker")) g.marker = v->num();
      if (const Value* v = field(h, "caption"); v && v->type == T::String) g.caption = std::string(v->sv());
      if (!(g.hi > g.lo)) raise(Err::rangecheck, "a histogram needs hi > lo");
      in.histograms.push_back(g);
    }
  }
  std::vector<std::string> lifts;
  if (const Value* l = field(d, "lift"); l && l->type == T::Array)
    for (uint32_t k = 0; k < l->len; ++k)
      if (l->elems()[k].type == T::String) lifts.emplace_back(l->elems()[k].sv());
  double radius = 1;
  if (const Value* r = field(d, "radius"); r && (r->type == T::Real || r->type == T::Int)) radius = r->num();
  if (const Value* sc = field(d, "scene"); sc && sc->type == T::Array) {
    for (uint32_t k = 0; k < sc->len; ++k) {
      const Value& p = sc->elems()[k];
      if (p.type != T::Array || p.len < 2 || p.elems()[0].type != T::String ||
          (p.elems()[1].type != T::Mesh && p.elems()[1].type != T::Lines))
        raise(Err::typecheck, "each scene part is [name mesh|lines (r,g,b)]");
      gk::HtmlPart part;
      part.name = std::string(p.elems()[0].sv());
      if (p.elems()[1].type == T::Mesh)
        part.mesh = &meshOf(p.elems()[1])->mesh;
      else
        part.lines = &linesOf(p.elems()[1])->lines;
      if (p.len > 2) part.color = colorOf(p.elems()[2]);
      part.radius = radius;
      part.lifts = std::find(lifts.begin(), lifts.end(), part.name) != lifts.end();
      gk::tick(Cost::Probe,
               part.mesh ? part.mesh->V.size() + part.mesh->F.size() : part.lines->size());  // encoded into the page
      in.parts.push_back(part);
    }
  }
  if (const Value* pull = field(d, "pull"); pull && pull->type == T::Vec3) in.pull = toV3(*pull);
  viewerSources(in.threeJs, in.orbitJs);
  const std::string page = gk::htmlReport(in);
  gk::tick(page.size());
  kernel(Err::ioerror, [&] { gk::writeFileAtomic(out, page, &place); });
  I.pop(2);
}

// part artefact bins hi distancehist -> dict: the distance from the part's vertices (at most
// 20000, evenly spaced through the list) to the artefact's surface, binned on [0, hi].
void op_distancehist(Interp& I) {
  const int64_t bins = I.top(1).type == T::Int ? I.top(1).i : -1;
  const double hi = I.top().num();
  if (bins < 1 || bins > 1000) raise(Err::rangecheck, "bins must be 1 to 1000");
  if (!(hi > 0) || !std::isfinite(hi)) raise(Err::rangecheck, "hi must be a positive number of mm");
  const gk::Scene& sc = sceneOf(I, I.top(2));
  const gk::Mesh& part = meshOf(I.top(3))->mesh;
  const size_t n = std::min<size_t>(part.V.size(), 20000);
  gk::tick(Cost::Item, n);
  std::vector<double> dist(n);
  gk::parallelFor(n, 256, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; ++k) dist[k] = sc.distance(part.V[k * part.V.size() / n], hi);
  });
  std::vector<double> counts(size_t(bins), 0.0);
  double beyond = 0, lo = INFINITY;
  for (double x : dist) {
    lo = std::min(lo, x);
    if (x >= hi)
      beyond += 1;
    else
      counts[std::min(size_t(bins) - 1, size_t(x / hi * double(bins)))] += 1;
  }
  Value arr = I.newArray(uint32_t(bins));
  for (int64_t k = 0; k < bins; ++k) arr.elems()[k] = Value::Int(int64_t(counts[size_t(k)]));
  Value dv = I.newDict(8);
  I.dictPut(dv.dict(), Value::Name(intern("counts")), arr);
  I.dictPut(dv.dict(), Value::Name(intern("lo")), Value::Real(0));
  I.dictPut(dv.dict(), Value::Name(intern("hi")), Value::Real(hi));
  I.dictPut(dv.dict(), Value::Name(intern("beyond")), Value::Int(int64_t(beyond)));
  I.dictPut(dv.dict(), Value::Name(intern("samples")), Value::Int(int64_t(n)));
  I.dictPut(dv.dict(), Value::Name(intern("min")), n ? Value::Real(lo) : Value::Null());
  I.pop(4);
  I.push(dv);
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(htmlOps, "HTML reports",
  {"htmlreport", "dict path →",
   "Writes one self-contained HTML page: the report's tables (/report), pictures (/images [[caption png]...]), "
     "histograms (/histograms), a 3D view of /scene [[name mesh|lines (r,g,b)]...] with the /lift parts lifting along "
     "/pull.",
   op_htmlreport, 2, 0, {tm::DICT, tm::STR}, Cost::Test},
  {"distancehist", "part artefact bins hi → dict",
   "Histogram of the distance from the part's vertices (up to 20000) to the artefact, in bins on [0, hi] mm: /counts "
     "/beyond /samples /min.",
   op_distancehist, 4, 1, {tm::MESH, tm::MESH, tm::INT, tm::NUM}, Cost::Probe},
);
// clang-format on

}  // namespace gml
