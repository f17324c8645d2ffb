// html_report.cpp: the self-contained HTML report (see html_report.h). The page holds everything
// it shows: pictures as data URIs, geometry as base64 float arrays, three.js inlined, so it
// can be mailed to a registrar or opened from a USB stick with no network.
#include "html_report.h"
#include "json_out.h"
#include "escape.h"

#include <cmath>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <unordered_map>

namespace gk {

std::string htmlEscape(const std::string& s) { return markupEscaped(s); }

std::string base64(const void* data, size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const unsigned char* p = static_cast<const unsigned char*>(data);
  std::string o;
  o.reserve(4 * ((n + 2) / 3));
  size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    unsigned v = unsigned(p[i]) << 16 | unsigned(p[i + 1]) << 8 | p[i + 2];
    o += t[v >> 18], o += t[v >> 12 & 63], o += t[v >> 6 & 63], o += t[v & 63];
  }
  if (n - i == 1) {
    unsigned v = unsigned(p[i]) << 16;
    o += t[v >> 18], o += t[v >> 12 & 63], o += "==";
  } else if (n - i == 2) {
    unsigned v = unsigned(p[i]) << 16 | unsigned(p[i + 1]) << 8;
    o += t[v >> 18], o += t[v >> 12 & 63], o += t[v >> 6 & 63], o += '=';
  }
  return o;
}

Mesh simplifyForView(const Mesh& mesh, size_t maxTriangles) {
  if (mesh.F.size() <= maxTriangles) return mesh;
  const Box b = mesh.bbox();
  const V3 sz = b.size();
  const double diag = std::max(norm(sz), 1e-12);
  // Start at a grid of about sqrt(maxTriangles) cells along the diagonal and coarsen until it fits.
  double cell = diag / std::sqrt(double(maxTriangles));
  for (int round = 0; round < 30; ++round, cell *= 1.25) {
    std::unordered_map<uint64_t, uint32_t> cluster;
    std::vector<uint32_t> of(mesh.V.size());
    std::vector<V3> sum;
    std::vector<double> cnt;
    for (size_t i = 0; i < mesh.V.size(); ++i) {
      const V3 q = (mesh.V[i] - b.min) / cell;
      const uint64_t key = (uint64_t(std::max(0.0, std::floor(q.x))) & 0x1FFFFF) |
                           (uint64_t(std::max(0.0, std::floor(q.y))) & 0x1FFFFF) << 21 |
                           (uint64_t(std::max(0.0, std::floor(q.z))) & 0x1FFFFF) << 42;
      auto [it, fresh] = cluster.try_emplace(key, uint32_t(sum.size()));
      if (fresh) sum.push_back({0, 0, 0}), cnt.push_back(0);
      of[i] = it->second;
      sum[it->second] = sum[it->second] + mesh.V[i];
      cnt[it->second] += 1;
    }
    Mesh out;
    out.V.resize(sum.size());
    for (size_t k = 0; k < sum.size(); ++k) out.V[k] = sum[k] / cnt[k];
    for (const auto& f : mesh.F) {
      const uint32_t a = of[f[0]], c = of[f[1]], d = of[f[2]];
      if (a != c && c != d && a != d) out.F.push_back({a, c, d});
    }
    if (out.F.size() <= maxTriangles) return out;
  }
  return Mesh{};
}

namespace {

std::string num(double v, int decimals = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string hexColor(V3 c) {
  char b[16];
  auto ch = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", ch(c.x), ch(c.y), ch(c.z));
  return b;
}

std::string histogramSvg(const HtmlHistogram& h) {
  const double W = 640, H = 240, L = 56, R = 16, T = 16, B = 44;
  double top = 1;
  for (double c : h.counts) top = std::max(top, c);
  const size_t n = h.counts.size();
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"hist\" viewBox=\"0 0 " + num(W, 0) + " " +
                  num(H, 0) + "\" width=\"" + num(W, 0) + "\" height=\"" + num(H, 0) + "\" role=\"img\">";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(W, 0) + "\" height=\"" + num(H, 0) + "\" fill=\"#fff\"/>";
  const double pw = W - L - R, ph = H - T - B;
  for (size_t i = 0; i < n; ++i) {
    const double x = L + pw * double(i) / double(n), w = pw / double(n);
    const double hh = ph * h.counts[i] / top;
    s += "<rect x=\"" + num(x, 2) + "\" y=\"" + num(T + ph - hh, 2) + "\" width=\"" + num(std::max(w - 1, 0.5), 2) +
         "\" height=\"" + num(hh, 2) + "\" fill=\"#4a78b5\"><title>" +
         num(h.lo + (h.hi - h.lo) * double(i) / double(n), 2) + "-" +
         num(h.lo + (h.hi - h.lo) * double(i + 1) / double(n), 2) + " mm: " + num(h.counts[i], 0) + "</title></rect>";
  }
  // axes, ticks in mm
  s += "<line x1=\"" + num(L, 0) + "\" y1=\"" + num(T + ph, 0) + "\" x2=\"" + num(L + pw, 0) + "\" y2=\"" +
       num(T + ph, 0) + "\" stroke=\"#333\"/>";
  for (int k = 0; k <= 5; ++k) {
    const double x = L + pw * k / 5.0;
    s += "<text x=\"" + num(x, 1) + "\" y=\"" + num(T + ph + 16, 0) + "\" font-size=\"11\" text-anchor=\"middle\">" +
         num(h.lo + (h.hi - h.lo) * k / 5.0, 1) + "</text>";
  }
  s += "<text x=\"" + num(L + pw / 2, 0) + "\" y=\"" + num(H - 6, 0) +
       "\" font-size=\"12\" text-anchor=\"middle\">distance from the frame's surface to the artefact, mm</text>";
  s += "<text x=\"14\" y=\"" + num(T + ph / 2, 0) +
       "\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + num(T + ph / 2, 0) +
       ")\">samples</text>";
  s += "<text x=\"" + num(L - 4, 0) + "\" y=\"" + num(T + 10, 0) + "\" font-size=\"11\" text-anchor=\"end\">" +
       num(top, 0) + "</text>";
  if (h.marker >= h.lo && h.marker <= h.hi) {
    const double x = L + pw * (h.marker - h.lo) / (h.hi - h.lo);
    s += "<line x1=\"" + num(x, 2) + "\" y1=\"" + num(T, 0) + "\" x2=\"" + num(x, 2) + "\" y2=\"" + num(T + ph, 0) +
         "\" stroke=\"#c0392b\" stroke-dasharray=\"4 3\"/><text x=\"" + num(x + 4, 2) + "\" y=\"" + num(T + 12, 0) +
         "\" font-size=\"11\" fill=\"#c0392b\">clearance set</text>";
  }
  s += "</svg>";
  return s;
}

// JSON inside a <script> element: "</script>" cannot appear in it, so every '<' is written as
// \u003c (the same character to JSON and to JavaScript).
std::string scriptSafe(const std::string& json) { return escaped(json, {{'<', "\\u003c"}}); }

// Geometry for the page: each part as base64 Float32/Uint32 arrays, members in the order the
// viewer reads them (ordered_json).
std::string partsJs(const std::vector<HtmlPart>& parts, size_t maxTriangles) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const HtmlPart& p : parts) {
    nlohmann::ordered_json j;
    j["name"] = p.name;
    j["color"] = hexColor(p.color);
    j["lifts"] = p.lifts;
    if (p.mesh) {
      const Mesh m = simplifyForView(*p.mesh, maxTriangles);
      std::vector<float> v(m.V.size() * 3);
      for (size_t i = 0; i < m.V.size(); ++i)
        v[3 * i] = float(m.V[i].x), v[3 * i + 1] = float(m.V[i].y), v[3 * i + 2] = float(m.V[i].z);
      std::vector<uint32_t> f(m.F.size() * 3);
      for (size_t i = 0; i < m.F.size(); ++i) std::memcpy(&f[3 * i], m.F[i].data(), 12);
      j["mesh"] = {{"v", base64(v.data(), v.size() * 4)},
                   {"f", base64(f.data(), f.size() * 4)},
                   {"triangles", m.F.size()},
                   {"of", p.mesh->F.size()}};
    }
    if (p.lines) {
      std::vector<float> s;
      s.reserve(p.lines->size() * 7);
      for (const Seg& g : *p.lines) {
        if (!(norm(g.b - g.a) > 0)) continue;
        const double r = 0.5 * ((g.ra > 0 ? g.ra : p.radius) + (g.rb > 0 ? g.rb : p.radius));
        for (double x : {g.a.x, g.a.y, g.a.z, g.b.x, g.b.y, g.b.z, r}) s.push_back(float(x));
      }
      j["struts"] = base64(s.data(), s.size() * 4);
    }
    out.push_back(std::move(j));
  }
  return scriptSafe(jsonDump(out));
}

const char* kStyle = R"(
body{font:15px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;margin:0;color:#1d2329;background:#f4f2ee}
main{max-width:1100px;margin:0 auto;padding:24px}
h1{font-size:24px;margin:0 0 4px}h2{font-size:18px;margin:28px 0 8px;border-bottom:1px solid #d8d3ca;padding-bottom:4px}
table{border-collapse:collapse;background:#fff;margin:4px 0}td,th{padding:4px 10px;border:1px solid #ddd;text-align:left}
th{background:#ece8e1}td.n{text-align:right;font-variant-numeric:tabular-nums}
.grid{display:grid;grid-template-columns:repeat(auto-fit,minmax(320px,1fr));gap:16px}
figure{margin:0;background:#fff;padding:8px;border:1px solid #ddd}figure img{max-width:100%;display:block}svg.hist{max-width:100%;height:auto}
#view{width:100%;height:560px;background:#fff;border:1px solid #ddd;position:relative}
#view canvas{display:block}.note{color:#6b6257}.bad{color:#b03a2e;font-weight:600}.good{color:#1e7a3c;font-weight:600}
#controls{margin:6px 0}
body.viewonly main>*:not(#view){display:none}body.viewonly main{max-width:none;padding:0}
body.viewonly #view{height:100vh;border:0}
)";

// The viewer: struts as instanced cylinders, meshes as they are; the summit lifts with a slider.
const char* kViewer = R"(
window.addEventListener('error', function(e){ document.body.dataset.errors = (document.body.dataset.errors || '') + e.message + ';'; });
if (location.hash === '#view') document.body.className = 'viewonly';
(function(){
  var status = document.body;
  function b64(s, T){ var bin = atob(s), u = new Uint8Array(bin.length); for (var i=0;i<bin.length;i++) u[i]=bin.charCodeAt(i); return new T(u.buffer); }
  try {
    var host = document.getElementById('view');
    var W = host.clientWidth || 960, H = host.clientHeight || 560;
    var renderer = new THREE.WebGLRenderer({antialias:true, preserveDrawingBuffer:true});
    renderer.setPixelRatio(1); renderer.setSize(W, H); host.appendChild(renderer.domElement);
    var scene = new THREE.Scene(); scene.background = new THREE.Color(0xffffff);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 0.75));
    var sun = new THREE.DirectionalLight(0xffffff, 0.65); sun.position.set(1, 1.5, 2); scene.add(sun);
    var box = new THREE.Box3(), lifting = [], pull = new THREE.Vector3(PULL[0], PULL[1], PULL[2]).normalize();
    var unit = new THREE.CylinderGeometry(1, 1, 1, 8, 1, false); unit.translate(0, 0.5, 0);
    var up = new THREE.Vector3(0, 1, 0);
    PARTS.forEach(function(p){
      var group = new THREE.Group(); group.name = p.name;
      var mat = new THREE.MeshLambertMaterial({color: p.color});
      if (p.mesh) {
        var g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(b64(p.mesh.v, Float32Array), 3));
        g.setIndex(new THREE.BufferAttribute(b64(p.mesh.f, Uint32Array), 1));
        g.computeVertexNormals();
        group.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({color: p.color, side: THREE.DoubleSide})));
      }
      if (p.struts) {
        var s = b64(p.struts, Float32Array), n = s.length / 7;
        var inst = new THREE.InstancedMesh(unit, mat, n), m = new THREE.Matrix4(), q = new THREE.Quaternion();
        var a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3(), sc = new THREE.Vector3();
        for (var i = 0; i < n; i++) {
          a.set(s[7*i], s[7*i+1], s[7*i+2]); b.set(s[7*i+3], s[7*i+4], s[7*i+5]);
          d.subVectors(b, a); var len = d.length(); d.normalize();
          q.setFromUnitVectors(up, d); sc.set(s[7*i+6], len, s[7*i+6]);
          m.compose(a, q, sc); inst.setMatrixAt(i, m);
        }
        inst.instanceMatrix.needsUpdate = true; group.add(inst);
      }
      scene.add(group); box.expandByObject(group);
      if (p.lifts) lifting.push(group);
    });
    var size = box.getSize(new THREE.Vector3());
    var extent = size.dot(new THREE.Vector3(Math.abs(pull.x), Math.abs(pull.y), Math.abs(pull.z)));
    var slider = document.getElementById('open');
    var open0 = slider ? Number(slider.value) / 100 : 0;
    var view = box.clone().expandByPoint(box.max.clone().addScaledVector(pull, open0 * extent));
    var centre = view.getCenter(new THREE.Vector3());
    var radius = Math.max(view.getSize(new THREE.Vector3()).length() / 2, 1e-3);
    var camera = new THREE.PerspectiveCamera(35, W / H, radius / 100, radius * 100);
    // a three-quarter view from the front, the pull direction up on the screen
    camera.up.copy(pull);
    var side = Math.abs(pull.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(0, -1, 0);
    var dir = side.clone().multiplyScalar(1).add(new THREE.Vector3().crossVectors(pull, side).multiplyScalar(0.6)).add(pull.clone().multiplyScalar(0.5)).normalize();
    camera.position.copy(centre).addScaledVector(dir, 1.08 * radius / Math.sin(Math.min(35, 35 * W / H) * Math.PI / 360));
    camera.lookAt(centre);
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre); controls.update();
    function draw(){
      var t = slider ? Number(slider.value) / 100 : 0;
      lifting.forEach(function(g){ g.position.copy(pull).multiplyScalar(t * extent); });
      renderer.render(scene, camera);
    }
    controls.addEventListener('change', draw);
    if (slider) slider.addEventListener('input', draw);
    draw();
    // self-check for the tests: how much of the view is not background
    var gl = renderer.getContext(), px = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var lit = 0; for (var i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i+1] < 250 || px[i+2] < 250) lit++;
    status.dataset.viewer = 'ok ' + (lit / (W * H)).toFixed(4);
  } catch (e) {
    status.dataset.viewer = 'error ' + e;
    throw e;
  }
})();
)";

}  // namespace

std::string htmlReport(const HtmlReportInput& in) {
  std::string h;
  h.reserve(in.threeJs.size() + in.orbitJs.size() + (1 << 20));
  h += "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"viewport\" "
       "content=\"width=device-width,initial-scale=1\">\n<title>" +
       htmlEscape(in.title) + "</title>\n<style>";
  h += kStyle;
  h += "</style></head>\n<body><main>\n<h1>" + htmlEscape(in.title) + "</h1>\n";
  h += "<p class=\"note\">Written by gmlrun. Everything on this page is in this one file.</p>\n";
  if (!in.tableRows.empty()) {
    h += "<h2>Parts</h2>\n<table><tr>";
    for (const auto& c : in.tableHead) h += "<th>" + c + "</th>";
    h += "</tr>\n";
    for (const auto& r : in.tableRows) {
      h += "<tr>";
      for (const auto& c : r) {
        const bool number = !c.empty() && (std::isdigit(static_cast<unsigned char>(c[0])) || c[0] == '-');
        h += (number ? "<td class=\"n\">" : "<td>") + c + "</td>";
      }
      h += "</tr>\n";
    }
    h += "</table>\n";
  }
  h += "<h2>3D view</h2>\n";
  const bool viewer = !in.threeJs.empty() && !in.orbitJs.empty() && !in.parts.empty();
  if (viewer) {
    h += "<p class=\"note\">Drag to turn, scroll to zoom, right-drag to pan.</p>\n<div id=\"controls\"><label>open the "
         "frame <input id=\"open\" type=\"range\" min=\"0\" max=\"80\" value=\"35\"></label></div>\n<div "
         "id=\"view\"></div>\n";
  } else {
    h += "<p class=\"note\">No 3D view: three.js was not installed with gmlrun (the build installs it with npm).</p>\n";
  }
  for (const auto& s : in.sections) {
    h += "<h2>" + htmlEscape(s.title) + "</h2>\n<table>";
    for (const auto& [k, v] : s.rows) h += "<tr><th>" + k + "</th><td>" + v + "</td></tr>";
    h += "</table>\n";
  }
  if (!in.images.empty()) {
    h += "<h2>Pictures</h2>\n<div class=\"grid\">";
    for (const auto& [caption, png] : in.images)
      h += "<figure><img alt=\"" + htmlEscape(caption) + "\" src=\"data:image/png;base64," +
           base64(png.data(), png.size()) + "\"><figcaption>" + htmlEscape(caption) + "</figcaption></figure>";
    h += "</div>\n";
  }
  if (!in.histograms.empty()) {
    h += "<h2>Distance to the artefact</h2>\n<div class=\"grid\">";
    for (const auto& hist : in.histograms)
      h += "<figure>" + histogramSvg(hist) + "<figcaption>" + htmlEscape(hist.caption) + "</figcaption></figure>\n";
    h += "</div>\n";
  }
  h += "<script type=\"application/json\" id=\"report\">";
  h += scriptSafe(in.reportJson);
  h += "</script>\n";
  if (viewer) {
    h += "<script>\n" + in.threeJs + "\n</script>\n<script>\n" + in.orbitJs +
         "\n</script>\n<script>\nvar PARTS = " + partsJs(in.parts, in.maxTriangles) + ";\nvar PULL = [" +
         num(in.pull.x, 6) + "," + num(in.pull.y, 6) + "," + num(in.pull.z, 6) + "];\n" + kViewer + "</script>\n";
  }
  h += "</main></body></html>\n";
  return h;
}

}  // namespace gk
