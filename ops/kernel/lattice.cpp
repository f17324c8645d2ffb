// lattice.cpp: the whole-set operations on gk::Lines that need no artefact: clip to a box, split by a
// plane, bounds, length, translate, scale, and the kernels' thread count. The other lattice kernels
// stand in lattice_*.cpp, one algorithm a file; parameters are documented in lattice.h.
#include "lattice_detail.h"

#include <atomic>
#include <thread>

namespace gk {
using namespace latticedetail;

namespace {

V3 clampToBox(V3 p, V3 lo, V3 hi) {
  return {std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y), std::clamp(p.z, lo.z, hi.z)};
}

}  // namespace

// ------------------------------------------------------------------------------- clip

// Runs keep(item, mn, mx, minLen, out) over items, with the box's corners reordered per axis
// and minLen 1e-9 x its diagonal; nothing is kept when a corner is not finite.
template <class Items, class Keep>
Lines clipEach(const Items& items, V3 lo, V3 hi, Keep keep) {
  const V3 mn = vmin(lo, hi), mx = vmax(lo, hi);
  Lines out;
  if (!finite(mn) || !finite(mx)) return out;
  const double minLen = 1e-9 * norm(mx - mn);
  out.reserve(items.size());
  for (const auto& item : items) keep(item, mn, mx, minLen, out);
  return out;
}

Lines clip(const std::vector<Ray>& rays, V3 lo, V3 hi) {
  return clipEach(rays, lo, hi, [](const Ray& r, V3 mn, V3 mx, double minLen, Lines& out) {
    if (!finite(r.origin) || !finite(r.dir) || norm(r.dir) == 0) return;
    double s0 = 0, s1 = kInf;
    if (!slab(r.origin, r.dir, mn, mx, s0, s1) || !std::isfinite(s1)) return;
    V3 p = clampToBox(r.origin + r.dir * s0, mn, mx), q = clampToBox(r.origin + r.dir * s1, mn, mx);
    if (norm(q - p) <= minLen) return;
    out.push_back({p, q, 0, 0});
  });
}

Lines clip(const Lines& segs, V3 lo, V3 hi) {
  return clipEach(segs, lo, hi, [](const Seg& s, V3 mn, V3 mx, double minLen, Lines& out) {
    if (!finite(s.a) || !finite(s.b)) return;
    double s0 = 0, s1 = 1;
    if (!slab(s.a, s.b - s.a, mn, mx, s0, s1)) return;
    if ((s1 - s0) * norm(s.b - s.a) <= minLen) return;
    Seg p = piece(s, s0, s1);
    p.a = clampToBox(p.a, mn, mx);
    p.b = clampToBox(p.b, mn, mx);
    out.push_back(p);
  });
}

// ------------------------------------------------------------------------------ split

std::pair<Lines, Lines> split(const Lines& segs, const Plane& plane) {
  const double nn = norm(plane.normal);
  if (!(nn > 0) || !std::isfinite(nn) || !finite(plane.point))
    throw GeomError("split: the plane needs a finite, non-zero normal");
  const V3 n = plane.normal / nn;
  Box bb = bounds(segs);
  double sc = bb.empty() ? 1.0 : norm(bb.size()) + std::max(norm(bb.min), norm(bb.max));
  sc = std::max(sc, norm(plane.point));
  const double eps = 1e-12 * sc;
  auto sd = [&](V3 p) { return dot(p - plane.point, n); };

  std::pair<Lines, Lines> r;
  Lines &below = r.first, &above = r.second;
  below.reserve(segs.size() / 2 + 1);
  above.reserve(segs.size() / 2 + 1);
  for (const Seg& s : segs) {
    if (!finite(s.a) || !finite(s.b) || norm(s.b - s.a) == 0) continue;
    const double da = sd(s.a), db = sd(s.b);
    if (std::min(da, db) >= -eps) {  // above, touching, or in the plane
      above.push_back(s);
    } else if (std::max(da, db) <= eps) {
      below.push_back(s);
    } else {  // crosses: cut at the plane, snap the cut point onto it
      const double f = da / (da - db);
      Seg lo = piece(s, 0, f), hi = piece(s, f, 1);
      V3 c = lo.b - n * sd(lo.b);
      lo.b = c;
      hi.a = c;
      if (da < 0) {
        below.push_back(lo);
        above.push_back(hi);
      } else {
        above.push_back(lo);
        below.push_back(hi);
      }
    }
  }
  return r;
}

// ---------------------------------------------------------------------------- helpers

namespace {
std::atomic<unsigned> gThreads{0};
}  // namespace

unsigned maxThreads() {
  unsigned t = gThreads.load();
  return t > 0 ? t : std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
}

void setLatticeThreads(unsigned n) { gThreads = n; }

Box bounds(const Lines& segs) {
  Box b;
  for (const Seg& s : segs) {
    b.add(s.a);
    b.add(s.b);
  }
  return b;
}

double totalLength(const Lines& segs) {
  double L = 0;
  for (const Seg& s : segs) L += norm(s.b - s.a);
  return L;
}

Lines translate(const Lines& segs, V3 t) {
  Lines out(segs);
  for (Seg& s : out) {
    s.a = s.a + t;
    s.b = s.b + t;
  }
  return out;
}

Lines scale(const Lines& segs, double k, V3 c) {
  Lines out(segs);
  for (Seg& s : out) {
    s.a = c + (s.a - c) * k;
    s.b = c + (s.b - c) * k;
    s.ra *= std::fabs(k);
    s.rb *= std::fabs(k);
  }
  return out;
}

Lines scale(const Lines& segs, V3 k) {
  const double g = std::cbrt(std::fabs(k.x * k.y * k.z));
  Lines out(segs);
  for (Seg& s : out) {
    s.a = {s.a.x * k.x, s.a.y * k.y, s.a.z * k.z};
    s.b = {s.b.x * k.x, s.b.y * k.y, s.b.z * k.z};
    s.ra *= g;
    s.rb *= g;
  }
  return out;
}

}  // namespace gk
