// test_lines.h: what the lattice kernels' unit tests (test_lattice*.cpp) share: random lines,
// points sampled along them, and an inside test by ray parity.
#pragma once
#include <cmath>
#include <limits>
#include <random>

#include "geom.h"
#include "scene.h"

namespace testlines {

using namespace gk;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline const V3 kGeneric = normalized(V3{0.3141, -0.5927, 0.7416});

inline V3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    V3 v{g(rng), g(rng), g(rng)};
    if (norm(v) > 1e-3) return normalized(v);
  }
}

// Random segments of length ~2*reach through points near c.
inline Lines randomLines(std::mt19937& rng, int n, V3 c, double spread, double reach) {
  std::uniform_real_distribution<double> u(-1, 1);
  Lines out;
  for (int i = 0; i < n; ++i) {
    V3 p = c + V3{u(rng), u(rng), u(rng)} * spread, d = randomUnit(rng);
    out.push_back({p - d * reach, p + d * reach, 0, 0});
  }
  return out;
}

// ls with every segment's end radii set to ra and rb.
inline Lines withRadii(Lines ls, double ra, double rb) {
  for (auto& s : ls) {
    s.ra = ra;
    s.rb = rb;
  }
  return ls;
}

// Points strictly inside every segment, `per` of them evenly, skipping the very ends.
template <class F>
void samplePoints(const Lines& ls, int per, F f) {
  for (const Seg& s : ls)
    for (int k = 0; k < per; ++k) {
      double t = (k + 0.5) / per;
      f(s.a + (s.b - s.a) * t);
    }
}

inline bool insideByParity(const Scene& sc, V3 p) { return sc.hits(p, kGeneric, 0, kInf).size() % 2 == 1; }

}  // namespace testlines
