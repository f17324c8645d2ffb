// coverage.cpp: see coverage.h.
#include "coverage.h"

#include "fit.h"

#include <algorithm>

#include "scene.h"

namespace gk {

namespace {
double segDist(V3 p, const Seg& s) {
  V3 d = s.b - s.a;
  double L2 = dot(d, d), t = L2 > 0 ? std::clamp(dot(p - s.a, d) / L2, 0.0, 1.0) : 0.0;
  return norm(p - (s.a + d * t));
}
}  // namespace

SegmentGrid::SegmentGrid(const Lines& segs, double cell) : segs_(segs), g_(cell) {
  if (!(g_ > 0)) throw GeomError("coverage: the grid cell must be positive");
  Box b;
  for (auto& s : segs) {
    b.add(s.a);
    b.add(s.b);
  }
  if (b.empty()) return;
  lo_ = b.min;
  V3 sz = b.max - b.min;
  auto n = [&](double x) { return std::max(1, int(std::ceil(x / g_)) + 1); };
  nx_ = n(sz.x), ny_ = n(sz.y), nz_ = n(sz.z);
  if (double(nx_) * ny_ * nz_ > 5e7) throw GeomError("coverage: the grid would be too large; use a larger cell");
  const long cells = long(nx_) * ny_ * nz_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (cell, segment)
  for (uint32_t k = 0; k < segs.size(); k++) {
    const Seg& s = segs[k];
    const int steps = std::max(1, int(std::ceil(norm(s.b - s.a) / (0.5 * g_))));
    long last = -1;
    for (int t = 0; t <= steps; t++) {
      V3 p = s.a + (s.b - s.a) * (double(t) / steps) - lo_;
      int i = std::clamp(int(p.x / g_), 0, nx_ - 1), j = std::clamp(int(p.y / g_), 0, ny_ - 1),
          kk = std::clamp(int(p.z / g_), 0, nz_ - 1);
      long c = cellOf(i, j, kk);
      if (c != last) pairs.push_back({uint32_t(c), k});
      last = c;
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  start_.assign(size_t(cells) + 1, 0);
  for (auto& pr : pairs) start_[pr.first + 1]++;
  for (long c = 0; c < cells; c++) start_[c + 1] += start_[c];
  items_.resize(pairs.size());
  for (size_t q = 0; q < pairs.size(); q++) items_[q] = pairs[q].second;  // sorted by cell already
}

double SegmentGrid::distance(V3 p, double maxDist) const {
  if (segs_.empty()) return maxDist;
  V3 q = p - lo_;
  const int ci = int(std::floor(q.x / g_)), cj = int(std::floor(q.y / g_)), ck = int(std::floor(q.z / g_));
  double best = maxDist;
  const int rmax = int(std::ceil(maxDist / g_)) + 2;
  for (int r = 0; r <= rmax; r++) {
    // every segment point lies within g/4 of a sample; a sample in ring r is at least (r-1) g away
    if ((r - 1) * g_ - 0.25 * g_ > best) break;
    for (int k = ck - r; k <= ck + r; k++) {
      if (k < 0 || k >= nz_) continue;
      for (int j = cj - r; j <= cj + r; j++) {
        if (j < 0 || j >= ny_) continue;
        const bool edge = k == ck - r || k == ck + r || j == cj - r || j == cj + r;
        for (int i = ci - r; i <= ci + r; i += (edge ? 1 : std::max(1, 2 * r))) {
          if (i < 0 || i >= nx_) continue;
          const long c = cellOf(i, j, k);
          for (uint32_t s = start_[c]; s < start_[c + 1]; s++) best = std::min(best, segDist(p, segs_[items_[s]]));
        }
      }
    }
  }
  return best;
}

void SegmentGrid::near(V3 p, double r, std::vector<uint32_t>& out) const {
  out.clear();
  if (segs_.empty()) return;
  V3 q = p - lo_;
  const int R = int(std::ceil(r / g_)) + 1;
  const int ci = int(std::floor(q.x / g_)), cj = int(std::floor(q.y / g_)), ck = int(std::floor(q.z / g_));
  for (int k = std::max(0, ck - R); k <= std::min(nz_ - 1, ck + R); k++)
    for (int j = std::max(0, cj - R); j <= std::min(ny_ - 1, cj + R); j++)
      for (int i = std::max(0, ci - R); i <= std::min(nx_ - 1, ci + R); i++) {
        const long c = cellOf(i, j, k);
        for (uint32_t s = start_[c]; s < start_[c + 1]; s++)
          if (segDist(p, segs_[items_[s]]) <= r) out.push_back(items_[s]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

Coverage coverage(const Lines& segs, const Mesh& mesh, double reach, double cap, const Scene* solid, double offset) {
  Coverage cv;
  Box b;
  for (auto& s : segs) {
    b.add(s.a);
    b.add(s.b);
  }
  const double cell = b.empty() ? 1.0 : std::max(0.5, std::min(reach, norm(b.max - b.min) / 50));
  SegmentGrid grid(segs, cell);
  cv.faceDistance.resize(mesh.F.size());
  cv.maxDistance = 0;
  std::vector<char> outer(mesh.V.size(), 0);
  std::vector<double> t;
  const V3 ray = normalized(V3(0.31, 0.47, 0.83));  // off the axes: rarely along a scan's edges
  for (size_t f = 0; f < mesh.F.size(); f++) {
    const V3 &A = mesh.V[mesh.F[f][0]], &B = mesh.V[mesh.F[f][1]], &C = mesh.V[mesh.F[f][2]];
    const V3 nrm = cross(B - A, C - A);
    const double a = 0.5 * norm(nrm);
    const V3 c = (A + B + C) / 3.0;
    if (solid && a > 0) {
      solid->hits(c + normalized(nrm) * offset, ray, 0, INFINITY, t);
      if (t.size() % 2 == 1) {
        cv.innerArea += a;
        cv.faceDistance[f] = -1;
        continue;
      }
    }
    for (int k = 0; k < 3; k++) outer[mesh.F[f][k]] = 1;
    const double d = grid.distance(c, cap);
    cv.faceDistance[f] = d;
    cv.area += a;
    if (d <= reach) cv.coveredArea += a;
    if (d > cv.maxDistance) {
      cv.maxDistance = d;
      cv.worst = c;
    }
  }
  for (size_t v = 0; v < mesh.V.size(); v++) {
    if (!outer[v]) continue;
    const double d = grid.distance(mesh.V[v], cap);
    if (d > cv.maxDistance) {
      cv.maxDistance = d;
      cv.worst = mesh.V[v];
    }
  }
  return cv;
}

std::vector<V3> unsupportedPoints(const Lines& segs, const Mesh& mesh, double limit, double spacing, size_t most,
                                  const Scene* solid, double offset) {
  Coverage cv = coverage(segs, mesh, limit, 4 * limit + 1, solid, offset);
  std::vector<std::pair<double, V3>> far;
  for (size_t f = 0; f < mesh.F.size(); f++)
    if (cv.faceDistance[f] > limit) {
      const V3 c = (mesh.V[mesh.F[f][0]] + mesh.V[mesh.F[f][1]] + mesh.V[mesh.F[f][2]]) / 3.0;
      far.push_back({cv.faceDistance[f], c});
    }
  {
    // the outer faces' vertices too (a long face's corner may lie farther than its centre)
    SegmentGrid grid(segs, std::max(0.5, limit));
    std::vector<char> outer(mesh.V.size(), 0);
    for (size_t f = 0; f < mesh.F.size(); f++)
      if (cv.faceDistance[f] >= 0)
        for (int k = 0; k < 3; k++) outer[mesh.F[f][k]] = 1;
    for (size_t v = 0; v < mesh.V.size(); v++)
      if (outer[v]) {
        const double d = grid.distance(mesh.V[v], 4 * limit + 1);
        if (d > limit) far.push_back({d, mesh.V[v]});
      }
  }
  std::sort(far.begin(), far.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<V3> out;
  for (auto& [d, p] : far) {
    bool nearOne = false;
    for (const V3& q : out) nearOne = nearOne || norm(q - p) < spacing;
    if (!nearOne) out.push_back(p);
    if (out.size() >= most) break;
  }
  return out;
}

Lines feelers(const Lines& segs, const Scene& art, const std::vector<V3>& points, const FeelerOptions& opt,
              FeelerStats* st) {
  FeelerStats local;
  FeelerStats& S = st ? *st : local;
  Lines out;
  if (!(opt.h > 0) || segs.empty()) return out;
  SegmentGrid grid(segs, std::max(opt.h, 1e-3));
  const double tol = 1e-6 * std::max(1.0, norm(opt.box.max - opt.box.min));
  const double apart = 2 * opt.radius + 0.2, stub = 4 * opt.radius;
  // beyond stub from its start, a feeler passes no strut and no other feeler (not even one from
  // the same start: two at a shallow angle would make one long node hull) nearer than apart
  auto clashFree = [&](V3 a, V3 b) {
    const double L = norm(b - a);
    for (double t = stub; t <= L; t += 0.25) {
      V3 x = a + (b - a) * (t / L);
      if (grid.distance(x, apart) < apart) return false;
      for (const Seg& f : out)
        if (segDist(x, f) < apart) return false;
    }
    return true;
  };
  const double limit = opt.goal > 0 ? opt.goal : opt.reach;
  auto side = [&](V3 x) { return opt.sided ? dot(x - opt.sidePoint, opt.sideNormal) : -1e300; };
  const double sideKeep = opt.radius + 0.05;
  // the places nearest pt within lim (keep off the artefact, one on each of 200 directions)
  // from which shadow's half could come off, nearest first: on the half's side of the plane
  // (sgn -1), or on the other side (+1)
  auto freePlaces = [&](V3 pt, const Shadow& sh, double lim, int sgn) {
    std::vector<std::pair<double, V3>> f;
    constexpr int kDirs = 200;
    for (int a = 0; a < kDirs; a++) {
      const double z = 1 - 2 * (a + 0.5) / kDirs, rr = std::sqrt(1 - z * z), phi = a * 2.399963229728653;
      const V3 dir(rr * std::cos(phi), rr * std::sin(phi), z);  // a Fibonacci spiral on the sphere
      for (double R = opt.keep + 0.05; R <= lim; R += 0.25) {
        const V3 x = pt + dir * R;
        if (sgn * side(x) < sideKeep || art.distance(x, opt.keep + 1) < opt.keep + 0.05 || sh.blocked(x)) continue;
        f.push_back({R, x});
        break;
      }
    }
    std::sort(f.begin(), f.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return f;
  };
  std::vector<uint32_t> near, around;
  for (const V3& pt : points) {
    S.points++;
    // where a feeler may start, nearest first: the grid nodes within reach of the point that lie
    // on the half's segments, and places on the segments themselves (the foot of the point on
    // each, and either side of it) at least stub from their ends: a T-junction, which solidify
    // joins as a crossing
    std::vector<std::pair<double, V3>> cand;
    const int r = int(std::ceil(opt.within / opt.h));
    V3 g = (pt - opt.box.min) / opt.h;
    const int ci = int(std::lround(g.x)), cj = int(std::lround(g.y)), ck = int(std::lround(g.z));
    // a start keeps stub from other feelers' starts but for the same one, and a T-junction as far
    // from any other strut: nearer, solidify hulls the junctions into one, and chains of them
    // grew 11 to 14 mm hulls (the mug stood up, T-junctions 0.06 to 1.8 mm from other struts)
    auto consider = [&](V3 q, long host = -1) {
      const double dq = norm(q - pt);
      if (dq > opt.within || dq < opt.keep) return;
      for (const Seg& f : out)
        if (norm(f.a - q) > tol && norm(f.a - q) < stub) return;
      if (host >= 0) {
        grid.near(q, stub, around);
        if (around.size() != 1 || long(around[0]) != host) return;
      }
      cand.push_back({dq, q});
    };
    for (int i = ci - r; i <= ci + r; i++)
      for (int j = cj - r; j <= cj + r; j++)
        for (int k = ck - r; k <= ck + r; k++) {
          V3 q = opt.box.min + V3(i, j, k) * opt.h;
          if (norm(q - pt) <= opt.within && grid.distance(q, 2 * tol) <= tol) consider(q);
        }
    grid.near(pt, opt.within, near);
    for (uint32_t si : near) {
      const Seg& sg = segs[si];
      const V3 d = sg.b - sg.a;
      const double L = norm(d);
      if (!(L > 2 * stub)) continue;
      const double foot = std::clamp(dot(pt - sg.a, d) / L, stub, L - stub);
      for (double off : {0.0, -0.25 * opt.h, 0.25 * opt.h, -0.5 * opt.h, 0.5 * opt.h, -opt.h, opt.h})
        if (foot + off >= stub && foot + off <= L - stub) consider(sg.a + d * ((foot + off) / L), long(si));
    }
    if (cand.empty()) {
      S.noNode++;
      continue;
    }
    std::sort(cand.begin(), cand.end(), [](auto& a, auto& b) { return a.first < b.first; });
    bool undercut = false, made = false, have = false;
    Seg best{};
    double bestD = opt.goal;  // failing one within reach: the feeler that comes nearest the point, within goal
    // towards targets from the nearest starts, until one ends within reach
    auto tryTargets = [&](const std::vector<V3>& targets) {
      for (size_t c = 0; c < cand.size() && c < 32 && !made; c++) {
        const V3 q = cand[c].second;
        for (size_t k = 0; k < targets.size() && !made; k++) {
          const V3 T = targets[k];
          const double L = norm(T - q);
          if (!(L > 0)) continue;
          // walk towards the target while the axis keeps its distance from the artefact
          double t = 0;
          while (t + 0.25 <= L && art.distance(q + (T - q) * ((t + 0.25) / L), opt.keep + 1) >= opt.keep + 0.05 &&
                 side(q + (T - q) * ((t + 0.25) / L)) <= -sideKeep)
            t += 0.25;
          if (t < stub) continue;
          if (opt.pull) {
            // and while the half can still come off it: demoulding would cut the rest (sampled at
            // half the shadow's cell, one cell kept back)
            const double step = 0.5 * opt.pull->cell();
            double w = 0;
            while (w + step <= t && !opt.pull->blocked(q + (T - q) * ((w + step) / L))) w += step;
            if (w < t) {
              w = std::max(0.0, w - 2 * step);
              if (w < stub || norm(q + (T - q) * (w / L) - pt) > opt.reach) undercut = true;
              if (w < stub) continue;
              t = w;
            }
          }
          const V3 e = q + (T - q) * (t / L);
          const bool reaches = norm(e - pt) <= opt.reach;
          const double de = segDist(pt, {q, e, 0, 0});
          if (!reaches && !(de < bestD)) continue;
          if (!clashFree(q, e)) continue;
          best = {q, e, opt.radius, opt.radius};
          have = true;
          made = reaches;
          bestD = de;
        }
      }
    };
    // the point itself, and with a pull, places beside it half a reach and a reach across the
    // pull: a point under an overhang is reached from beside the overhang's shadow, not from under it
    std::vector<V3> targets{pt};
    if (opt.pull) {
      V3 u, v;
      perpendicularFrame(opt.pull->dir(), u, v);
      for (double f : {0.5, 1.0})
        for (V3 w : {u, -u, v, -v}) targets.push_back(pt + w * (f * opt.reach));
    }
    tryTargets(targets);
    std::vector<std::pair<double, V3>> own;
    if (!made && opt.pull) {
      // then the nearest places from which the half could still come off (a few, apart)
      own = freePlaces(pt, *opt.pull, limit, -1);
      targets.clear();
      for (auto& [R, x] : own) {
        bool apartAll = true;
        for (const V3& y : targets) apartAll = apartAll && norm(x - y) > 2;
        if (apartAll) targets.push_back(x);
        if (targets.size() >= 6) break;
      }
      tryTargets(targets);
    }
    if (have) {
      out.push_back(best);
      S.added++;
      if (!made) S.near++;
      continue;
    }
    S.blocked++;
    if (undercut) S.undercut++;
    if (opt.pull && opt.other) {
      // no feeler: is there a place within the limit from which this half could come off, on its
      // side of the plane, or the other half, on the other side (across: either half, on the
      // wrong side), or none (enclosed)?
      const bool here = !own.empty() || !freePlaces(pt, *opt.other, limit, 1).empty();
      const bool there =
          !here && opt.sided &&
          (!freePlaces(pt, *opt.pull, limit, 1).empty() || !freePlaces(pt, *opt.other, limit, -1).empty());
      if (!here && there) S.across++;
      if (!here && !there) S.enclosed++;
    }
  }
  return out;
}

}  // namespace gk
