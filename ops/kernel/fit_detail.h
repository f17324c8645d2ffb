// fit_detail.h: what the fitting kernels (shadow.cpp, clearance.cpp, parting.cpp) share: the cap on
// pieces per segment and the Lipschitz walk along a segment. Internal to the kernel; the API is fit.h.
#pragma once
#include <cstdio>
#include <string>

#include "fit.h"

namespace gk::fitdetail {

// A segment is cut into at most this many pieces or samples (n is an int; a longer one would be
// hours of queries): past it the operator refuses (rangecheck), naming the lengths.
constexpr double kMaxPieces = 1e9;
inline std::string tooManyPieces(double L, double piece) {
  char b[200];
  std::snprintf(b, sizeof b, "a segment %.6g mm long would be cut into %.3g pieces of %.3g mm, over the limit of 1e9",
                L, L / piece, piece);
  return b;
}

// Calls near(midpoint, length) for each of the n equal pieces of segment g whose midpoint is
// within reach of the surface. The distance is 1-Lipschitz, so one query at a piece's midpoint
// settles the pieces around it too: a distance f > reach rules out the next (f - reach) / len
// pieces, f < reach takes in the next (reach - f) / len: most pieces of a strut are far from
// the surface or well inside reach, so most need no query of their own (bench_fit's support).
template <class F>
void nearPieces(const Seg& g, const Scene& scene, double reach, double piece, F&& near) {
  V3 d = g.b - g.a;
  double L = norm(d);
  if (!std::isfinite(L) || L <= 0) return;
  if (!(L / piece <= kMaxPieces)) throw GeomError(tooManyPieces(L, piece));
  int n = std::max(1, static_cast<int>(std::ceil(L / piece)));
  double len = L / n;
  for (int i = 0; i < n;) {
    V3 m = g.a + d * ((i + 0.5) / n);
    // Bounds first (10% tolerance: a far point opens a few leaves), the exact distance only
    // when they straddle reach. Either way each piece is classified by its own distance, so
    // the length is the same as with exact queries throughout.
    // Capped at 2 x reach: enough to skip far pieces, and a query's cost grows with its radius.
    Scene::Bounds fb = scene.distanceBounds(m, 2 * reach, 0.1);
    if (fb.lo < reach && fb.hi >= reach) fb.lo = fb.hi = scene.distance(m, 2 * reach);
    if (fb.lo >= reach) {
      i += 1 + static_cast<int>(std::floor((fb.lo - reach) / len));
      continue;
    }
    const double f = fb.hi;
    int run = 1 + static_cast<int>(std::floor((reach - f) / len));
    for (int j = i; j < std::min(n, i + run); j++) near(g.a + d * ((j + 0.5) / n), len);
    i += run;
  }
}

}  // namespace gk::fitdetail
