// lattice.cpp: the frame-building kernels over gk::Lines: clip, carve, erode, split, prism,
// and the union-volume estimate of overlapping prisms. Parameters are documented in lattice.h.
#include "lattice.h"
#include "work.h"
#include "mesh_check.h"
#include "meshclip.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>

#include "parallel.h"

namespace gk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(V3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The piece of s between the fractions f0 <= f1 of its length, radii interpolated. The
// original end points are reused exactly at f = 0 and f = 1.
Seg piece(const Seg& s, double f0, double f1) {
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

V3 clampToBox(V3 p, V3 lo, V3 hi) {
  return {std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y), std::clamp(p.z, lo.z, hi.z)};
}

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

// The polygon frame of a segment: unit axis w and a right-handed (u, v, w), with u taken
// perpendicular to the coordinate axis least aligned with w, so it never degenerates.
struct Frame {
  V3 u, v, w;
  double length;
};
bool segmentFrame(const Seg& s, Frame& f) {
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

void checkSides(int sides) {
  if (sides < 3 || sides > 64) throw GeomError("prism sides must be between 3 and 64, got " + std::to_string(sides));
}

// End radii of the prism for s: its own when > 0, else `radius`.
void endRadii(const Seg& s, double radius, double& ra, double& rb) {
  ra = s.ra > 0 ? s.ra : radius;
  rb = s.rb > 0 ? s.rb : radius;
  if (!(ra > 0) || !(rb > 0) || !std::isfinite(ra) || !std::isfinite(rb))
    throw GeomError("prism radius must be a positive number (segment has no radius of its own)");
}

// Writes the 2n prism vertices of s (ring at a, then ring at b); false when degenerate.
bool prismVertices(const Seg& s, double radius, const Ring& ring, V3* out) {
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

}  // namespace

// ------------------------------------------------------------------------------- clip

Lines clip(const std::vector<Ray>& rays, V3 lo, V3 hi) {
  V3 mn = vmin(lo, hi), mx = vmax(lo, hi);
  Lines out;
  if (!finite(mn) || !finite(mx)) return out;
  const double minLen = 1e-9 * norm(mx - mn);
  out.reserve(rays.size());
  for (const Ray& r : rays) {
    if (!finite(r.origin) || !finite(r.dir) || norm(r.dir) == 0) continue;
    double s0 = 0, s1 = kInf;
    if (!slab(r.origin, r.dir, mn, mx, s0, s1) || !std::isfinite(s1)) continue;
    V3 p = clampToBox(r.origin + r.dir * s0, mn, mx), q = clampToBox(r.origin + r.dir * s1, mn, mx);
    if (norm(q - p) <= minLen) continue;
    out.push_back({p, q, 0, 0});
  }
  return out;
}

Lines clip(const Lines& segs, V3 lo, V3 hi) {
  V3 mn = vmin(lo, hi), mx = vmax(lo, hi);
  Lines out;
  if (!finite(mn) || !finite(mx)) return out;
  const double minLen = 1e-9 * norm(mx - mn);
  out.reserve(segs.size());
  for (const Seg& s : segs) {
    if (!finite(s.a) || !finite(s.b)) continue;
    double s0 = 0, s1 = 1;
    if (!slab(s.a, s.b - s.a, mn, mx, s0, s1)) continue;
    if ((s1 - s0) * norm(s.b - s.a) <= minLen) continue;
    Seg p = piece(s, s0, s1);
    p.a = clampToBox(p.a, mn, mx);
    p.b = clampToBox(p.b, mn, mx);
    out.push_back(p);
  }
  return out;
}

// ------------------------------------------------------------------------------ carve

Lines carve(const Lines& segs, const Scene& scene, CarveMode mode, double minLength) {
  const double minLen = minLength > 0 ? minLength : 1e-6 * scene.scale();
  // Threads: one ray per segment (~0.3-1 us) only pays for large sets. bench_lattice, 2
  // cores: 4k segments 1.9 ms on one thread vs 2.7 ms on two; 16k segments 15 vs 8.7 ms.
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

  // Threads: ~12 distance queries per segment near the artefact, so even small sets gain;
  // bench_lattice, 2 cores: 1k segments 46 ms on one thread vs 21 ms on two.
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
      if (!kept.empty() && a <= kept.back().second) kept.back().second = std::max(kept.back().second, b);
      else kept.emplace_back(a, b);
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
      // (it is found again, so the answer is still exact) visits fewer triangles. Nefertiti
      // at 60 mm, 6 cells, one thread: erode 49 -> 44 ms CPU (median of 5 runs of 10).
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
    if (f[0] >= nv || f[1] >= nv || f[2] >= nv) throw GeomError("minSurfaceDistance: a triangle refers to a missing vertex");
  // Every query is capped at the best distance so far (shared between the threads): a sample
  // farther than that costs little, and a closer one is found exactly (~60 ns a sample on the
  // Nefertiti job's base: 41k triangles, 190k samples, 15-20 ms on one core). Threads as for
  // erode: they pay on a quiet machine and for the 1M-triangle scan's halves.
  std::atomic<double> best{kInf};
  auto lower = [&](double d) {
    double b = best.load(std::memory_order_relaxed);
    while (d < b && !best.compare_exchange_weak(b, d, std::memory_order_relaxed)) {
    }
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

// ------------------------------------------------------------------------------ split

std::pair<Lines, Lines> split(const Lines& segs, const Plane& plane) {
  const double nn = norm(plane.normal);
  if (!(nn > 0) || !std::isfinite(nn) || !finite(plane.point)) throw GeomError("split: the plane needs a finite, non-zero normal");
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

// ------------------------------------------------------------------------------ prism

Mesh prism(const Lines& segs, double radius, int sides) {
  checkSides(sides);
  const Ring ring(sides);
  const uint32_t n = uint32_t(sides);
  Mesh m;
  if (double(segs.size()) * 2 * n >= double(0xFFFFFFFFu)) throw GeomError("prism: too many segments for one mesh");
  m.V.reserve(segs.size() * 2 * n);
  m.F.reserve(segs.size() * (4 * n - 4));
  std::vector<V3> ringV(2 * n);
  for (const Seg& s : segs) {
    if (!prismVertices(s, radius, ring, ringV.data())) continue;
    const uint32_t A = uint32_t(m.V.size()), B = A + n;
    m.V.insert(m.V.end(), ringV.begin(), ringV.end());
    for (uint32_t k = 0; k < n; ++k) {  // sides, outward for the right-handed (u, v, w)
      uint32_t k1 = (k + 1) % n;
      m.F.push_back({A + k, A + k1, B + k1});
      m.F.push_back({A + k, B + k1, B + k});
    }
    for (uint32_t k = 1; k + 1 < n; ++k) {  // caps: +w at b, -w at a
      m.F.push_back({B, B + k, B + k + 1});
      m.F.push_back({A, A + k + 1, A + k});
    }
  }
  return m;
}

double prismVolume(const Seg& s, double radius, int sides) {
  checkSides(sides);
  if (!finite(s.a) || !finite(s.b)) return 0;
  double L = norm(s.b - s.a);
  if (!(L > 0)) return 0;
  double ra, rb;
  endRadii(s, radius, ra, rb);
  const double k = 0.5 * sides * std::sin(2 * std::numbers::pi / sides);  // n-gon area / r^2
  const double Aa = k * ra * ra, Ab = k * rb * rb;
  return L / 3 * (Aa + Ab + std::sqrt(Aa * Ab));
}

// --------------------------------------------------------------------- unionVolume

namespace {

// One prism in the ray frame, where the rays run along z. A face n.p <= c bounds z by
// (c - nx x - ny y) / nz: from below for an entry face (nz < 0), from above for an exit face
// (nz > 0). A face parallel to the rays bounds the (x, y) of the rays that can meet the
// prism instead. Which columns of a row to try comes from a cheap conservative footprint:
// the vertices' bounding box intersected with the band of half-width R (the larger end
// radius) around the projected axis; rays outside the true outline just get empty intervals.
struct VPlane {  // entry/exit faces: z bound = c + a x + b y; parallel faces: a x + b y <= c
  double a, b, c;
};
struct VPrism {
  uint32_t plane0, nenter, nexit, nside;  // into the plane array: entry, exit, parallel faces
  double xmin, xmax, ymin, ymax;          // bounding box of the projected vertices
  double px, py, slope, half;             // band: |x - (px + (y - py) slope)| <= half
  bool band;                              // false when the projected axis is nearly horizontal
  int row0, row1;                         // grid rows of the bounding box
};

}  // namespace

UnionVolumeInfo unionVolume(const Lines& segs, double radius, int sides, double spacing, const Plane* below) {
  checkSides(sides);
  UnionVolumeInfo info;
  const Ring ring(sides);
  const int n = sides;

  // The ray frame: rays run along Z, a fixed direction no lattice strut is parallel to.
  const V3 Z = normalized(V3{0.2113, 0.3347, 0.9183});
  const V3 X = normalized(cross(Z, V3{1, 0, 0})), Y = cross(Z, X);

  std::vector<VPrism> prisms;
  std::vector<VPlane> planes;
  prisms.reserve(segs.size());
  planes.reserve(segs.size() * (n + 2));
  std::vector<V3> w(2 * n), q(2 * n);
  std::vector<VPlane> faces, sideFaces;
  double area = 0;  // sum of the footprints, for the automatic spacing
  V3 bn{0, 0, 0}, bp{0, 0, 0};  // the half-space kept (h <= 0), unit normal
  if (below) {
    if (!(norm(below->normal) > 0)) throw GeomError("unionvolume: the plane needs a non-zero normal");
    bn = normalized(below->normal);
    bp = below->point;
  }
  double minY = kInf, maxY = -kInf, minX = kInf, maxX = -kInf;
  for (const Seg& s : segs) {
    if (!prismVertices(s, radius, ring, w.data())) continue;
    // with a half-space, a prism past it is left out and one crossing it gets its plane as a face
    bool crosses = false;
    if (below) {
      double hmin = kInf, hmax = -kInf;
      for (int k = 0; k < 2 * n; ++k) { const double hk = dot(w[k] - bp, bn); hmin = std::min(hmin, hk); hmax = std::max(hmax, hk); }
      if (hmin >= 0) continue;
      crosses = hmax > 0;
    }
    if (crosses) {
      const Mesh pm = prism(Lines{s}, radius, sides);
      info.sumVolume += signedVolume(pm) - pastPlane(pm, *below).volume;
    } else {
      info.sumVolume += prismVolume(s, radius, sides);
    }
    VPrism p{};
    p.plane0 = uint32_t(planes.size());
    p.xmin = p.ymin = kInf;
    p.xmax = p.ymax = -kInf;
    for (int k = 0; k < 2 * n; ++k) {
      q[k] = {dot(w[k], X), dot(w[k], Y), dot(w[k], Z)};
      p.xmin = std::min(p.xmin, q[k].x);
      p.xmax = std::max(p.xmax, q[k].x);
      p.ymin = std::min(p.ymin, q[k].y);
      p.ymax = std::max(p.ymax, q[k].y);
    }
    faces.clear();
    sideFaces.clear();
    auto addFace = [&](V3 a, V3 b, V3 c) {  // outward normal by the winding, as in prism()
      V3 nr = cross(b - a, c - a);
      if (std::fabs(nr.z) <= 1e-9 * norm(nr)) {
        sideFaces.push_back({nr.x, nr.y, dot(nr, a)});
        return;
      }
      faces.push_back({-nr.x / nr.z, -nr.y / nr.z, dot(nr, a) / nr.z});
      if (nr.z < 0) std::swap(faces.back(), faces[p.nenter++]);  // keep entry faces first
    };
    for (int k = 0; k < n; ++k) addFace(q[k], q[(k + 1) % n], q[n + (k + 1) % n]);
    addFace(q[n], q[n + 1], q[n + 2]);  // cap at b
    addFace(q[0], q[2], q[1]);          // cap at a
    if (crosses) {  // the plane, outward along its normal, through bp
      const V3 nr{dot(bn, X), dot(bn, Y), dot(bn, Z)}, a{dot(bp, X), dot(bp, Y), dot(bp, Z)};
      if (std::fabs(nr.z) <= 1e-9 * norm(nr)) {
        sideFaces.push_back({nr.x, nr.y, dot(nr, a)});
      } else {
        faces.push_back({-nr.x / nr.z, -nr.y / nr.z, dot(nr, a) / nr.z});
        if (nr.z < 0) std::swap(faces.back(), faces[p.nenter++]);
      }
    }
    p.nexit = uint32_t(faces.size()) - p.nenter;
    p.nside = uint32_t(sideFaces.size());
    planes.insert(planes.end(), faces.begin(), faces.end());
    planes.insert(planes.end(), sideFaces.begin(), sideFaces.end());
    double ra, rb;
    endRadii(s, radius, ra, rb);
    const double R = std::max(ra, rb);
    const V3 pa{dot(s.a, X), dot(s.a, Y), 0}, pb{dot(s.b, X), dot(s.b, Y), 0};
    const double dx = pb.x - pa.x, dy = pb.y - pa.y, len2 = std::hypot(dx, dy);
    p.band = std::fabs(dy) > 1e-9 * len2 && len2 > 0;
    if (p.band) {
      p.px = pa.x;
      p.py = pa.y;
      p.slope = dx / dy;
      p.half = R * len2 / std::fabs(dy) * (1 + 1e-12);
    }
    area += 2 * R * len2 + std::numbers::pi * R * R;
    minX = std::min(minX, p.xmin);
    maxX = std::max(maxX, p.xmax);
    minY = std::min(minY, p.ymin);
    maxY = std::max(maxY, p.ymax);
    prisms.push_back(p);
  }
  info.prisms = prisms.size();
  if (prisms.empty()) return info;

  // Spacing: radius/8 by default, coarsened to keep the number of ray-prism intervals
  // (about footprint area / h^2) under the budget: 1e7 takes ~0.3 s on one core. Coarser
  // rays lose little on a whole lattice, whose many nodes average the sampling error out:
  // bench_lattice's 24-cell octet frame (19k prisms) gives the same volume within 1e-5 at
  // spacing radius/8 and radius (the single-node Steinmetz test needs radius/8 for 1%).
  constexpr double kBudget = 1e7;
  double h = spacing;
  if (!(h > 0)) {
    double rmin = kInf;
    for (const Seg& s : segs) {
      double ra, rb;
      if (!finite(s.a) || !finite(s.b) || norm(s.b - s.a) == 0) continue;
      endRadii(s, radius, ra, rb);
      rmin = std::min({rmin, ra, rb});
    }
    h = std::max(rmin / 8, std::sqrt(area / kBudget));
  }
  // Guard against absurd requests: at most ~1e6 rows or columns and ~4e9 intervals.
  h = std::max({h, std::max(maxX - minX, maxY - minY) / 1e6, std::sqrt(area / 4e9)});
  // Coordinates near the double range overflow the extents (inf - inf): nothing to integrate
  // on (UBSan found the NaN reaching an int below, in fuzz_eval's corpus).
  if (!std::isfinite(maxX - minX) || !std::isfinite(maxY - minY) || !std::isfinite(area) || !(h > 0) || !std::isfinite(h))
    throw GeomError("unionvolume: the prisms are too large or too far out to integrate (coordinates near the double range)");
  info.spacing = h;
  info.work = area / (h * h);
  const double x0 = minX, y0 = minY;
  const int NX = int(std::ceil((maxX - minX) / h)) + 1, NY = int(std::ceil((maxY - minY) / h)) + 1;

  // Bin prisms by bands of rows.
  constexpr int kBand = 16;
  const int nbands = (NY + kBand - 1) / kBand;
  std::vector<uint32_t> bandCount(nbands + 1, 0);
  for (auto& p : prisms) {
    p.row0 = std::max(0, int(std::ceil((p.ymin - y0) / h - 0.5)));
    p.row1 = std::min(NY - 1, int(std::floor((p.ymax - y0) / h - 0.5)));
    if (p.row0 > p.row1) continue;
    for (int b = p.row0 / kBand; b <= p.row1 / kBand; ++b) ++bandCount[b + 1];
    info.work += 4.0 * (p.row1 - p.row0 + 1);  // each row it spans looks at it
  }
  // The rows are walked even where a thin prism covers few cells (fuzz_eval: radii near 1e116
  // gave a million rows and ~6 ms a call, while the intervals counted stayed few).
  info.work += 2.0 * NY;
  tick(units(info.work));  // the sweep's intervals, known now: --max-steps stops it before it starts
  for (int b = 0; b < nbands; ++b) bandCount[b + 1] += bandCount[b];
  std::vector<uint32_t> bandList(bandCount[nbands]);
  {
    std::vector<uint32_t> fill(bandCount.begin(), bandCount.end() - 1);
    for (uint32_t i = 0; i < prisms.size(); ++i) {
      const auto& p = prisms[i];
      if (p.row0 > p.row1) continue;
      for (int b = p.row0 / kBand; b <= p.row1 / kBand; ++b) bandList[fill[b]++] = i;
    }
  }

  struct BandResult {
    double fine = 0, coarse = 0;
    size_t rays = 0;
  };
  std::vector<BandResult> results(nbands);

  // Per-thread scratch. A row is swept column by column: the prisms whose outline covers
  // the column are "active"; each gives one interval on the column's ray. The active list
  // is kept in the order of the previous column's sorted intervals, so the insertion sort
  // per column is nearly linear (neighbouring rays meet the prisms in the same order).
  struct Span {
    int c0, c1;
    uint32_t prism, base;  // base: offset of its per-row face constants in `bases`
  };
  struct Cur {
    double t0, t1;
    uint32_t span;
  };
  struct Scratch {
    std::vector<Span> spans;
    std::vector<double> bases;
    std::vector<uint32_t> active, idle;
    std::vector<Cur> cur;
  };

  auto doBand = [&](int band, Scratch& S) {
    BandResult res;
    const int r0 = band * kBand, r1 = std::min(NY - 1, r0 + kBand - 1);
    for (int row = r0; row <= r1; ++row) {
      const double y = y0 + (row + 0.5) * h;
      S.spans.clear();
      S.bases.clear();
      for (uint32_t li = bandCount[band]; li < bandCount[band + 1]; ++li) {
        const VPrism& p = prisms[bandList[li]];
        if (row < p.row0 || row > p.row1) continue;
        // A bounded prism has faces the ray enters and leaves by; one without (its planes
        // rounded to vertical, radii near 1e116: fuzz_eval, an out-of-range index under
        // _GLIBCXX_ASSERTIONS) gives no interval.
        if (p.nenter == 0 || p.nexit == 0) continue;
        // The columns worth trying on this row.
        double xlo = p.xmin, xhi = p.xmax;
        if (p.band) {
          const double xc = p.px + (y - p.py) * p.slope;
          xlo = std::max(xlo, xc - p.half);
          xhi = std::min(xhi, xc + p.half);
        }
        const VPlane* pl = &planes[p.plane0];
        for (uint32_t k = p.nenter + p.nexit; k < p.nenter + p.nexit + p.nside; ++k) {
          const VPlane& f = pl[k];  // f.a x + f.b y <= f.c
          const double rhs = f.c - f.b * y;
          if (f.a > 0) xhi = std::min(xhi, rhs / f.a);
          else if (f.a < 0) xlo = std::max(xlo, rhs / f.a);
          else if (rhs < 0) xhi = -kInf;
        }
        if (!(xlo <= xhi)) continue;
        const int c0 = std::max(0, int(std::ceil((xlo - x0) / h - 0.5)));
        const int c1 = std::min(NX - 1, int(std::floor((xhi - x0) / h - 0.5)));
        if (c0 > c1) continue;
        // Per row, each face's z bound is linear in x: base + a x.
        S.spans.push_back({c0, c1, bandList[li], uint32_t(S.bases.size())});
        for (uint32_t k = 0; k < p.nenter + p.nexit; ++k) {
          S.bases.push_back(pl[k].c + pl[k].b * y);
          S.bases.push_back(pl[k].a);
        }
      }
      if (S.spans.empty()) continue;
      std::sort(S.spans.begin(), S.spans.end(), [](const Span& a, const Span& b) { return a.c0 < b.c0; });
      S.active.clear();
      size_t nextSpan = 0;
      int c = S.spans[0].c0;
      for (;;) {
        if (S.active.empty()) {
          if (nextSpan == S.spans.size()) break;
          c = std::max(c, S.spans[nextSpan].c0);
        }
        while (nextSpan < S.spans.size() && S.spans[nextSpan].c0 <= c) S.active.push_back(uint32_t(nextSpan++));
        const double x = x0 + (c + 0.5) * h;
        S.cur.clear();
        S.idle.clear();
        for (uint32_t si : S.active) {
          const Span& sp = S.spans[si];
          if (sp.c1 < c) continue;  // finished: leaves the active list
          const VPrism& p = prisms[sp.prism];
          const double* bs = S.bases.data() + sp.base;  // (base, a) per face
          double t0 = -kInf, t1 = kInf;
          for (uint32_t k = 0; k < p.nenter; ++k) t0 = std::max(t0, bs[2 * k] + bs[2 * k + 1] * x);
          for (uint32_t k = p.nenter; k < p.nenter + p.nexit; ++k) t1 = std::min(t1, bs[2 * k] + bs[2 * k + 1] * x);
          if (t1 > t0) S.cur.push_back({t0, t1, si});
          else S.idle.push_back(si);
        }
        // Insertion sort by entry (nearly sorted already).
        for (size_t i = 1; i < S.cur.size(); ++i) {
          Cur v = S.cur[i];
          size_t j = i;
          for (; j > 0 && S.cur[j - 1].t0 > v.t0; --j) S.cur[j] = S.cur[j - 1];
          S.cur[j] = v;
        }
        S.active.clear();
        for (const Cur& v : S.cur) S.active.push_back(v.span);
        S.active.insert(S.active.end(), S.idle.begin(), S.idle.end());
        if (!S.cur.empty()) {
          ++res.rays;
          if (S.cur.size() >= 2) {
            double sum = 0, uni = 0, cs = S.cur[0].t0, ce = S.cur[0].t1;
            for (const Cur& v : S.cur) {
              sum += v.t1 - v.t0;
              if (v.t0 > ce) {
                uni += ce - cs;
                cs = v.t0;
                ce = v.t1;
              } else {
                ce = std::max(ce, v.t1);
              }
            }
            uni += ce - cs;
            const double ex = std::max(0.0, sum - uni);
            res.fine += ex;
            if (row % 2 == 0 && c % 2 == 0) res.coarse += ex;
          }
        }
        ++c;
      }
    }
    results[band] = res;
  };

  // Bands are independent; two threads halve the time on the 2-core machine.
  std::vector<Scratch> scratch(std::max(1u, maxThreads()));
  parallelFor(size_t(nbands), 2, [&](size_t lo, size_t hi, unsigned w) {
    for (size_t b = lo; b < hi; ++b) doBand(int(b), scratch[w]);
  });
  double fine = 0, coarse = 0;
  for (const auto& r : results) {
    fine += r.fine;
    coarse += r.coarse;
    info.rays += r.rays;
  }
  info.overlap = fine * h * h;
  const double overlapCoarse = coarse * 4 * h * h;
  info.volume = info.sumVolume - info.overlap;
  info.errorEstimate = std::fabs(info.overlap - overlapCoarse);
  return info;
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
