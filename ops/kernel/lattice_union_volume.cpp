// lattice_union_volume.cpp: the enclosed volume of the union of overlapping prisms: exact prism volumes minus
// the overlap, integrated along parallel rays swept row by row (lattice.h).
#include "lattice_detail.h"
#include "mesh_check.h"
#include "meshclip.h"
#include "work.h"

namespace gk {
using namespace latticedetail;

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
  double area = 0;              // sum of the footprints, for the automatic spacing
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
      for (int k = 0; k < 2 * n; ++k) {
        const double hk = dot(w[k] - bp, bn);
        hmin = std::min(hmin, hk);
        hmax = std::max(hmax, hk);
      }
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
    if (crosses) {                      // the plane, outward along its normal, through bp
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
  if (!std::isfinite(maxX - minX) || !std::isfinite(maxY - minY) || !std::isfinite(area) || !(h > 0) ||
      !std::isfinite(h))
    throw GeomError(
        "unionvolume: the prisms are too large or too far out to integrate (coordinates near the double range)");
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
          if (f.a > 0)
            xhi = std::min(xhi, rhs / f.a);
          else if (f.a < 0)
            xlo = std::max(xlo, rhs / f.a);
          else if (rhs < 0)
            xhi = -kInf;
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
          if (t1 > t0)
            S.cur.push_back({t0, t1, si});
          else
            S.idle.push_back(si);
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

}  // namespace gk
