// geom.h: plain geometry value types shared by the kernels and the operators.
// Units are millimetres; everything is double precision unless a library needs float.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gk {

struct V3 {
  double x = 0, y = 0, z = 0;
  V3() = default;
  constexpr V3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline V3 operator*(double s, V3 a) { return a * s; }
inline V3 operator/(V3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(V3 a) {
  double n = norm(a);
  return n > 0 ? a / n : a;
}
inline V3 vmin(V3 a, V3 b) { return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z)}; }
inline V3 vmax(V3 a, V3 b) { return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z)}; }

// Two unit vectors u, v completing the unit direction w to a right-handed frame (u x v = w),
// built from the coordinate axis least aligned with w, so any direction works.
inline void perpendicularFrame(V3 w, V3& u, V3& v) {
  int k = 0;
  double ax = std::fabs(w.x), ay = std::fabs(w.y), az = std::fabs(w.z);
  if (ay < ax && ay <= az)
    k = 1;
  else if (az < ax && az < ay)
    k = 2;
  V3 e{0, 0, 0};
  e[k] = 1;
  u = normalized(cross(w, e));
  v = cross(w, u);
}

// Slab clip of p(s) = o + d*s, s in [s0, s1], against the box [lo, hi]; false if nothing is left.
inline bool slab(V3 o, V3 d, V3 lo, V3 hi, double& s0, double& s1) {
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      if (o[i] < lo[i] || o[i] > hi[i]) return false;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
    if (!(s0 <= s1)) return false;
  }
  return s0 <= s1;
}

// Axis-aligned box; empty when min > max.
struct Box {
  V3 min{INFINITY, INFINITY, INFINITY}, max{-INFINITY, -INFINITY, -INFINITY};
  bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
  void add(V3 p) {
    min = vmin(min, p);
    max = vmax(max, p);
  }
  V3 size() const { return max - min; }
};

// A triangle mesh. F holds vertex indices, counter-clockwise seen from outside.
struct Mesh {
  std::vector<V3> V;
  std::vector<std::array<uint32_t, 3>> F;
  size_t triangles() const { return F.size(); }
  Box bbox() const {
    Box b;
    for (auto& p : V) b.add(p);
    return b;
  }
};

// A half-line.
struct Ray {
  V3 origin, dir;
};

// A plane through point with normal n (not necessarily unit).
struct Plane {
  V3 point, normal;
};

// One segment of a `lines` set, with a radius at each end (0 = unset).
struct Seg {
  V3 a, b;
  double ra = 0, rb = 0;
};
using Lines = std::vector<Seg>;

// The distance from p to the segment's centre line.
inline double segmentDistance(V3 p, const Seg& s) {
  const V3 d = s.b - s.a;
  const double L2 = dot(d, d), t = L2 > 0 ? std::clamp(dot(p - s.a, d) / L2, 0.0, 1.0) : 0.0;
  return norm(p - (s.a + d * t));
}

// The piece of g from parameter t0 to t1 (0 at a, 1 at b), its radii interpolated when set.
inline Seg segPiece(const Seg& g, double t0, double t1) {
  Seg p = g;
  const V3 d = g.b - g.a;
  p.a = g.a + d * t0;
  p.b = g.a + d * t1;
  if (g.ra > 0 || g.rb > 0) {
    p.ra = g.ra + (g.rb - g.ra) * t0;
    p.rb = g.ra + (g.rb - g.ra) * t1;
  }
  return p;
}

// Appends to out what of g lies outside the cut intervals of its parameter (sorted here): the
// pieces longer than minLength mm, or g whole when nothing is cut.
inline void keepUncut(const Seg& g, std::vector<std::pair<double, double>>& cuts, double minLength, Lines& out) {
  if (cuts.empty()) {
    out.push_back(g);
    return;
  }
  std::sort(cuts.begin(), cuts.end());
  const double L = norm(g.b - g.a);
  double t = 0;
  auto keep = [&](double t0, double t1) {
    if ((t1 - t0) * L > minLength) out.push_back(segPiece(g, t0, t1));
  };
  for (const auto& [c0, c1] : cuts) {
    if (c0 > t) keep(t, c0);
    t = std::max(t, c1);
  }
  if (t < 1) keep(t, 1);
}

// Error raised by kernels for bad input (bad file, bad parameter). The message is for users.
struct GeomError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A GeomError for work refused because it would pass a memory budget it was given.
struct MemoryLimitError : GeomError {
  using GeomError::GeomError;
};
// A GeomError for work stopped because it passed a work limit it was given (--max-steps).
struct WorkLimitError : GeomError {
  using GeomError::GeomError;
};

}  // namespace gk
