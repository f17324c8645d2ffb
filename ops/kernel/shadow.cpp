// shadow.cpp: the artefact seen along a direction (Shadow) and demoulding by it (demould, fit.h).
#include "fit.h"
#include "work.h"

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

namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

// The smallest float not below x: stored shadow heights never understate the surface.
float roundUp(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// Sliding-window maximum over a row with half-width h (van Herk / Gil-Werman: two passes,
// O(n) whatever h), max-ed into out. The row is padded with h empty cells at each end so that
// every window has the full width 2h+1 and spans at most two blocks: exact.
void rowMax(const float* a, int n, int h, std::vector<float>& ext, std::vector<float>& pre, std::vector<float>& suf,
            float* out) {
  if (h == 0) {
    for (int i = 0; i < n; i++) out[i] = std::max(out[i], a[i]);
    return;
  }
  const int W = 2 * h + 1, m = n + 2 * h;
  ext.assign(m, kNone);
  std::copy(a, a + n, ext.begin() + h);
  pre.resize(m);
  suf.resize(m);
  for (int i = 0; i < m; i++) pre[i] = (i % W == 0) ? ext[i] : std::max(pre[i - 1], ext[i]);
  for (int i = m - 1; i >= 0; i--) suf[i] = (i == m - 1 || (i + 1) % W == 0) ? ext[i] : std::max(suf[i + 1], ext[i]);
  for (int i = 0; i < n; i++) out[i] = std::max(out[i], std::max(suf[i], pre[i + 2 * h]));
}

// Clips the convex polygon in (n points of u, v, w) to lo <= p[ax] <= hi into out (tmp is
// scratch); returns the count. A triangle clipped by two slabs has at most 7 points.
int clipSlab(const double (*in)[3], int n, int ax, double lo, double hi, double (*out)[3], double (*tmp)[3]) {
  auto clip = [ax](const double(*src)[3], int m, double lim, double sign, double(*dst)[3]) {
    int k = 0;
    for (int i = 0; i < m; i++) {
      const double* P = src[i];
      const double* Q = src[(i + 1) % m];
      double fp = sign * (P[ax] - lim), fq = sign * (Q[ax] - lim);
      if (fp >= 0) {
        dst[k][0] = P[0];
        dst[k][1] = P[1];
        dst[k][2] = P[2];
        k++;
      }
      if ((fp >= 0) != (fq >= 0)) {
        double t = fp / (fp - fq);
        for (int c = 0; c < 3; c++) dst[k][c] = P[c] + (Q[c] - P[c]) * t;
        k++;
      }
    }
    return k;
  };
  int m = clip(in, n, lo, 1, tmp);
  if (m == 0) return 0;
  return clip(tmp, m, hi, -1, out);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Shadow

Shadow::Shadow(const Mesh& mesh, V3 dir, double radius, double cell, Shadow* opposite) {
  w_ = normalized(dir);
  if (!(norm(w_) > 0.5)) throw GeomError("a direction must be non-zero");
  if (!(radius >= 0) || !std::isfinite(radius)) throw GeomError("the demoulding distance must be 0 or more");
  perpendicularFrame(w_, u_, v_);
  double umin = INFINITY, umax = -INFINITY, vmin_ = INFINITY, vmax_ = -INFINITY;
  for (const V3& p : mesh.V) {
    double pu = dot(p, u_), pv = dot(p, v_);
    if (!std::isfinite(pu) || !std::isfinite(pv)) continue;
    umin = std::min(umin, pu);
    umax = std::max(umax, pu);
    vmin_ = std::min(vmin_, pv);
    vmax_ = std::max(vmax_, pv);
  }
  if (!(umin <= umax)) {
    nu_ = nv_ = 0;
    return;
  }
  // The default cell: radius / 8, but no finer than 1/1500 of the extent (about 2 M cells), so a
  // 2.7 m statue (demosthenes in metres) costs what a 30 cm one does instead of a hundred times
  // the cells; the over-removal it allows (about 2.8 cells) stays small against its cells.
  const double extent = std::max(umax - umin, vmax_ - vmin_);
  cell_ = cell > 0 ? cell : std::max(radius > 0 ? radius / 8 : 0.0, extent / 1500);
  if (!(cell_ > 0)) cell_ = 1;
  reach_ = radius + cell_ / 2;
  for (;;) {
    double pad = reach_ + 2 * cell_;
    double nu = std::ceil((umax - umin + 2 * pad) / cell_), nv = std::ceil((vmax_ - vmin_ + 2 * pad) / cell_);
    if (nu * nv <= 16e6) {
      u0_ = umin - pad;
      v0_ = vmin_ - pad;
      nu_ = static_cast<int>(nu);
      nv_ = static_cast<int>(nv);
      break;
    }
    cell_ *= 1.5;
    reach_ = radius + cell_ / 2;
  }
  // Per cell, an upper bound of a.w over the surface points projecting into it. Two threads
  // each take half of the triangles into their own grid, merged after.
  const size_t ncell = size_t(nu_) * nv_;
  // With an opposite shadow (-w, the same grid), bot holds the largest -w per cell as well: one
  // clip gives both (the base's and the summit's shadows of a plane for one raster pass).
  const bool both = opposite != nullptr;
  tick(Cost::Probe, (both ? 2 : 1) * ncell), tick(Cost::Item, mesh.F.size());  // before the raster pass (--max-steps)
  std::vector<float> top(ncell, kNone), top2, bot(both ? ncell : 0, kNone), bot2;
  const size_t nvtx = mesh.V.size();
  auto raster = [&](size_t f0, size_t f1, std::vector<float>& top, std::vector<float>& bot) {
    for (size_t fi = f0; fi < f1; fi++) {
      const auto& f = mesh.F[fi];
      if (f[0] >= nvtx || f[1] >= nvtx || f[2] >= nvtx) continue;
      double pu[3], pv[3], pw[3];
      bool ok = true;
      for (int k = 0; k < 3; k++) {
        const V3& p = mesh.V[f[k]];
        pu[k] = (dot(p, u_) - u0_) / cell_;
        pv[k] = (dot(p, v_) - v0_) / cell_;
        pw[k] = dot(p, w_);
        ok = ok && std::isfinite(pu[k]) && std::isfinite(pv[k]) && std::isfinite(pw[k]);
      }
      if (!ok) continue;
      double maxW = std::max({pw[0], pw[1], pw[2]});
      int i0 = std::max(0, static_cast<int>(std::floor(std::min({pu[0], pu[1], pu[2]}))));
      int i1 = std::min(nu_ - 1, static_cast<int>(std::floor(std::max({pu[0], pu[1], pu[2]}))));
      int j0 = std::max(0, static_cast<int>(std::floor(std::min({pv[0], pv[1], pv[2]}))));
      int j1 = std::min(nv_ - 1, static_cast<int>(std::floor(std::max({pv[0], pv[1], pv[2]}))));
      double minW = std::min({pw[0], pw[1], pw[2]});
      float single = roundUp(maxW);
      if (i0 == i1 && j0 == j1) {
        float& t = top[size_t(j0) * nu_ + i0];
        t = std::max(t, single);
        if (both) bot[size_t(j0) * nu_ + i0] = std::max(bot[size_t(j0) * nu_ + i0], roundUp(-minW));
        continue;
      }
      // Larger triangles: per cell, the largest w over the part of the triangle inside the cell's
      // prism, found by clipping the triangle (in u, v, w) to the prism: first to each row's slab,
      // then the row's strip to each cell. Exact whatever the triangle's slope; the clip planes
      // are pushed out by a hair so rounding only adds cells. (Row strips first: each row's strip
      // is clipped once for all its cells, and the empty cells of the bounding box are never visited.)
      double tri[3][3] = {{pu[0], pv[0], pw[0]}, {pu[1], pv[1], pw[1]}, {pu[2], pv[2], pw[2]}};
      double strip[8][3], piece[8][3], tmp[8][3];
      for (int j = j0; j <= j1; j++) {
        int ns = clipSlab(tri, 3, 1, j - 1e-7, j + 1 + 1e-7, strip, tmp);
        if (ns == 0) continue;
        double smin = INFINITY, smax = -INFINITY, sw = -INFINITY, swl = INFINITY;
        for (int k = 0; k < ns; k++) {
          smin = std::min(smin, strip[k][0]);
          smax = std::max(smax, strip[k][0]);
          sw = std::max(sw, strip[k][2]);
          swl = std::min(swl, strip[k][2]);
        }
        int a0 = std::max(i0, static_cast<int>(std::floor(smin))),
            a1 = std::min(i1, static_cast<int>(std::floor(smax)));
        float* row = &top[size_t(j) * nu_];
        float* brow = both ? &bot[size_t(j) * nu_] : nullptr;
        const double eps = 1e-9 * std::max(std::fabs(maxW), std::fabs(minW));
        if (a0 == a1) {
          row[a0] = std::max(row[a0], roundUp(std::min(maxW, sw) + eps));
          if (both) brow[a0] = std::max(brow[a0], roundUp(-std::max(minW, swl) + eps));
          continue;
        }
        for (int i = a0; i <= a1; i++) {
          int np = clipSlab(strip, ns, 0, i - 1e-7, i + 1 + 1e-7, piece, tmp);
          if (np == 0) continue;
          double hiW = -INFINITY, loW = INFINITY;
          for (int k = 0; k < np; k++) {
            hiW = std::max(hiW, piece[k][2]);
            loW = std::min(loW, piece[k][2]);
          }
          row[i] = std::max(row[i], roundUp(std::min(maxW, hiW) + eps));
          if (both) brow[i] = std::max(brow[i], roundUp(-std::max(minW, loW) + eps));
        }
      }
    }
  };
  const size_t nf = mesh.F.size();
  if (nf > 20000 && maxThreads() > 1) {
    // Two halves of the faces into two grids on the pool, then max-ed: the same grid as one pass.
    top2.assign(ncell, kNone);
    if (both) bot2.assign(ncell, kNone);
    parallelFor(2, 2, [&](size_t b, size_t e, unsigned) {
      for (size_t h = b; h < e; h++) h == 0 ? raster(0, nf / 2, top, bot) : raster(nf / 2, nf, top2, bot2);
    });
    for (size_t k = 0; k < ncell; k++) top[k] = std::max(top[k], top2[k]);
    for (size_t k = 0; k < bot.size(); k++) bot[k] = std::max(bot[k], bot2[k]);
    std::vector<float>().swap(top2);
    std::vector<float>().swap(bot2);
  } else {
    raster(0, nf, top, bot);
  }
  // Dilate by a disk: a point in cell C and a surface point within reach of it lie in cells whose
  // centres are less than reach + cell*sqrt(2) apart.
  double R = reach_ / cell_ + std::sqrt(2.0);
  int K = static_cast<int>(std::ceil(R));
  std::vector<int> half(K + 1);
  for (int dj = 0; dj <= K; dj++) {
    double s = R * R - double(dj) * dj;
    half[dj] = s < 0 ? -1 : static_cast<int>(std::floor(std::sqrt(s)));
  }
  auto dilateInto = [&](const std::vector<float>& top, std::vector<float>& top_) {
    top_.assign(ncell, kNone);
    // Output rows [j0, j1): each source row within K of them is dilated once per distinct
    // half-width and max-ed into the output rows it reaches.
    auto dilate = [&](int j0, int j1) {
      std::vector<float> ext, pre, suf, tmp(nu_);
      for (int r = std::max(0, j0 - K); r < std::min(nv_, j1 + K); r++) {
        const float* row = &top[size_t(r) * nu_];
        bool any = false;
        for (int i = 0; i < nu_ && !any; i++) any = row[i] != kNone;
        if (!any) continue;
        for (int dj = 0; dj <= K; dj++) {
          int h = half[dj];
          if (h < 0) continue;
          bool lo = r - dj >= j0 && r - dj<j1, hi = dj> 0 && r + dj >= j0 && r + dj < j1;
          if (!lo && !hi) continue;
          std::fill(tmp.begin(), tmp.end(), kNone);
          rowMax(row, nu_, h, ext, pre, suf, tmp.data());
          for (int side = 0; side < 2; side++) {
            if (!(side == 0 ? lo : hi)) continue;
            float* out = &top_[size_t(side == 0 ? r - dj : r + dj) * nu_];
            for (int i = 0; i < nu_; i++) out[i] = std::max(out[i], tmp[i]);
          }
        }
      }
    };
    if (ncell > 50000) {
      parallelFor(2, 2, [&](size_t b, size_t e, unsigned) {
        for (size_t h = b; h < e; h++) h == 0 ? dilate(0, nv_ / 2) : dilate(nv_ / 2, nv_);
      });
    } else {
      dilate(0, nv_);
    }
  };
  dilateInto(top, top_);
  if (both) {
    opposite->u_ = u_;
    opposite->v_ = v_;
    opposite->w_ = -w_;
    opposite->u0_ = u0_;
    opposite->v0_ = v0_;
    opposite->cell_ = cell_;
    opposite->reach_ = reach_;
    opposite->nu_ = nu_;
    opposite->nv_ = nv_;
    dilateInto(bot, opposite->top_);
  }
}

bool Shadow::blocked(V3 p) const {
  if (nu_ == 0) return false;
  double fu = (dot(p, u_) - u0_) / cell_, fv = (dot(p, v_) - v0_) / cell_;
  if (!(fu >= 0 && fv >= 0 && fu < nu_ && fv < nv_)) return false;
  float t = top_[size_t(fv) * nu_ + size_t(fu)];
  return t != kNone && double(t) > dot(p, w_) - reach_;
}

// ---------------------------------------------------------------------------------------------
// demould

Lines demould(const Lines& segs, const Shadow& shadow, DemouldStats* stats) {
  DemouldStats st;
  st.segments = segs.size();
  const double s = shadow.cell();
  std::vector<Lines> parts(segs.size());
  std::vector<double> lost(segs.size(), 0);
  parallelFor(segs.size(), 512, [&](size_t b, size_t e, unsigned) {
    std::vector<char> blk;
    for (size_t k = b; k < e; k++) {
      const Seg& g = segs[k];
      V3 d = g.b - g.a;
      double L = norm(d);
      if (!std::isfinite(L)) continue;
      if (!(L / s <= kMaxPieces)) throw GeomError(tooManyPieces(L, s));
      int n = std::max(1, static_cast<int>(std::ceil(L / s)));
      blk.assign(n + 1, 0);
      bool anyBlocked = false;
      for (int i = 0; i <= n; i++) {
        blk[i] = shadow.blocked(g.a + d * (double(i) / n));
        anyBlocked = anyBlocked || blk[i];
      }
      if (!anyBlocked) {
        parts[k].push_back(g);
        continue;
      }
      double keptLen = 0;
      for (int i = 0; i <= n;) {
        if (blk[i]) {
          i++;
          continue;
        }
        int j = i;
        while (j + 1 <= n && !blk[j + 1]) j++;
        double t0 = i == 0 ? 0.0 : (i - 0.5) / n, t1 = j == n ? 1.0 : (j + 0.5) / n;
        if ((t1 - t0) * L > 1e-9 * std::max(1.0, L)) {
          parts[k].push_back(segPiece(g, t0, t1));
          keptLen += (t1 - t0) * L;
        }
        i = j + 1;
      }
      lost[k] = L - keptLen;
    }
  });
  Lines out;
  out.reserve(segs.size());
  for (size_t k = 0; k < segs.size(); k++) {
    if (lost[k] > 0) {
      st.trimmed++;
      st.lengthRemoved += lost[k];
      if (parts[k].empty()) st.removed++;
    }
    out.insert(out.end(), parts[k].begin(), parts[k].end());
  }
  if (stats) *stats = st;
  return out;
}

Lines demould(const Lines& segs, const Mesh& mesh, V3 dir, double d, DemouldStats* stats) {
  Shadow sh(mesh, dir, d);
  return demould(segs, sh, stats);
}

}  // namespace gk
