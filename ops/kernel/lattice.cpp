// lattice.cpp: the frame-building kernels over gk::Lines: clip, carve, erode, split, prism,
// and the union-volume estimate of overlapping prisms. Parameters are documented in lattice.h.
#include "lattice.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>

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

// Number of worker threads for n independent items, each costing about `perItem` ray casts.
unsigned workers(size_t n) {
  unsigned hw = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  return n >= 256 ? hw : 1;
}

// Runs fn(seg, out) over segs on workers(n) threads, each writing its own output, and
// concatenates them in input order (so the result does not depend on the thread count).
// Only used for carve and erode, where bench_lattice showed it pays (see there).
template <class Fn>
Lines parallelMap(const Lines& segs, Fn fn) {
  const size_t n = segs.size();
  const unsigned T = workers(n);
  if (T == 1) {
    Lines out;
    out.reserve(n + n / 4);
    for (const Seg& s : segs) fn(s, out);
    return out;
  }
  std::vector<Lines> parts(T);
  std::vector<std::exception_ptr> errors(T);
  std::vector<std::thread> pool;
  // Interleaved blocks balance the work: the cost per segment varies wildly with how close
  // it runs to the artefact.
  constexpr size_t kBlock = 64;
  std::atomic<size_t> next{0};
  std::vector<std::vector<std::pair<size_t, Lines>>> blocks(T);
  for (unsigned w = 0; w < T; ++w)
    pool.emplace_back([&, w] {
      try {
        for (;;) {
          size_t b = next.fetch_add(1);
          size_t lo = b * kBlock;
          if (lo >= n) break;
          size_t hi = std::min(n, lo + kBlock);
          Lines out;
          out.reserve(hi - lo + 8);
          for (size_t i = lo; i < hi; ++i) fn(segs[i], out);
          blocks[w].emplace_back(b, std::move(out));
        }
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<Lines*> ordered((n + kBlock - 1) / kBlock, nullptr);
  size_t total = 0;
  for (auto& bl : blocks)
    for (auto& [b, ls] : bl) {
      ordered[b] = &ls;
      total += ls.size();
    }
  Lines out;
  out.reserve(total);
  for (Lines* ls : ordered)
    if (ls) out.insert(out.end(), ls->begin(), ls->end());
  return out;
}

// Slab clip of p(s) = o + d*s, s in [s0, s1], against [lo, hi]; false if nothing is left.
bool slab(V3 o, V3 d, V3 lo, V3 hi, double& s0, double& s1) {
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
  int k = 0;
  double ax = std::fabs(f.w.x), ay = std::fabs(f.w.y), az = std::fabs(f.w.z);
  if (ay < ax && ay <= az) k = 1;
  else if (az < ax && az < ay) k = 2;
  V3 e{0, 0, 0};
  e[k] = 1;
  f.u = normalized(cross(f.w, e));
  f.v = cross(f.w, f.u);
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
  return parallelMap(segs, [&](const Seg& s, Lines& out) {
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

Lines erode(const Lines& segs, const Scene& scene, double d, double resolution) {
  if (!(d > 0)) {
    Lines out;
    out.reserve(segs.size());
    for (const Seg& s : segs)
      if (finite(s.a) && finite(s.b) && norm(s.b - s.a) > 0) out.push_back(s);
    return out;
  }
  const double h = resolution > 0 ? resolution : std::max(1e-3 * d, 1e-9 * scene.scale());
  // Points outside the artefact's box grown by `grow` are farther than d from it.
  const double grow = d * (1 + 1e-9) + 1e-9 * scene.scale();
  const Box& sb = scene.bounds();
  const V3 glo = sb.min - V3{grow, grow, grow}, ghi = sb.max + V3{grow, grow, grow};
  constexpr long kMaxSteps = 2000000;  // per segment; past it the rest of the trace is dropped

  return parallelMap(segs, [&](const Seg& s, Lines& out) {
    if (!finite(s.a) || !finite(s.b)) return;
    const double L = norm(s.b - s.a);
    if (!(L >= h)) return;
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
    // Sphere trace [lo, hi]. F = distance - d. F >= h: [t-F, t+F] is certified clear; step F.
    // F <= -h: nothing in [t, t-F) can be clear; step -F. Otherwise step h (the uncertain
    // band of width < 2h around the boundary is given up: that is the resolution).
    double t = lo;
    bool atEnd = false;
    for (long step = 0; step < kMaxSteps; ++step) {
      const V3 p = s.a + u * t;
      const double D = scene.distance(p, d + (hi - t) + 2 * h);
      const double F = D - d;
      double adv;
      if (F >= h) {
        keep(std::max(lo, t - F), std::min(hi, t + F));
        if (t + F >= hi) break;
        adv = F;
      } else {
        adv = F <= -h ? -F : h;
      }
      if (atEnd) break;
      t += adv;
      if (t >= hi) {
        t = hi;
        atEnd = true;
      }
    }
    if (hi < L) keep(hi, L);
    for (auto [a, b] : kept)
      if (b - a >= h) out.push_back(piece(s, a / L, b / L));
  });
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

struct P2 {
  double x, y;
};

// Convex hull (Andrew's monotone chain), counter-clockwise, no repeated end point.
void hull2(std::vector<P2>& pts, std::vector<P2>& out) {
  std::sort(pts.begin(), pts.end(), [](P2 a, P2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  out.assign(2 * pts.size() + 1, {});
  auto crossz = [](P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && crossz(out[k - 2], out[k - 1], pts[i]) <= 0) --k;
    out[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && crossz(out[k - 2], out[k - 1], pts[i]) <= 0) --k;
    out[k++] = pts[i];
  }
  out.resize(k > 1 ? k - 1 : k);
}

// One prism in the ray frame: face planes n.p <= c and its projected outline.
struct VPrism {
  uint32_t plane0, nplanes;  // into the shared plane array
  uint32_t hull0, nhull;     // into the shared outline array
  int row0, row1;            // grid rows its outline spans
};
struct VPlane {
  double nx, ny, nz, c;
};

}  // namespace

UnionVolumeInfo unionVolume(const Lines& segs, double radius, int sides, double spacing) {
  checkSides(sides);
  UnionVolumeInfo info;
  const Ring ring(sides);
  const int n = sides;

  // The ray frame: rays run along Z, a fixed direction no lattice strut is parallel to.
  const V3 Z = normalized(V3{0.2113, 0.3347, 0.9183});
  const V3 X = normalized(cross(Z, V3{1, 0, 0})), Y = cross(Z, X);

  std::vector<VPrism> prisms;
  std::vector<VPlane> planes;
  std::vector<P2> outline;
  prisms.reserve(segs.size());
  planes.reserve(segs.size() * (n + 2));
  std::vector<V3> w(2 * n), q(2 * n);
  std::vector<P2> pts(2 * n), hull;
  double area = 0;
  double minY = kInf, maxY = -kInf, minX = kInf, maxX = -kInf;
  for (const Seg& s : segs) {
    if (!prismVertices(s, radius, ring, w.data())) continue;
    info.sumVolume += prismVolume(s, radius, sides);
    for (int k = 0; k < 2 * n; ++k) {
      q[k] = {dot(w[k], X), dot(w[k], Y), dot(w[k], Z)};
      pts[k] = {q[k].x, q[k].y};
    }
    VPrism p{uint32_t(planes.size()), uint32_t(n + 2), uint32_t(outline.size()), 0, 0, 0};
    auto addPlane = [&](V3 a, V3 b, V3 c) {
      V3 nr = cross(b - a, c - a);
      planes.push_back({nr.x, nr.y, nr.z, dot(nr, a)});
    };
    for (int k = 0; k < n; ++k) addPlane(q[k], q[(k + 1) % n], q[n + (k + 1) % n]);  // outward, as in prism()
    addPlane(q[n], q[n + 1], q[n + 2]);                                                // cap at b
    addPlane(q[0], q[2], q[1]);                                                        // cap at a
    hull2(pts, hull);
    double a2 = 0;
    for (size_t i = 0; i < hull.size(); ++i) {
      const P2 &h0 = hull[i], &h1 = hull[(i + 1) % hull.size()];
      a2 += h0.x * h1.y - h1.x * h0.y;
      minX = std::min(minX, h0.x);
      maxX = std::max(maxX, h0.x);
      minY = std::min(minY, h0.y);
      maxY = std::max(maxY, h0.y);
    }
    area += 0.5 * std::fabs(a2);
    p.nhull = uint32_t(hull.size());
    outline.insert(outline.end(), hull.begin(), hull.end());
    prisms.push_back(p);
  }
  info.prisms = prisms.size();
  if (prisms.empty()) return info;

  // Spacing: radius/8 by default, coarsened to keep the number of ray-prism intervals
  // (about outline area / h^2) under the budget.
  constexpr double kBudget = 4e7;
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
  info.spacing = h;
  const double x0 = minX, y0 = minY;
  const int NX = int(std::ceil((maxX - minX) / h)) + 1, NY = int(std::ceil((maxY - minY) / h)) + 1;

  // Bin prisms by bands of rows.
  constexpr int kBand = 16;
  const int nbands = (NY + kBand - 1) / kBand;
  std::vector<uint32_t> bandCount(nbands + 1, 0);
  for (auto& p : prisms) {
    double ylo = kInf, yhi = -kInf;
    for (uint32_t i = 0; i < p.nhull; ++i) {
      ylo = std::min(ylo, outline[p.hull0 + i].y);
      yhi = std::max(yhi, outline[p.hull0 + i].y);
    }
    p.row0 = std::max(0, int(std::ceil((ylo - y0) / h - 0.5)));
    p.row1 = std::min(NY - 1, int(std::floor((yhi - y0) / h - 0.5)));
    if (p.row0 > p.row1) continue;
    for (int b = p.row0 / kBand; b <= p.row1 / kBand; ++b) ++bandCount[b + 1];
  }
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
  struct Iv {
    uint32_t col;
    double t0, t1;
  };

  auto doBand = [&](int band, std::vector<Iv>& ivs, std::vector<Iv>& sorted, std::vector<uint32_t>& count) {
    BandResult res;
    const int r0 = band * kBand, r1 = std::min(NY - 1, r0 + kBand - 1);
    for (int row = r0; row <= r1; ++row) {
      const double y = y0 + (row + 0.5) * h;
      ivs.clear();
      for (uint32_t li = bandCount[band]; li < bandCount[band + 1]; ++li) {
        const VPrism& p = prisms[bandList[li]];
        if (row < p.row0 || row > p.row1) continue;
        // The outline's extent along this row.
        double xlo = kInf, xhi = -kInf;
        const P2* o = &outline[p.hull0];
        for (uint32_t i = 0; i < p.nhull; ++i) {
          P2 a = o[i], b = o[(i + 1) % p.nhull];
          if (!((a.y <= y && y <= b.y) || (b.y <= y && y <= a.y))) continue;
          if (a.y == b.y) {  // an edge along the row
            xlo = std::min({xlo, a.x, b.x});
            xhi = std::max({xhi, a.x, b.x});
          } else {
            const double x = a.x + (b.x - a.x) * ((y - a.y) / (b.y - a.y));
            xlo = std::min(xlo, x);
            xhi = std::max(xhi, x);
          }
        }
        if (!(xlo <= xhi)) continue;
        const int c0 = std::max(0, int(std::ceil((xlo - x0) / h - 0.5)));
        const int c1 = std::min(NX - 1, int(std::floor((xhi - x0) / h - 0.5)));
        const VPlane* pl = &planes[p.plane0];
        for (int c = c0; c <= c1; ++c) {
          const double x = x0 + (c + 0.5) * h;
          double t0 = -kInf, t1 = kInf;
          for (uint32_t k = 0; k < p.nplanes; ++k) {
            const VPlane& P = pl[k];
            const double rhs = P.c - P.nx * x - P.ny * y;
            if (P.nz > 0) t1 = std::min(t1, rhs / P.nz);
            else if (P.nz < 0) t0 = std::max(t0, rhs / P.nz);
            else if (rhs < 0) t1 = -kInf;
          }
          if (t1 > t0) ivs.push_back({uint32_t(c), t0, t1});
        }
      }
      if (ivs.empty()) continue;
      // Counting sort by column, then by entry within each column.
      uint32_t cmin = ivs[0].col, cmax = ivs[0].col;
      for (const Iv& v : ivs) {
        cmin = std::min(cmin, v.col);
        cmax = std::max(cmax, v.col);
      }
      const uint32_t span = cmax - cmin + 1;
      count.assign(span + 1, 0);
      for (const Iv& v : ivs) ++count[v.col - cmin + 1];
      for (uint32_t c = 0; c < span; ++c) count[c + 1] += count[c];
      sorted.resize(ivs.size());
      for (const Iv& v : ivs) sorted[count[v.col - cmin]++] = v;
      for (size_t i = 0; i < sorted.size();) {
        size_t j = i + 1;
        while (j < sorted.size() && sorted[j].col == sorted[i].col) ++j;
        ++res.rays;
        if (j - i >= 2) {
          std::sort(sorted.begin() + i, sorted.begin() + j, [](const Iv& a, const Iv& b) { return a.t0 < b.t0; });
          double sum = 0, uni = 0, cs = sorted[i].t0, ce = sorted[i].t1;
          for (size_t k = i; k < j; ++k) {
            sum += sorted[k].t1 - sorted[k].t0;
            if (sorted[k].t0 > ce) {
              uni += ce - cs;
              cs = sorted[k].t0;
              ce = sorted[k].t1;
            } else {
              ce = std::max(ce, sorted[k].t1);
            }
          }
          uni += ce - cs;
          const double ex = std::max(0.0, sum - uni);
          res.fine += ex;
          if (row % 2 == 0 && sorted[i].col % 2 == 0) res.coarse += ex;
        }
        i = j;
      }
    }
    results[band] = res;
  };

  // Bands are independent; two threads halve the time on the 2-core machine.
  const unsigned T = std::max(1u, std::min<unsigned>(std::min(8u, std::thread::hardware_concurrency()), unsigned(nbands)));
  std::atomic<int> next{0};
  auto worker = [&] {
    std::vector<Iv> ivs, sorted;
    std::vector<uint32_t> count;
    for (int b; (b = next.fetch_add(1)) < nbands;) doBand(b, ivs, sorted, count);
  };
  if (T == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < T; ++i) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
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
