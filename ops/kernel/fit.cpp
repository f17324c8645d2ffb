// fit.cpp: capped holes, shadows, demoulding, support and parting-plane candidates (fit.h).
#include "fit.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>
#include <thread>

#include "parallel.h"

namespace gk {

namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

double triArea(V3 a, V3 b, V3 c) { return 0.5 * norm(cross(b - a, c - a)); }

// A segment is cut into at most this many pieces or samples (n is an int; a longer one would be
// hours of queries): past it the operator refuses (rangecheck), naming the lengths.
constexpr double kMaxPieces = 1e9;
std::string tooManyPieces(double L, double piece) {
  char b[200];
  std::snprintf(b, sizeof b, "a segment %.6g mm long would be cut into %.3g pieces of %.3g mm, over the limit of 1e9", L, L / piece, piece);
  return b;
}

// Calls near(midpoint, length) for each of the n equal pieces of segment g whose midpoint is
// within reach of the surface. The distance is 1-Lipschitz, so one query at a piece's midpoint
// settles the pieces around it too: a distance f > reach rules out the next (f - reach) / len
// pieces, f < reach takes in the next (reach - f) / len. On a 60 mm scan with 0.8 mm pieces this
// cuts the queries about 5x (bench_fit: support 89 -> 17 ms, loaded machine).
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
  auto clip = [ax](const double (*src)[3], int m, double lim, double sign, double (*dst)[3]) {
    int k = 0;
    for (int i = 0; i < m; i++) {
      const double* P = src[i];
      const double* Q = src[(i + 1) % m];
      double fp = sign * (P[ax] - lim), fq = sign * (Q[ax] - lim);
      if (fp >= 0) { dst[k][0] = P[0]; dst[k][1] = P[1]; dst[k][2] = P[2]; k++; }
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
// capHoles

Mesh capHoles(const Mesh& mesh, HoleInfo* info) {
  Mesh out;
  if (!capHolesInto(mesh, out, info)) out = mesh;
  return out;
}

bool capHolesInto(const Mesh& mesh, Mesh& out, HoleInfo* info) {
  HoleInfo hi;
  bool copied = false;  // out becomes the mesh at the first cap: a closed scan is never copied
  size_t nv = mesh.V.size();
  if (nv >= (size_t(1) << 31)) throw GeomError("closeholes: the mesh has 2^31 vertices or more");
  // The undirected edges grouped by their smaller vertex (a counting sort), each held as its
  // larger vertex with the top bit set when its triangle runs it from the larger end: 4 bytes
  // an edge. Then each vertex's few edges are sorted, and an edge met once is on the boundary.
  // (It held 16 bytes an edge twice over, as key and ends, sorted: the 1.1M-triangle scan's
  // closeholes ~110 -> ~75 ms, and not copying it when closed ~65 ms.)
  std::vector<uint32_t> at(nv + 1, 0);
  auto eachEdge = [&](auto&& f) {
    for (const auto& t : mesh.F) {
      if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
      for (int k = 0; k < 3; k++)
        if (t[k] != t[(k + 1) % 3]) f(t[k], t[(k + 1) % 3]);
    }
  };
  for (const auto& t : mesh.F)
    if (t[0] < nv && t[1] < nv && t[2] < nv) hi.surfaceArea += triArea(mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]);
  eachEdge([&](uint32_t a, uint32_t b) { at[std::min(a, b) + 1]++; });
  for (size_t v = 0; v < nv; v++) at[v + 1] += at[v];
  constexpr uint32_t kDown = 0x80000000u, kIndex = 0x7FFFFFFFu;
  std::vector<uint32_t> other(at[nv]);
  eachEdge([&](uint32_t a, uint32_t b) { other[at[std::min(a, b)]++] = a < b ? b : (a | kDown); });
  struct E { uint32_t a, b; };  // a boundary edge, in its triangle's direction
  std::vector<E> boundary;
  for (size_t v = 0, b = 0; v < nv; v++) {
    const size_t e = at[v];  // the fill moved each start to the next vertex's
    std::sort(other.begin() + b, other.begin() + e, [](uint32_t x, uint32_t y) { return (x & kIndex) < (y & kIndex); });
    for (size_t i = b; i < e;) {
      size_t j = i + 1;
      while (j < e && (other[j] & kIndex) == (other[i] & kIndex)) j++;
      if (j - i == 1) {
        const uint32_t w = other[i] & kIndex;
        boundary.push_back(other[i] & kDown ? E{w, uint32_t(v)} : E{uint32_t(v), w});
      }
      i = j;
    }
    b = e;
  }
  hi.boundaryEdges = boundary.size();
  if (!boundary.empty()) {
    // Incidence lists of boundary edges per vertex (CSR).
    std::vector<uint32_t> start(nv + 1, 0), inc(boundary.size() * 2);
    for (const E& e : boundary) { start[e.a + 1]++; start[e.b + 1]++; }
    for (size_t v = 0; v < nv; v++) start[v + 1] += start[v];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t k = 0; k < boundary.size(); k++) { inc[fill[boundary[k].a]++] = k; inc[fill[boundary[k].b]++] = k; }
    std::vector<char> used(boundary.size(), 0);
    std::vector<int> pos(nv, -1);      // index of a vertex in the current walk, or -1
    std::vector<uint32_t> walk;
    std::vector<int> dirs;             // +1 when walk edge i runs in its triangle's direction
    // Caps one simple loop (a closed walk that visits no vertex twice).
    auto capLoop = [&](const uint32_t* loop, const int* dir, size_t n) {
      if (n < 3) return;
      long along = 0;
      for (size_t i = 0; i < n; i++) along += dir[i];
      V3 c{0, 0, 0};
      for (size_t i = 0; i < n; i++) c = c + mesh.V[loop[i]];
      c = c / double(n);
      V3 nrm{0, 0, 0};  // Newell's normal: its length is twice the area the loop encloses
      double fan = 0;
      for (size_t i = 0; i < n; i++) {
        V3 p = mesh.V[loop[i]], q = mesh.V[loop[(i + 1) % n]];
        nrm = nrm + cross(p - c, q - c);
        fan += triArea(c, p, q);
      }
      // A loop that encloses next to no area is a crack (both sides of a seam that was never
      // stitched, as in an unwelded scan with T-junctions): its sides already meet, and a fan
      // across it would cut through the solid, so it is left as it is.
      if (0.5 * norm(nrm) < 0.2 * fan) { hi.cracks++; return; }
      nrm = normalized(nrm);
      for (size_t i = 0; i < n; i++) hi.capFlatness = std::max(hi.capFlatness, std::fabs(dot(mesh.V[loop[i]] - c, nrm)));
      if (!copied) out = mesh, copied = true;
      uint32_t ci = static_cast<uint32_t>(out.V.size());
      out.V.push_back(c);
      for (size_t i = 0; i < n; i++) {
        uint32_t p = loop[i], q = loop[(i + 1) % n];
        // The loop's edges run along their triangles' boundary direction; the cap runs against it.
        if (along >= 0) out.F.push_back({ci, q, p});
        else out.F.push_back({ci, p, q});
      }
      hi.capTriangles += n;
      hi.capArea += fan;
      hi.largestCapArea = std::max(hi.largestCapArea, fan);
      hi.loops++;
    };
    for (uint32_t k0 = 0; k0 < boundary.size(); k0++) {
      if (used[k0]) continue;
      // Walk from edge k0 along unused boundary edges. Where several loops meet at a vertex the
      // walk may come back to a vertex it has passed: the stretch since then is a simple loop
      // and is capped on its own, so loops touching at a vertex are never merged into one.
      used[k0] = 1;
      walk.assign(1, boundary[k0].a);
      dirs.assign(1, 1);
      pos[boundary[k0].a] = 0;
      uint32_t cur = boundary[k0].b;
      for (;;) {
        if (pos[cur] >= 0) {
          size_t at = size_t(pos[cur]);
          capLoop(&walk[at], &dirs[at], walk.size() - at);
          for (size_t i = at + 1; i < walk.size(); i++) pos[walk[i]] = -1;
          walk.resize(at + 1);
          dirs.resize(at + 1);
        } else {
          pos[cur] = int(walk.size());
          walk.push_back(cur);
          dirs.push_back(0);
        }
        // Next edge: prefer one that goes on in the triangles' direction.
        uint32_t pick = UINT32_MAX;
        for (uint32_t q = start[cur]; q < start[cur + 1]; q++) {
          uint32_t k = inc[q];
          if (used[k]) continue;
          if (pick == UINT32_MAX || boundary[k].a == cur) pick = k;
          if (boundary[k].a == cur) break;
        }
        if (pick == UINT32_MAX) break;
        used[pick] = 1;
        const E& e = boundary[pick];
        dirs.back() = e.a == cur ? 1 : -1;
        cur = e.a == cur ? e.b : e.a;
      }
      if (walk.size() > 1) hi.openChains++;  // a chain that did not close: nothing sensible to cap
      for (uint32_t v : walk) pos[v] = -1;
    }
  }
  if (info) *info = hi;
  return copied;
}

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
    umin = std::min(umin, pu); umax = std::max(umax, pu);
    vmin_ = std::min(vmin_, pv); vmax_ = std::max(vmax_, pv);
  }
  if (!(umin <= umax)) { nu_ = nv_ = 0; return; }
  // The default cell: radius / 8, but no finer than 1/1500 of the extent (about 2 M cells), so a
  // 2.7 m statue costs what a 30 cm one does (demosthenes in metres: split step 27 -> ~3 s,
  // loaded machine); the over-removal it allows (about 2.8 cells) stays small against its cells.
  const double extent = std::max(umax - umin, vmax_ - vmin_);
  cell_ = cell > 0 ? cell : std::max(radius > 0 ? radius / 8 : 0.0, extent / 1500);
  if (!(cell_ > 0)) cell_ = 1;
  reach_ = radius + cell_ / 2;
  for (;;) {
    double pad = reach_ + 2 * cell_;
    double nu = std::ceil((umax - umin + 2 * pad) / cell_), nv = std::ceil((vmax_ - vmin_ + 2 * pad) / cell_);
    if (nu * nv <= 16e6) {
      u0_ = umin - pad; v0_ = vmin_ - pad;
      nu_ = static_cast<int>(nu); nv_ = static_cast<int>(nv);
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
      pu[k] = (dot(p, u_) - u0_) / cell_; pv[k] = (dot(p, v_) - v0_) / cell_; pw[k] = dot(p, w_);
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
    // are pushed out by a hair so rounding only adds cells. (Row strips first: 2x fewer clips
    // and no empty cells of the bounding box, bench_fit shadow 152 -> ~70 ms, loaded machine.)
    double tri[3][3] = {{pu[0], pv[0], pw[0]}, {pu[1], pv[1], pw[1]}, {pu[2], pv[2], pw[2]}};
    double strip[8][3], piece[8][3], tmp[8][3];
    for (int j = j0; j <= j1; j++) {
      int ns = clipSlab(tri, 3, 1, j - 1e-7, j + 1 + 1e-7, strip, tmp);
      if (ns == 0) continue;
      double smin = INFINITY, smax = -INFINITY, sw = -INFINITY, swl = INFINITY;
      for (int k = 0; k < ns; k++) {
        smin = std::min(smin, strip[k][0]); smax = std::max(smax, strip[k][0]);
        sw = std::max(sw, strip[k][2]); swl = std::min(swl, strip[k][2]);
      }
      int a0 = std::max(i0, static_cast<int>(std::floor(smin))), a1 = std::min(i1, static_cast<int>(std::floor(smax)));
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
        for (int k = 0; k < np; k++) { hiW = std::max(hiW, piece[k][2]); loW = std::min(loW, piece[k][2]); }
        row[i] = std::max(row[i], roundUp(std::min(maxW, hiW) + eps));
        if (both) brow[i] = std::max(brow[i], roundUp(-std::max(minW, loW) + eps));
      }
    }
  }
  };
  const size_t nf = mesh.F.size();
  if (nf > 20000 && std::thread::hardware_concurrency() > 1) {
    top2.assign(ncell, kNone);
    if (both) bot2.assign(ncell, kNone);
    std::thread other([&] { raster(nf / 2, nf, top2, bot2); });
    raster(0, nf / 2, top, bot);
    other.join();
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
        bool lo = r - dj >= j0 && r - dj < j1, hi = dj > 0 && r + dj >= j0 && r + dj < j1;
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
  if (ncell > 50000 && std::thread::hardware_concurrency() > 1) {
    std::thread other([&] { dilate(nv_ / 2, nv_); });
    dilate(0, nv_ / 2);
    other.join();
  } else {
    dilate(0, nv_);
  }
  };
  dilateInto(top, top_);
  if (both) {
    opposite->u_ = u_; opposite->v_ = v_; opposite->w_ = -w_;
    opposite->u0_ = u0_; opposite->v0_ = v0_; opposite->cell_ = cell_; opposite->reach_ = reach_;
    opposite->nu_ = nu_; opposite->nv_ = nv_;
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
      if (!anyBlocked) { parts[k].push_back(g); continue; }
      double keptLen = 0;
      for (int i = 0; i <= n;) {
        if (blk[i]) { i++; continue; }
        int j = i;
        while (j + 1 <= n && !blk[j + 1]) j++;
        double t0 = i == 0 ? 0.0 : (i - 0.5) / n, t1 = j == n ? 1.0 : (j + 0.5) / n;
        if ((t1 - t0) * L > 1e-9 * std::max(1.0, L)) {
          Seg p = g;
          p.a = g.a + d * t0;
          p.b = g.a + d * t1;
          if (g.ra > 0 || g.rb > 0) {
            p.ra = g.ra + (g.rb - g.ra) * t0;
            p.rb = g.ra + (g.rb - g.ra) * t1;
          }
          parts[k].push_back(p);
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

// ---------------------------------------------------------------------------------------------
// removable

// The rays are few (one per artefact vertex) and the part is big (millions of triangles at 24
// cells), so the vertices go into a grid across dir and each triangle, streamed once, tests
// the vertices under its shadow: no acceleration structure over the part. It replaced an Embree
// BVH of the part (built for this one batch of occlusion rays), which held ~100 bytes a
// triangle: Nefertiti at 240 mm, 24 cells, wall 3.0 -> ~1.6 s and peak memory 431 -> ~150 MB;
// at 6 cells ~33 -> ~10 ms CPU.
size_t blockedVertices(const Mesh& part, const Mesh& artefact, V3 dir, double* work) {
  const size_t nv = artefact.V.size();
  if (nv == 0 || part.F.empty()) return 0;
  const double dl = norm(dir);
  if (!(dl > 0) || !std::isfinite(dl)) return 0;
  const V3 d = dir / dl;
  // u, w, d: an orthonormal frame; a point's shadow is (p.u, p.w), its height p.d.
  const V3 helper = std::fabs(d.x) < 0.6 ? V3{1, 0, 0} : V3{0, 1, 0};
  const V3 u = normalized(cross(d, helper)), w = cross(d, u);
  struct P { double x, y, h; };
  std::vector<P> pv(nv);
  double umin = INFINITY, wmin = INFINITY, umax = -INFINITY, wmax = -INFINITY;
  for (size_t k = 0; k < nv; k++) {
    const V3& v = artefact.V[k];
    pv[k] = {dot(v, u), dot(v, w), dot(v, d)};
    if (!std::isfinite(pv[k].x + pv[k].y + pv[k].h)) continue;
    umin = std::min(umin, pv[k].x), umax = std::max(umax, pv[k].x), wmin = std::min(wmin, pv[k].y), wmax = std::max(wmax, pv[k].y);
  }
  if (!(umin <= umax && wmin <= wmax)) return 0;
  // About two vertices a cell, at most 4096 cells a side.
  const double area = std::max((umax - umin) * (wmax - wmin), 1e-300);
  double cs = std::sqrt(2 * area / double(nv));
  cs = std::max({cs, (umax - umin) / 4096, (wmax - wmin) / 4096, 1e-12 * std::max(umax - umin, wmax - wmin), 1e-300});
  const int gx = std::max(1, int(std::floor((umax - umin) / cs)) + 1), gy = std::max(1, int(std::floor((wmax - wmin) / cs)) + 1);
  auto cellX = [&](double x) { return std::clamp(int(std::floor((x - umin) / cs)), 0, gx - 1); };
  auto cellY = [&](double y) { return std::clamp(int(std::floor((y - wmin) / cs)), 0, gy - 1); };
  // Counting sort of the vertices by cell.
  std::vector<uint32_t> start(size_t(gx) * gy + 1, 0), items(nv);
  std::vector<uint32_t> cellOfV(nv, UINT32_MAX);
  for (size_t k = 0; k < nv; k++) {
    if (!std::isfinite(pv[k].x + pv[k].y + pv[k].h)) continue;
    cellOfV[k] = uint32_t(cellY(pv[k].y)) * uint32_t(gx) + uint32_t(cellX(pv[k].x));
    start[cellOfV[k] + 1]++;
  }
  for (size_t c = 1; c < start.size(); c++) start[c] += start[c - 1];
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < nv; k++)
      if (cellOfV[k] != UINT32_MAX) items[fill[cellOfV[k]]++] = uint32_t(k);
  }
  // Per cell, the lowest vertex: a triangle wholly below it blocks none of the cell's vertices.
  std::vector<double> lowest(size_t(gx) * gy, INFINITY);
  for (size_t k = 0; k < nv; k++)
    if (cellOfV[k] != UINT32_MAX) lowest[cellOfV[k]] = std::min(lowest[cellOfV[k]], pv[k].h);
  // And per block of 8 x 8 cells, and overall: most of a half's triangles are below every
  // vertex near them, and these reject them before any row is walked: pullblocked's 2 calls,
  // main job ~22 -> ~8 ms CPU, Nefertiti at 240 mm and 24 cells ~600 -> ~250 ms.
  constexpr int kBlock = 8;
  const int bgx = (gx + kBlock - 1) / kBlock, bgy = (gy + kBlock - 1) / kBlock;
  std::vector<double> blockLowest(size_t(bgx) * bgy, INFINITY);
  double lowestAll = INFINITY;
  for (int j = 0; j < gy; j++)
    for (int i = 0; i < gx; i++) {
      double& b = blockLowest[size_t(j / kBlock) * bgx + i / kBlock];
      b = std::min(b, lowest[size_t(j) * gx + i]);
      lowestAll = std::min(lowestAll, b);
    }
  const unsigned nt = std::max(1u, maxThreads());
  std::vector<std::vector<uint8_t>> blocked(nt, std::vector<uint8_t>(nv, 0));
  std::vector<double> visited(nt, 0);
  const size_t pn = part.V.size();
  parallelFor(part.F.size(), 4096, [&](size_t b, size_t e, unsigned wk) {
    uint8_t* hit = blocked[wk].data();
    double seen = 0;  // the work, summed here: visited[] entries share a cache line between threads
    for (size_t f = b; f < e; f++) {
      const auto& t = part.F[f];
      if (t[0] >= pn || t[1] >= pn || t[2] >= pn) continue;
      const V3 &A = part.V[t[0]], &B = part.V[t[1]], &C = part.V[t[2]];
      const double ah = dot(A, d), bh = dot(B, d), ch = dot(C, d);
      const double hmax = std::max({ah, bh, ch});
      if (hmax < lowestAll) continue;  // below every vertex
      const double ax = dot(A, u), ay = dot(A, w), bx = dot(B, u), by = dot(B, w), cx = dot(C, u), cy = dot(C, w);
      const double area2 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
      if (!(std::fabs(area2) > 0) || !std::isfinite(area2 + ah + bh + ch)) continue;  // edge-on or broken
      const double tx0 = std::min({ax, bx, cx}), tx1 = std::max({ax, bx, cx});
      const double ty0 = std::min({ay, by, cy}), ty1 = std::max({ay, by, cy});
      if (tx1 < umin || tx0 > umax || ty1 < wmin || ty0 > wmax) continue;
      const int i0 = cellX(tx0), i1 = cellX(tx1), j0 = cellY(ty0), j1 = cellY(ty1);
      bool reaches = false;  // is some block under the triangle's box lower than its top?
      for (int bj = j0 / kBlock; bj <= j1 / kBlock && !reaches; bj++)
        for (int bi = i0 / kBlock; bi <= i1 / kBlock && !reaches; bi++) reaches = hmax >= blockLowest[size_t(bj) * bgx + bi];
      if (!reaches) continue;
      const double sgn = area2 > 0 ? 1 : -1;
      const double ex[3] = {ax, bx, cx}, ey[3] = {ay, by, cy};
      const double pad = 1e-6 * cs;
      seen += 8;
      for (int j = j0; j <= j1; j++) {
        // Only the cells of this row that the triangle crosses: its x-range inside the row's
        // strip (padded by a hair, so rounding adds cells and never drops one). A strut's long
        // thin triangles lie diagonally across the grid, and their bounding boxes were mostly
        // empty cells. With the per-cell lowest vertex below, the main job's pullblocked (2 calls)
        // went from ~50 to ~22 ms CPU.
        int a0 = i0, a1 = i1;
        if (j0 < j1) {
          const double ylo = j == 0 ? -INFINITY : wmin + j * cs - pad;
          const double yhi = j == gy - 1 ? INFINITY : wmin + (j + 1) * cs + pad;
          double xlo = INFINITY, xhi = -INFINITY;
          for (int k = 0; k < 3; k++) {
            const double px = ex[k], py = ey[k], qx = ex[(k + 1) % 3], qy = ey[(k + 1) % 3];
            double t0 = 0, t1 = 1;
            if (py == qy) {
              if (py < ylo || py > yhi) continue;
            } else {
              double s0 = (ylo - py) / (qy - py), s1 = (yhi - py) / (qy - py);
              if (s0 > s1) std::swap(s0, s1);
              t0 = std::max(t0, s0), t1 = std::min(t1, s1);
              if (!(t0 <= t1)) continue;
            }
            const double x0 = px + (qx - px) * t0, x1 = px + (qx - px) * t1;
            xlo = std::min({xlo, x0, x1}), xhi = std::max({xhi, x0, x1});
          }
          if (!(xlo <= xhi)) continue;
          a0 = std::max(i0, cellX(xlo - pad)), a1 = std::min(i1, cellX(xhi + pad));
        }
        seen += double(a1 - a0 + 1);
        for (int i = a0; i <= a1; i++) {
          const size_t c = size_t(j) * size_t(gx) + size_t(i);
          if (hmax < lowest[c]) continue;
          seen += start[c + 1] - start[c];
          for (uint32_t q = start[c]; q < start[c + 1]; q++) {
            const uint32_t k = items[q];
            if (hit[k]) continue;
            const P& p = pv[k];
            if (p.h > hmax) continue;  // the triangle is wholly behind the vertex
            // Inside the shadow, edges included (a ray along a shared edge is blocked).
            const double e0 = sgn * ((bx - ax) * (p.y - ay) - (by - ay) * (p.x - ax));
            const double e1 = sgn * ((cx - bx) * (p.y - by) - (cy - by) * (p.x - bx));
            const double e2 = sgn * ((ax - cx) * (p.y - cy) - (ay - cy) * (p.x - cx));
            if (e0 < 0 || e1 < 0 || e2 < 0) continue;
            // The triangle's height over the vertex's shadow, by barycentric weights.
            const double sum = e0 + e1 + e2;
            const double th = (e1 * ah + e2 * bh + e0 * ch) / sum;
            if (th >= p.h) hit[k] = 1;
          }
        }
      }
    }
    visited[wk] += seen;
  });
  if (work) {
    *work = double(nv) + double(gx) * double(gy);
    for (double x : visited) *work += x;
  }
  size_t count = 0;
  for (size_t k = 0; k < nv; k++) {
    bool any = false;
    for (unsigned t = 0; t < nt; t++) any |= blocked[t][k] != 0;
    count += any;
  }
  return count;
}

// ---------------------------------------------------------------------------------------------
// support

double supportLength(const Lines& segs, const Scene& scene, double reach, double piece) {
  if (piece <= 0) piece = reach / 8;
  if (!(piece > 0)) return 0;
  std::vector<double> per(segs.size(), 0);
  parallelFor(segs.size(), 64, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; k++) nearPieces(segs[k], scene, reach, piece, [&](V3, double len) { per[k] += len; });
  });
  double total = 0;
  for (double x : per) total += x;
  return total;
}

// ---------------------------------------------------------------------------------------------
// node balls

Lines failingBalls(const Lines& balls, const Scene& scene, double clearance) {
  std::vector<char> bad(balls.size(), 0);
  parallelFor(balls.size(), 4000, [&](size_t b, size_t e, unsigned) {
    for (size_t k = b; k < e; k++) {
      double need = std::max(balls[k].ra, balls[k].rb) + clearance;
      bad[k] = scene.distance(balls[k].a, need) < need;
    }
  });
  Lines out;
  for (size_t k = 0; k < balls.size(); k++)
    if (bad[k]) out.push_back(balls[k]);
  return out;
}

Lines cutBalls(const Lines& segs, const Lines& balls, double extra, double* work) {
  if (balls.empty()) return segs;
  double tested = double(balls.size());
  // Balls sorted by x, so each segment tests only those whose x range it can reach.
  std::vector<Seg> bs(balls.begin(), balls.end());
  std::sort(bs.begin(), bs.end(), [](const Seg& p, const Seg& q) { return p.a.x < q.a.x; });
  double rmax = 0;
  for (const Seg& b : bs) rmax = std::max(rmax, std::max(b.ra, b.rb) + extra);
  Lines out;
  std::vector<std::pair<double, double>> cuts;
  for (const Seg& g : segs) {
    V3 d = g.b - g.a;
    double L2 = dot(d, d);
    double x0 = std::min(g.a.x, g.b.x) - rmax, x1 = std::max(g.a.x, g.b.x) + rmax;
    auto it = std::lower_bound(bs.begin(), bs.end(), x0, [](const Seg& p, double x) { return p.a.x < x; });
    cuts.clear();
    tested += 4;
    for (; it != bs.end() && it->a.x <= x1; ++it) {
      tested += 1;
      double rr = std::max(it->ra, it->rb) + extra;
      if (L2 <= 0) {
        if (norm(g.a - it->a) < rr) cuts.push_back({0, 1});
        continue;
      }
      // |a + t d - c| < rr: a quadratic in t
      V3 f = g.a - it->a;
      double bq = dot(f, d), cq = dot(f, f) - rr * rr;
      double disc = bq * bq - L2 * cq;
      if (disc <= 0) continue;
      double sq = std::sqrt(disc);
      double t0 = (-bq - sq) / L2, t1 = (-bq + sq) / L2;
      if (t1 <= 0 || t0 >= 1) continue;
      cuts.push_back({std::max(0.0, t0), std::min(1.0, t1)});
    }
    if (cuts.empty()) { out.push_back(g); continue; }
    std::sort(cuts.begin(), cuts.end());
    double t = 0;
    auto emit = [&](double u0, double u1) {
      if ((u1 - u0) * std::sqrt(L2) <= 1e-9 * std::max(1.0, std::sqrt(L2))) return;
      Seg p = g;
      p.a = g.a + d * u0;
      p.b = g.a + d * u1;
      if (g.ra > 0 || g.rb > 0) { p.ra = g.ra + (g.rb - g.ra) * u0; p.rb = g.ra + (g.rb - g.ra) * u1; }
      out.push_back(p);
    };
    for (const auto& c : cuts) {
      if (c.first > t) emit(t, c.first);
      t = std::max(t, c.second);
    }
    if (t < 1) emit(t, 1);
  }
  if (work) *work = tested;
  return out;
}

// ---------------------------------------------------------------------------------------------
// certified clearance

ClearanceCert certifyClearance(const Mesh& part, const Scene& scene, double clearance, int depth) {
  struct Acc { double lb = INFINITY, meas = INFINITY; std::vector<V3> failing; size_t q = 0; };
  const unsigned nt = std::max(1u, maxThreads());
  std::vector<Acc> acc(nt);
  const size_t nv = part.V.size();
  parallelFor(part.F.size(), 4000, [&](size_t b, size_t e, unsigned w) {
    Acc& A = acc[w];
    struct T { V3 a, b, c; int level; };
    std::vector<T> stack;
    for (size_t k = b; k < e; k++) {
      const auto& f = part.F[k];
      if (f[0] >= nv || f[1] >= nv || f[2] >= nv) continue;
      stack.push_back({part.V[f[0]], part.V[f[1]], part.V[f[2]], 0});
      while (!stack.empty()) {
        T t = stack.back();
        stack.pop_back();
        V3 m = (t.a + t.b + t.c) / 3.0;
        double R = std::max({norm(t.a - m), norm(t.b - m), norm(t.c - m)});
        // Enough to know: is m farther than clearance + R? (the query stops early beyond that)
        double need = clearance + R;
        const double cap = std::max(need, A.meas);
        // Bounds [flo, fhi] on m's distance (10% tolerance: far points open few leaves),
        // exact where the answer could lower the measured minimum or lies astride need or
        // clearance; elsewhere the decisions below are the same as with the exact distance.
        // Nefertiti, 6 cells: clearanceof 33 -> ~23 ms CPU, same results.
        Scene::Bounds fb = scene.distanceBounds(m, cap, 0.1);
        if (fb.hi == INFINITY) fb.hi = fb.lo;  // nothing within cap: lo is cap, as an exact query gives
        if (fb.lo < A.meas || (fb.lo < need && fb.hi >= need) || (fb.lo <= clearance && fb.hi > clearance))
          fb.lo = fb.hi = scene.distance(m, cap);
        const double flo = fb.lo, fhi = fb.hi;
        A.q++;
        A.meas = std::min(A.meas, fhi);  // unchanged when bounded: then fhi >= flo >= meas
        // flo >= need (the query's cap included) means every point of t clears; compared on
        // flo itself so that rounding in flo - R cannot turn a capped answer into a miss.
        if (flo >= need) { A.lb = std::min(A.lb, std::max(clearance, flo - R)); continue; }
        // fhi <= clearance: a real shortfall (m itself is too near); else refine, down to depth
        // levels (the leaves' reach halves each level: 16 levels take a 100 mm sleeve
        // triangle to 2 um)
        if (fhi <= clearance || t.level >= depth) {
          A.lb = std::min(A.lb, flo - R);
          A.failing.push_back(m);
          continue;
        }
        V3 ab = (t.a + t.b) * 0.5, bc = (t.b + t.c) * 0.5, ca = (t.c + t.a) * 0.5;
        stack.push_back({t.a, ab, ca, t.level + 1});
        stack.push_back({ab, t.b, bc, t.level + 1});
        stack.push_back({ca, bc, t.c, t.level + 1});
        stack.push_back({ab, bc, ca, t.level + 1});
      }
    }
  });
  // The vertices too, for the measured minimum (each query stops at the smallest seen so far).
  double seen = INFINITY;
  for (auto& A : acc) seen = std::min(seen, A.meas);
  std::vector<double> vmin(nt, seen);
  parallelFor(nv, 4000, [&](size_t b, size_t e, unsigned w) {
    double& m = vmin[w];
    for (size_t k = b; k < e; k++) m = std::min(m, scene.distance(part.V[k], m));
  });
  ClearanceCert c;
  for (double m : vmin) c.measured = std::min(c.measured, m);
  c.queries = nv;
  for (auto& A : acc) {
    c.lowerBound = std::min(c.lowerBound, A.lb);
    c.measured = std::min(c.measured, A.meas);
    c.failing.insert(c.failing.end(), A.failing.begin(), A.failing.end());
    c.queries += A.q;
  }
  if (part.F.empty()) c.lowerBound = c.measured = INFINITY;
  c.certified = c.lowerBound >= clearance;
  return c;
}

Lines ballsHolding(const Lines& balls, const std::vector<V3>& points) {
  Lines out;
  for (const Seg& b : balls) {
    double R = std::max(b.ra, b.rb);
    for (V3 p : points)
      if (norm(p - b.a) <= R) { out.push_back(b); break; }
  }
  return out;
}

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
  struct Piece { V3 mid; double len; };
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
    struct P { double pos, kb, ks; };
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
      size_t idx = std::lower_bound(ps.begin(), ps.end(), h, [](const P& a, double x) { return a.pos < x; }) - ps.begin();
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
