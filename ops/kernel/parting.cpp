// parting.cpp: the parting-plane candidates, ranked by support (fit.h).
#include "fit.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>

#include "fit_detail.h"
#include "parallel.h"

namespace gk {

using namespace fitdetail;

// ---------------------------------------------------------------------------------------------
// parting planes

std::vector<PartingCandidate> partingCandidates(const Lines& eroded, const Scene& scene, unsigned axisMask,
                                                double reach, V3 lo, V3 hi, const ShadowFor& shadow) {
  // The near pieces of centre line, each no longer than the shadows' cell (so its midpoint's
  // test stands for the whole piece, as in demould).
  double cell = INFINITY;
  for (int axis = 0; axis < 3; axis++)
    if (axisMask & (1u << axis)) cell = std::min({cell, shadow(axis, false).cell(), shadow(axis, true).cell()});
  if (!std::isfinite(cell)) return {};
  struct Piece {
    V3 mid;
    double len;
  };
  std::vector<std::vector<Piece>> per(eroded.size());
  parallelFor(eroded.size(), 64, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; k++)
      nearPieces(eroded[k], scene, reach, cell, [&](V3 m, double len) { per[k].push_back({m, len}); });
  });
  std::vector<Piece> pieces;
  for (auto& v : per) pieces.insert(pieces.end(), v.begin(), v.end());
  std::vector<PartingCandidate> out;
  for (int axis = 0; axis < 3; axis++) {
    if (!(axisMask & (1u << axis))) continue;
    V3 n{0, 0, 0};
    n[axis] = 1;
    const Shadow& base = shadow(axis, false);
    const Shadow& summit = shadow(axis, true);
    struct P {
      double pos, kb, ks;
    };
    std::vector<P> ps(pieces.size());
    parallelFor(pieces.size(), 4000, [&](size_t b, size_t e, unsigned) {
      for (size_t k = b; k < e; k++) {
        const Piece& q = pieces[k];
        ps[k] = {q.mid[axis], base.blocked(q.mid) ? 0.0 : q.len, summit.blocked(q.mid) ? 0.0 : q.len};
      }
    });
    std::sort(ps.begin(), ps.end(), [](const P& a, const P& b) { return a.pos < b.pos; });
    std::vector<double> below(ps.size() + 1, 0), above(ps.size() + 1, 0);
    for (size_t k = 0; k < ps.size(); k++) below[k + 1] = below[k] + ps[k].kb;
    for (size_t k = ps.size(); k-- > 0;) above[k] = above[k + 1] + ps[k].ks;
    for (int step = 5; step <= 95; step++) {
      double f = step / 100.0;
      double h = lo[axis] + f * (hi[axis] - lo[axis]);
      size_t idx =
          std::lower_bound(ps.begin(), ps.end(), h, [](const P& a, double x) { return a.pos < x; }) - ps.begin();
      PartingCandidate c;
      c.axis = axis;
      c.at = f;
      V3 p = lo + (hi - lo) * f;
      c.plane = {p, n};
      c.support = below[idx] + above[idx];
      out.push_back(c);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PartingCandidate& a, const PartingCandidate& b) {
    if (a.support != b.support) return a.support > b.support;
    return std::fabs(a.at - 0.5) < std::fabs(b.at - 0.5);
  });
  return out;
}

double pieceCount(const Lines& segs, double piece) {
  if (!(piece > 0)) return 0;
  double n = 0;
  for (const Seg& g : segs) {
    const double L = norm(g.b - g.a);
    if (std::isfinite(L)) n += std::max(1.0, std::ceil(L / piece));
  }
  return n;
}

}  // namespace gk
