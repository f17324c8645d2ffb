// html_report.h: the frame's report as one self-contained HTML page: tables, pictures, an SVG
// histogram and a 3D view (three.js, inlined from the copy the build installed from npm).
#pragma once
#include <string>
#include <vector>

#include "geom.h"

namespace gk {

// One thing in the 3D view: a mesh (the artefact) or strut centre lines drawn as cylinders.
struct HtmlPart {
  std::string name;
  V3 color{0.8, 0.8, 0.8};  // 0..1
  const Mesh* mesh = nullptr;
  const Lines* lines = nullptr;
  double radius = 1;   // cylinder radius where a segment's ra/rb is 0
  bool lifts = false;  // moved along the pull direction by the page's "open" slider
};

struct HtmlHistogram {
  std::vector<double> counts;  // per bin, from lo to hi
  double lo = 0, hi = 1;       // mm
  double beyond = 0;           // samples past hi
  double marker = -1;          // a vertical line (the clearance set), when >= 0
  std::string caption;
};

struct HtmlSection {  // a titled table of key/value rows, or a free HTML snippet
  std::string title;
  std::vector<std::pair<std::string, std::string>> rows;  // already escaped
};

struct HtmlReportInput {
  std::string title;
  std::vector<HtmlSection> sections;   // shown in order
  std::vector<std::string> tableHead;  // the parts table
  std::vector<std::vector<std::string>> tableRows;
  std::vector<std::pair<std::string, std::string>> images;  // caption, PNG bytes
  std::vector<HtmlHistogram> histograms;
  std::vector<HtmlPart> parts;
  V3 pull{0, 0, 1};              // the direction the summit lifts off
  std::string reportJson;        // embedded as data, for anyone who wants the numbers
  std::string threeJs, orbitJs;  // the viewer's sources; empty: no 3D view, a note instead
  size_t maxTriangles = 150000;  // meshes above this are simplified for the view
};

// The page. Pure: no files are read or written.
std::string htmlReport(const HtmlReportInput& in);

// Text made safe for HTML (& < > " ').
std::string htmlEscape(const std::string& s);

// A simplified copy of mesh with at most about maxTriangles, by clustering vertices on a grid
// (each cluster's vertices merged at their mean; triangles that collapse dropped). For viewing
// only: the result is not meant to stay closed.
Mesh simplifyForView(const Mesh& mesh, size_t maxTriangles);

// Standard base64.
std::string base64(const void* data, size_t n);

}  // namespace gk
