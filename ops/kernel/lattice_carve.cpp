// lattice_carve.cpp: carve, which removes the parts of each segment inside the artefact, found by
// the hits of a ray cast along its whole line (lattice.h).
#include "lattice_detail.h"

namespace gk {
using namespace latticedetail;

namespace {

// Subtracts the sorted, disjoint `removed` intervals from [0, L] and emits the pieces of s
// that are at least minLen long.
void emitComplement(const Seg& s, double L, const std::vector<std::pair<double, double>>& removed, double minLen,
                    Lines& out) {
  double t = 0;
  for (auto [r0, r1] : removed) {
    r0 = std::max(r0, 0.0);
    r1 = std::min(r1, L);
    if (r1 <= r0) continue;
    if (r0 - t >= minLen) out.push_back(piece(s, t / L, r0 / L));
    t = std::max(t, r1);
  }
  if (L - t >= minLen) out.push_back(piece(s, t / L, 1.0));
}

}  // namespace

// ------------------------------------------------------------------------------ carve

Lines carve(const Lines& segs, const Scene& scene, CarveMode mode, double minLength) {
  const double minLen = minLength > 0 ? minLength : 1e-6 * scene.scale();
  // Threads: one ray per segment (~0.3-1 us) only pays for starting threads from several
  // thousand segments on (bench_lattice's carve, one thread against two, measures it).
  return parallelMap(segs, 8192, [&](const Seg& s, Lines& out) {
    if (!finite(s.a) || !finite(s.b)) return;
    const double L = norm(s.b - s.a);
    if (!(L >= minLen)) return;
    const V3 u = (s.b - s.a) / L;
    thread_local std::vector<double> h;
    thread_local std::vector<std::pair<double, double>> removed;
    scene.hits(s.a, u, -kInf, kInf, h);  // the whole line: independent of where s starts
    removed.clear();
    if (h.size() >= 2) {
      if (mode == CarveMode::Outer) {
        removed.emplace_back(h.front(), h.back());
      } else if (h.size() % 2 == 0) {
        for (size_t i = 0; i + 1 < h.size(); i += 2) removed.emplace_back(h[i], h[i + 1]);
      }
    }
    if (mode == CarveMode::Parity && h.size() % 2 == 1) {
      // Odd count: a hole or a tangency broke the alternation; classify each interval of
      // the segment between consecutive hits by an independent inside test at its middle.
      double prev = 0;
      for (size_t i = 0; i <= h.size(); ++i) {
        double next = i < h.size() ? std::clamp(h[i], 0.0, L) : L;
        if (next > prev && scene.inside(s.a + u * (0.5 * (prev + next)))) removed.emplace_back(prev, next);
        prev = std::max(prev, next);
      }
    }
    emitComplement(s, L, removed, minLen, out);
  });
}

}  // namespace gk
