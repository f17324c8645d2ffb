// lattice_erode.cpp: the two distance-to-artefact kernels: erode (a certified sphere trace
// along each segment that keeps what clears the surface by d) and minSurfaceDistance (lattice.h).
#include "lattice_detail.h"

#include <atomic>

namespace gk {
using namespace latticedetail;

// ------------------------------------------------------------------------------ erode

Lines erode(const Lines& segs, const Scene& scene, double d, double resolution, bool ownRadius) {
  if (!(d > 0) && !ownRadius) {
    Lines out;
    out.reserve(segs.size());
    for (const Seg& s : segs)
      if (finite(s.a) && finite(s.b) && norm(s.b - s.a) > 0) out.push_back(s);
    return out;
  }
  const Box& sb = scene.bounds();
  constexpr long kMaxSteps = 2000000;  // per segment; past it the rest of the trace is dropped
  const double hintPad = 1e-12 * scene.scale();

  // Threads: ~12 distance queries per segment near the artefact, so even small sets gain
  // (bench_lattice's erode, one thread against two, measures it).
  return parallelMap(segs, 64, [&](const Seg& s, Lines& out) {
    if (!finite(s.a) || !finite(s.b)) return;
    // The distance to keep: d, or with ownRadius d plus the segment's radius, linear along it
    // from d0 at a to d1 at b. Then F(t) = distance - d(t) is K-Lipschitz with K = 1 + |d1 - d0| / L,
    // and the trace below runs on F / K, which is 1-Lipschitz (K = 1 for a constant d).
    const double d0 = ownRadius ? d + s.ra : d, d1 = ownRadius ? d + s.rb : d;
    const double dmin = std::min(d0, d1), dmax = std::max(d0, d1);
    if (!(dmax > 0)) {
      if (norm(s.b - s.a) > 0) out.push_back(s);
      return;
    }
    const double h = resolution > 0 ? resolution : std::max(5e-3 * (dmin > 0 ? dmin : dmax), 1e-9 * scene.scale());
    const double L = norm(s.b - s.a);
    if (!(L >= h)) return;
    const double K = d0 == d1 ? 1.0 : 1 + (dmax - dmin) / L;
    auto dAt = [&](double t) { return d0 == d1 ? d0 : d0 + (d1 - d0) * (t / L); };
    // Points outside the artefact's box grown by `grow` are farther than d(t) from it.
    const double grow = dmax * (1 + 1e-9) + 1e-9 * scene.scale();
    const V3 glo = sb.min - V3{grow, grow, grow}, ghi = sb.max + V3{grow, grow, grow};
    const double d = dmax;  // the start of the trace asks for a ball of a few times it
    const V3 u = (s.b - s.a) / L;
    double lo = 0, hi = L;
    if (sb.empty() || !slab(s.a, u, glo, ghi, lo, hi)) {
      out.push_back(s);  // never comes near the artefact
      return;
    }
    thread_local std::vector<std::pair<double, double>> kept;
    kept.clear();
    auto keep = [&](double a, double b) {
      if (!kept.empty() && a <= kept.back().second)
        kept.back().second = std::max(kept.back().second, b);
      else
        kept.emplace_back(a, b);
    };
    if (lo > 0) keep(0, lo);
    // Sphere trace [lo, hi] with F(t) = distance - d, 1-Lipschitz. A sample's ball
    // [t - |F|, t + |F|] is certified: clear when F >= h (kept), blocked when F <= -h
    // (dropped). |F| < h is the uncertain band around the boundary: [covered, t + h] is
    // dropped (every point there has F < 2h: that is the resolution). `covered` is how far
    // the line is classified. Two accelerations, neither of which weakens the certificate:
    // - over-relaxation: the next sample goes to t + w|F| with w > 1 chosen from the slope
    //   of F between the last two samples, and is accepted only if its ball reaches back
    //   to `covered`; otherwise it is redone at `covered` (plain sphere tracing);
    // - capped queries: Embree's point query is cheap when nothing lies within the cap and
    //   costly when the nearest surface is far, so each query asks only for the ball it
    //   can use next (a few times the last radius); a capped answer is a lower bound of the
    //   distance, hence still a valid certificate.
    double covered = lo, t = lo;
    double tPrev = 0, FPrev = 0;
    bool havePrev = false;
    double w = 1;
    V3 hint;
    bool haveHint = false;
    for (long step = 0; step < kMaxSteps; ++step) {
      const double need = std::max(hi - t, t - covered) + 2 * h;
      const double want = std::min(need, havePrev ? std::max(4 * h, 3 * std::fabs(FPrev) * w) : std::max(4 * h, 8 * d));
      // The last closest point bounds this distance from above: querying within that bound
      // (it is found again, so the answer is still exact) visits fewer triangles.
      const V3 p = s.a + u * t;
      const double dt = dAt(t);
      double cap = dt + want * K;
      if (haveHint) cap = std::min(cap, norm(p - hint) * (1 + 1e-9) + hintPad);
      const Scene::Nearest nr = scene.closestPoint(p, cap);
      if (nr.found) hint = nr.point, haveHint = true;
      const double F = ((nr.found ? nr.distance : cap) - dt) / K;
      const double r = std::fabs(F);
      if (t > covered && t - r > covered) {  // the relaxed sample left a gap: redo it plainly
        t = covered;
        w = 1;
        havePrev = false;
        continue;
      }
      if (F >= h) {
        keep(std::max(lo, t - F), std::min(hi, t + F));
        covered = std::max(covered, t + F);
      } else if (F <= -h) {
        covered = std::max(covered, t + r);
      } else {
        covered = std::max(covered, t + h);
      }
      if (covered >= hi) break;
      // Over-relaxation factor from the local slope s of F (linear model): the next ball
      // just reaches back when w = 2/(1-s) on the clear side and w = 2/(1+s) on the blocked
      // side; take 90% of that, within [1, 4]. (Near a boundary the surface is close to
      // planar at the scale of d, so misses, which cost one extra query, are rare.)
      w = 1;
      if (havePrev && t != tPrev && r >= h) {
        const double sl = std::clamp((F - FPrev) / (t - tPrev), -0.95, 0.95);
        w = std::clamp(0.9 * 2 / (F > 0 ? 1 - sl : 1 + sl), 1.0, 4.0);
      }
      const double next = r >= h ? std::max(covered, t + w * r) : covered;
      tPrev = t;
      FPrev = F;
      havePrev = true;
      t = std::min(next, hi);
    }
    if (hi < L) keep(hi, L);
    for (auto [a, b] : kept)
      if (b - a >= h) out.push_back(piece(s, a / L, b / L));
  });
}

// ------------------------------------------------------------------ minSurfaceDistance

double minSurfaceDistance(const Mesh& part, const Scene& scene) {
  const size_t nv = part.V.size(), nf = part.F.size(), n = nv + nf;
  for (const auto& f : part.F)
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv)
      throw GeomError("minSurfaceDistance: a triangle refers to a missing vertex");
  // Every query is capped at the best distance so far (shared between the threads): a sample
  // farther than that costs little, and a closer one is found exactly. Threads as for erode:
  // a part has hundreds of thousands of samples, enough to pay for starting them.
  std::atomic<double> best{kInf};
  auto lower = [&](double d) {
    double b = best.load(std::memory_order_relaxed);
    while (d < b && !best.compare_exchange_weak(b, d, std::memory_order_relaxed)) {}
  };
  auto work = [&](size_t lo, size_t hi) {
    double mine = best.load(std::memory_order_relaxed);
    auto sample = [&](V3 q) {
      const double d = scene.distance(q, mine);
      if (d < mine) mine = d;
    };
    for (size_t i = lo; i < hi; ++i) {
      mine = std::min(mine, best.load(std::memory_order_relaxed));
      if (i < nv) {
        sample(part.V[i]);
      } else {
        const auto& f = part.F[i - nv];
        const V3 a = part.V[f[0]], b = part.V[f[1]], c = part.V[f[2]];
        sample((a + b + c) / 3.0);
        sample((a + b) * 0.5);
        sample((b + c) * 0.5);
        sample((c + a) * 0.5);
      }
    }
    lower(mine);
  };
  parallelFor(n, 4096, [&](size_t lo, size_t hi, unsigned) { work(lo, hi); });
  return best.load();
}

}  // namespace gk
