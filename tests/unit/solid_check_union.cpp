// solid_check_union.cpp: the union volume of strut shapes, by rays and by Manifold through
// tests/node/union_oracle.mjs (see solid_check.h).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "solid_check.h"

using gk::V3;

namespace solidcheck {
std::vector<V3> strutCorners(const gk::Seg& s, int sides) {
  std::vector<V3> c;
  const V3 d = s.b - s.a;
  const double L = norm(d);
  if (!(L > 0)) return c;
  V3 u, v;
  gk::perpendicularFrame(d / L, u, v);
  for (int e = 0; e < 2; e++) {
    const V3 o = e ? s.b : s.a;
    const double r = e ? s.rb : s.ra;
    for (int k = 0; k < sides; k++) {
      const double a = 2 * std::numbers::pi * k / sides;
      c.push_back(o + (u * std::cos(a) + v * std::sin(a)) * r);
    }
  }
  return c;
}

double rayUnionVolume(const gk::Lines& struts, int sides, double h) {
  // A fixed rotation that puts no strut face of axis-aligned or lattice struts along the rays.
  const double a = 0.3, b = 0.7, c = 1.1;
  const V3 r0{std::cos(b) * std::cos(c), std::cos(b) * std::sin(c), -std::sin(b)};
  const V3 r1 = normalized(cross({std::sin(a), std::cos(a), 0.2}, r0));
  const V3 r2 = cross(r0, r1);
  auto rot = [&](const V3& p) { return V3{dot(p, r1), dot(p, r2), dot(p, r0)}; };
  struct Shape {
    std::vector<std::pair<V3, double>> planes;       // n.x <= d
    std::vector<std::pair<double, double>> outline;  // the projected corners' hull, in (x, y)
    double x0, x1, y0, y1;
  };
  std::vector<Shape> shapes;
  double X0 = INFINITY, Y0 = INFINITY;
  for (const gk::Seg& s : struts) {
    std::vector<V3> c = strutCorners(s, sides);
    if (c.empty()) continue;
    for (V3& p : c) p = rot(p);
    Shape sh;
    V3 mid{0, 0, 0};
    for (const V3& p : c) mid = mid + p / double(c.size());
    auto plane = [&](const V3& p, const V3& q, const V3& r) {
      V3 n = cross(q - p, r - p);
      if (!(norm(n) > 0)) return;
      if (dot(n, mid - p) > 0) n = -n;
      sh.planes.push_back({n, dot(n, p)});
    };
    const int n = sides;
    plane(c[0], c[1], c[2]);
    plane(c[size_t(n)], c[size_t(n) + 1], c[size_t(n) + 2]);
    for (int k = 0; k < n; k++) plane(c[size_t(k)], c[size_t((k + 1) % n)], c[size_t(n + k)]);
    sh.x0 = sh.y0 = INFINITY;
    sh.x1 = sh.y1 = -INFINITY;
    for (const V3& p : c) {
      sh.x0 = std::min(sh.x0, p.x);
      sh.x1 = std::max(sh.x1, p.x);
      sh.y0 = std::min(sh.y0, p.y);
      sh.y1 = std::max(sh.y1, p.y);
    }
    std::vector<std::pair<double, double>> pts;
    for (const V3& p : c) pts.push_back({p.x, p.y});
    std::sort(pts.begin(), pts.end());
    std::vector<std::pair<double, double>> hull(2 * pts.size());
    size_t k = 0;
    auto turn = [](const auto& o, const auto& a, const auto& b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    for (size_t i = 0; i < pts.size(); hull[k++] = pts[i++])
      while (k >= 2 && turn(hull[k - 2], hull[k - 1], pts[i]) <= 0) k--;
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; hull[k++] = pts[--i])
      while (k >= t && turn(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) k--;
    hull.resize(k);
    sh.outline = hull;
    X0 = std::min(X0, sh.x0);
    Y0 = std::min(Y0, sh.y0);
    shapes.push_back(std::move(sh));
  }
  // Chords per ray (ray (i, j) at X0 + (i + 0.5) h, Y0 + (j + 0.5) h), each shape visiting
  // only the rays inside its outline (the hull of its projected corners, widened by a pitch).
  double X1 = -INFINITY, Y1 = -INFINITY;
  for (const Shape& sh : shapes) {
    X1 = std::max(X1, sh.x1);
    Y1 = std::max(Y1, sh.y1);
  }
  if (shapes.empty()) return 0;
  const long nx = long((X1 - X0) / h) + 1, ny = long((Y1 - Y0) / h) + 1;
  struct Chord {
    uint32_t ray;
    float pad;
    double lo, hi;
  };
  std::vector<Chord> chords;
  double sumOfChords = 0;
  for (const Shape& sh : shapes) {
    const long i0 = std::max(0L, long(std::floor((sh.x0 - X0) / h))),
               i1 = std::min(nx - 1, long(std::floor((sh.x1 - X0) / h)));
    const long j0 = std::max(0L, long(std::floor((sh.y0 - Y0) / h))),
               j1 = std::min(ny - 1, long(std::floor((sh.y1 - Y0) / h)));
    for (long i = i0; i <= i1; i++) {
      const double x = X0 + (double(i) + 0.5) * h;
      // The column's rays inside the outline (a convex polygon): its y range at x.
      double ylo = INFINITY, yhi = -INFINITY;
      for (size_t e = 0; e < sh.outline.size(); e++) {
        const auto& p = sh.outline[e];
        const auto& q = sh.outline[(e + 1) % sh.outline.size()];
        if ((p.first - x) * (q.first - x) > 0) continue;
        const double y = p.first == q.first ? std::min(p.second, q.second)
                                            : p.second + (q.second - p.second) * (x - p.first) / (q.first - p.first);
        const double y2 = p.first == q.first ? std::max(p.second, q.second) : y;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y2);
      }
      if (!(ylo <= yhi)) continue;
      const double slack = 1e-9 * (1 + std::fabs(ylo) + std::fabs(yhi));
      const long ja = std::max(j0, long(std::floor((ylo - slack - Y0) / h - 0.5))),
                 jb = std::min(j1, long(std::ceil((yhi + slack - Y0) / h - 0.5)));
      for (long j = ja; j <= jb; j++) {
        const double y = Y0 + (double(j) + 0.5) * h;
        double lo = -INFINITY, hi = INFINITY;
        for (const auto& [nrm, d] : sh.planes) {
          const double rhs = d - nrm.x * x - nrm.y * y;
          if (nrm.z > 0)
            hi = std::min(hi, rhs / nrm.z);
          else if (nrm.z < 0)
            lo = std::max(lo, rhs / nrm.z);
          else if (rhs < 0) {
            lo = INFINITY;
            break;
          }
          if (!(lo < hi)) break;
        }
        if (lo < hi) {
          chords.push_back({uint32_t(i * ny + j), 0, lo, hi});
          sumOfChords += hi - lo;
        }
      }
    }
  }
  // The union's chords, and (a control variate) the sum of the shapes' own chords: the shapes'
  // volumes are known exactly, so only the overlaps are left to the rays' discretisation.
  std::sort(chords.begin(), chords.end(),
            [](const Chord& a, const Chord& b) { return a.ray != b.ray ? a.ray < b.ray : a.lo < b.lo; });
  double length = 0;
  for (size_t k = 0; k < chords.size();) {
    double lo = chords[k].lo, hi = chords[k].hi;
    size_t e = k + 1;
    for (; e < chords.size() && chords[e].ray == chords[k].ray; e++) {
      if (chords[e].lo > hi) {
        length += hi - lo;
        lo = chords[e].lo;
      }
      hi = std::max(hi, chords[e].hi);
    }
    length += hi - lo;
    k = e;
  }
  double exactSum = 0;  // each shape a frustum of a regular polygon: L/3 (A + B + sqrt(AB))
  for (const gk::Seg& s : struts) {
    const double L = norm(s.b - s.a), k = 0.5 * sides * std::sin(2 * std::numbers::pi / sides);
    const double A = k * s.ra * s.ra, B = k * s.rb * s.rb;
    if (L > 0) exactSum += L / 3 * (A + B + std::sqrt(A * B));
  }
  return (length - sumOfChords) * h * h + exactSum;
}

bool unionVolumes(const std::vector<gk::Lines>& graphs, int sides, UnionAnswer& out, std::string& why) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GML_SOURCE_DIR) / "tests" / "node";
  if (std::system("node --version >/dev/null 2>&1") != 0) {
    why = "node is not installed";
    return false;
  }
  if (!fs::is_directory(dir / "node_modules" / "manifold-3d")) {
    why = "tests/node/node_modules/manifold-3d is not installed (npm ci --prefix tests/node)";
    return false;
  }
  nlohmann::json req;
  req["graphs"] = nlohmann::json::array();
  for (const gk::Lines& g : graphs) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const gk::Seg& s : g) {
      nlohmann::json flat = nlohmann::json::array();
      for (const V3& p : strutCorners(s, sides)) {
        flat.push_back(p.x);
        flat.push_back(p.y);
        flat.push_back(p.z);
      }
      if (!flat.empty()) shapes.push_back(flat);
    }
    req["graphs"].push_back(shapes);
  }
  const fs::path in = fs::temp_directory_path() / ("gml-union-" + std::to_string(getpid()) + ".json");
  {
    std::ofstream f(in);
    f << req.dump();
  }
  const std::string cmd = "node '" + (dir / "union_oracle.mjs").string() + "' < '" + in.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  if (p) {
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  }
  const int rc = p ? pclose(p) : -1;
  std::error_code ec;
  fs::remove(in, ec);
  if (rc != 0) {
    why = "union_oracle.mjs failed (status " + std::to_string(rc) + ")";
    return false;
  }
  try {
    const auto ans = nlohmann::json::parse(text);
    out.controls = ans["controls"]["report"].get<std::string>();
    if (!ans["controls"]["ok"].get<bool>()) {
      why = "union oracle control failed: " + out.controls;
      return false;
    }
    out.volumes.clear();
    for (const auto& v : ans["volumes"]) out.volumes.push_back(v.is_number() ? v.get<double>() : NAN);
  } catch (const std::exception& e) {
    why = std::string("union_oracle.mjs answered badly: ") + e.what();
    return false;
  }
  if (out.volumes.size() != graphs.size()) {
    why = "union_oracle.mjs answered for the wrong number of graphs";
    return false;
  }
  return true;
}

}  // namespace solidcheck
