// lattice_detail.h: what the lattice kernels (lattice.cpp, lattice_carve.cpp, lattice_erode.cpp,
// lattice_prism.cpp, lattice_union_volume.cpp) share: pieces of a segment, the order-keeping
// parallel map over segments, and the polygon frame and vertices of a segment's prism. Internal to
// the kernel; the API is lattice.h.
#pragma once
#include "lattice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "parallel.h"

namespace gk::latticedetail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline bool finite(V3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The piece of s between the fractions f0 <= f1 of its length, radii interpolated. The
// original end points are reused exactly at f = 0 and f = 1.
inline Seg piece(const Seg& s, double f0, double f1) {
  auto at = [&](double f) { return f <= 0 ? s.a : (f >= 1 ? s.b : s.a + (s.b - s.a) * f); };
  auto rad = [&](double f) { return s.ra == s.rb ? s.ra : s.ra + (s.rb - s.ra) * f; };
  return {at(f0), at(f1), rad(f0), rad(f1)};
}

// Runs fn(seg, out) over segs, on several threads when there are at least minParallel
// segments; the outputs of blocks of 64 segments are concatenated in input order, so the result
// does not depend on the thread count.
template <class Fn>
Lines parallelMap(const Lines& segs, size_t minParallel, Fn fn) {
  constexpr size_t kBlock = 64;
  const size_t n = segs.size(), nb = (n + kBlock - 1) / kBlock;
  std::vector<Lines> outs(nb);
  parallelFor(nb, std::max<size_t>(2, minParallel / kBlock), [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; ++k) {
      Lines& out = outs[k];
      out.reserve(kBlock + 8);
      for (size_t i = k * kBlock; i < std::min(n, (k + 1) * kBlock); ++i) fn(segs[i], out);
    }
  });
  size_t total = 0;
  for (const Lines& o : outs) total += o.size();
  Lines out;
  out.reserve(total);
  for (const Lines& o : outs) out.insert(out.end(), o.begin(), o.end());
  return out;
}

// The polygon frame of a segment: unit axis w and a right-handed (u, v, w), with u taken
// perpendicular to the coordinate axis least aligned with w, so it never degenerates.
struct Frame {
  V3 u, v, w;
  double length;
};
inline bool segmentFrame(const Seg& s, Frame& f) {
  V3 d = s.b - s.a;
  f.length = norm(d);
  if (!(f.length > 0) || !std::isfinite(f.length)) return false;
  f.w = d / f.length;
  perpendicularFrame(f.w, f.u, f.v);
  return true;
}

struct Ring {  // cos/sin of the n polygon angles
  std::vector<double> c, s;
  explicit Ring(int n) : c(n), s(n) {
    for (int k = 0; k < n; ++k) {
      double a = 2 * std::numbers::pi * k / n;
      c[k] = std::cos(a);
      s[k] = std::sin(a);
    }
  }
};

inline void checkSides(int sides) {
  if (sides < 3 || sides > 64) throw GeomError("prism sides must be between 3 and 64, got " + std::to_string(sides));
}

// End radii of the prism for s: its own when > 0, else `radius`.
inline void endRadii(const Seg& s, double radius, double& ra, double& rb) {
  ra = s.ra > 0 ? s.ra : radius;
  rb = s.rb > 0 ? s.rb : radius;
  if (!(ra > 0) || !(rb > 0) || !std::isfinite(ra) || !std::isfinite(rb))
    throw GeomError("prism radius must be a positive number (segment has no radius of its own)");
}

// Writes the 2n prism vertices of s (ring at a, then ring at b); false when degenerate.
inline bool prismVertices(const Seg& s, double radius, const Ring& ring, V3* out) {
  Frame f;
  if (!finite(s.a) || !finite(s.b) || !segmentFrame(s, f)) return false;
  double ra, rb;
  endRadii(s, radius, ra, rb);
  const int n = int(ring.c.size());
  for (int k = 0; k < n; ++k) {
    V3 dir = f.u * ring.c[k] + f.v * ring.s[k];
    out[k] = s.a + dir * ra;
    out[n + k] = s.b + dir * rb;
  }
  return true;
}

}  // namespace gk::latticedetail
