// coverage.cpp: see coverage.h.
#include "coverage.h"

#include "fit.h"

#include <algorithm>

#include "scene.h"

namespace gk {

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

double SegmentGrid::distance(V3 p, double maxDist, uint32_t* hint) const {
  if (segs_.empty()) return maxDist;
  V3 q = p - lo_;
  const int ci = int(std::floor(q.x / g_)), cj = int(std::floor(q.y / g_)), ck = int(std::floor(q.z / g_));
  // squared distances while searching (the root of the nearest at the end: the same number
  // segDist gives); a hint, the segment nearest the previous point, sets a bound from the start,
  // and a cell farther than the bound (with the samples' g/4) is skipped
  double best2 = maxDist * maxDist, reach2 = 0;
  uint32_t arg = UINT32_MAX;
  auto bound = [&] { reach2 = (std::sqrt(best2) + 0.25 * g_) * (std::sqrt(best2) + 0.25 * g_); };
  // each segment once per query (a long one lies in many of the cells searched)
  thread_local std::vector<uint32_t> seen;
  thread_local uint32_t query = 0;
  if (seen.size() < segs_.size()) seen.resize(segs_.size(), query);
  if (++query == 0) std::fill(seen.begin(), seen.end(), query++);
  auto visit = [&](uint32_t s) {
    if (seen[s] == query) return;
    seen[s] = query;
    const Seg& sg = segs_[s];
    const V3 d = sg.b - sg.a;
    const double L2 = dot(d, d), t = L2 > 0 ? std::clamp(dot(p - sg.a, d) / L2, 0.0, 1.0) : 0.0;
    const V3 e = p - (sg.a + d * t);
    const double e2 = dot(e, e);
    if (e2 < best2) best2 = e2, arg = s, bound();
  };
  bound();
  if (hint && *hint < segs_.size()) visit(*hint);
  auto gap = [&](double x, int c) { return std::max({0.0, c * g_ - x, x - (c + 1) * g_}); };
  auto at = [&](double x) { return int(std::clamp(std::floor(x / g_), -1.0, double(nx_))); };
  // ring r's cells (the cube's shell r cells out from p's) within reach of p, row by row, the
  // reach shrinking as nearer segments turn up
  auto ring = [&](int r) {
    for (int k = std::max(0, ck - r); k <= std::min(nz_ - 1, ck + r); k++) {
      const double gz = gap(q.z, k), gz2 = gz * gz;
      if (gz2 > reach2) continue;
      for (int j = std::max(0, cj - r); j <= std::min(ny_ - 1, cj + r); j++) {
        const double gy = gap(q.y, j), gyz2 = gy * gy + gz2;
        if (gyz2 > reach2) continue;
        const double w = std::sqrt(reach2 - gyz2);  // the row's cells within reach: |gap in x| <= w
        const int i0 = std::max({0, ci - r, at(q.x - w)}), i1 = std::min({nx_ - 1, ci + r, at(q.x + w)});
        const bool edge = k == ck - r || k == ck + r || j == cj - r || j == cj + r;
        for (int i = i0; i <= i1; i++) {
          if (!edge && i != ci - r && i != ci + r) {
            if (i < ci + r) i = ci + r - 1;  // the ring's inside was searched already
            continue;
          }
          if (gap(q.x, i) * gap(q.x, i) + gyz2 > reach2) continue;
          const long c = cellOf(i, j, k);
          for (uint32_t s = start_[c]; s < start_[c + 1]; s++) visit(items_[s]);
        }
      }
    }
  };
  // every segment point lies within g/4 of a sample; a sample in ring r is at least (r-1) g
  // away, and one in a cell at least that cell's distance from p
  const int rmax = int(std::ceil(maxDist / g_)) + 2;
  for (int r = 0; r <= rmax && (r - 1) * g_ <= std::sqrt(best2) + 0.25 * g_; r++) ring(r);
  if (arg == UINT32_MAX) return maxDist;
  if (hint) *hint = arg;
  return std::sqrt(best2);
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
          if (segmentDistance(p, segs_[items_[s]]) <= r) out.push_back(items_[s]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

namespace {

// The distances of a mesh's outer face centres and their vertices from a set of segments,
// capped (-1: an inner face, a vertex on no outer face). A frame asks for the same ones several
// times (each half and both before feelers, the places far from them, the same after feelers,
// the places left, the GLB's bands: when no feeler is added all of them on two sets of segments),
// so the last few are kept, found by the segments', the mesh's and the solid's identity.
struct Distances {
  uint64_t segsKey = 0, meshKey = 0;
  const Scene* solid = nullptr;
  double offset = 0, cap = 0;
  std::vector<double> face, vertex;
};

uint64_t fnv(const void* p, size_t n, uint64_t h = 1469598103934665603ull) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (size_t k = 0; k < n; k++) h = (h ^ c[k]) * 1099511628211ull;
  return h;
}

const Distances& distances(const Lines& segs, const Mesh& mesh, double cell, double cap, const Scene* solid,
                           double offset) {
  thread_local std::vector<Distances> kept;  // the most recent last
  uint64_t sk = fnv(segs.data(), segs.size() * sizeof(Seg), segs.size());
  uint64_t mk = fnv(mesh.F.data(), mesh.F.size() * sizeof(mesh.F[0]), fnv(mesh.V.data(), mesh.V.size() * sizeof(V3)));
  for (size_t k = 0; k < kept.size(); k++)
    if (kept[k].segsKey == sk && kept[k].meshKey == mk && kept[k].solid == solid && kept[k].offset == offset &&
        kept[k].cap >= cap) {
      std::rotate(kept.begin() + long(k), kept.begin() + long(k) + 1, kept.end());
      return kept.back();
    }
  if (kept.size() >= 4) kept.erase(kept.begin());
  Distances D;
  D.segsKey = sk, D.meshKey = mk, D.solid = solid, D.offset = offset;
  // a larger cap than asked for, so that a later call with a slightly larger one finds these (a
  // distance capped at it and then at the smaller cap is the one capped at the smaller cap)
  D.cap = 1.5 * cap;
  SegmentGrid grid(segs, cell);
  D.face.assign(mesh.F.size(), -1);
  D.vertex.assign(mesh.V.size(), -1);
  std::vector<char> outer(mesh.V.size(), 0);
  std::vector<double> t;
  uint32_t hint = UINT32_MAX;                       // neighbouring faces and vertices mostly share their nearest strut
  const V3 ray = normalized(V3(0.31, 0.47, 0.83));  // off the axes: rarely along a scan's edges
  for (size_t f = 0; f < mesh.F.size(); f++) {
    const V3 &A = mesh.V[mesh.F[f][0]], &B = mesh.V[mesh.F[f][1]], &C = mesh.V[mesh.F[f][2]];
    const V3 nrm = cross(B - A, C - A);
    if (solid && norm(nrm) > 0) {
      solid->hits((A + B + C) / 3.0 + normalized(nrm) * offset, ray, 0, INFINITY, t);
      if (t.size() % 2 == 1) continue;
    }
    for (int k = 0; k < 3; k++) outer[mesh.F[f][k]] = 1;
    D.face[f] = grid.distance((A + B + C) / 3.0, D.cap, &hint);
  }
  for (size_t v = 0; v < mesh.V.size(); v++)
    if (outer[v]) D.vertex[v] = grid.distance(mesh.V[v], D.cap, &hint);
  kept.push_back(std::move(D));
  return kept.back();
}

}  // namespace

Coverage coverage(const Lines& segs, const Mesh& mesh, double reach, double cap, const Scene* solid, double offset) {
  Coverage cv;
  Box b;
  for (auto& s : segs) {
    b.add(s.a);
    b.add(s.b);
  }
  const Distances& D = distances(segs, mesh, b.empty() ? 1.0 : std::max(0.5, reach), cap, solid, offset);
  cv.faceDistance.resize(mesh.F.size());
  cv.vertexDistance.resize(mesh.V.size());
  cv.maxDistance = 0;
  for (size_t f = 0; f < mesh.F.size(); f++) {
    const V3 &A = mesh.V[mesh.F[f][0]], &B = mesh.V[mesh.F[f][1]], &C = mesh.V[mesh.F[f][2]];
    const double a = 0.5 * norm(cross(B - A, C - A));
    if (D.face[f] < 0) {
      cv.innerArea += a;
      cv.faceDistance[f] = -1;
      continue;
    }
    const double d = cv.faceDistance[f] = std::min(D.face[f], cap);
    cv.area += a;
    if (d <= reach) cv.coveredArea += a;
    if (d > cv.maxDistance) {
      cv.maxDistance = d;
      cv.worst = (A + B + C) / 3.0;
    }
  }
  for (size_t v = 0; v < mesh.V.size(); v++) {
    const double d = cv.vertexDistance[v] = D.vertex[v] < 0 ? -1 : std::min(D.vertex[v], cap);
    if (d > cv.maxDistance) {
      cv.maxDistance = d;
      cv.worst = mesh.V[v];
    }
  }
  return cv;
}

std::vector<V3> unsupportedPoints(const Lines& segs, const Mesh& mesh, double limit, double spacing, size_t most,
                                  const Scene* solid, double offset, std::vector<double>* dist) {
  Coverage cv = coverage(segs, mesh, limit, 4 * limit + 1, solid, offset);
  std::vector<std::pair<double, V3>> far;
  for (size_t f = 0; f < mesh.F.size(); f++)
    if (cv.faceDistance[f] > limit) {
      const V3 c = (mesh.V[mesh.F[f][0]] + mesh.V[mesh.F[f][1]] + mesh.V[mesh.F[f][2]]) / 3.0;
      far.push_back({cv.faceDistance[f], c});
    }
  // the outer faces' vertices too (a long face's corner may lie farther than its centre)
  for (size_t v = 0; v < mesh.V.size(); v++)
    if (cv.vertexDistance[v] > limit) far.push_back({cv.vertexDistance[v], mesh.V[v]});
  std::sort(far.begin(), far.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<V3> out;
  if (dist) dist->clear();
  for (auto& [d, p] : far) {
    bool nearOne = false;
    for (const V3& q : out) nearOne = nearOne || norm(q - p) < spacing;
    if (!nearOne) {
      out.push_back(p);
      if (dist) dist->push_back(d);
    }
    if (out.size() >= most) break;
  }
  return out;
}

Lines feelers(const Lines& segs, const Scene& art, const std::vector<V3>& points, const FeelerOptions& opt,
              FeelerStats* st) {
  FeelerStats local;
  FeelerStats& S = st ? *st : local;
  Lines out;
  if (!(opt.h > 0) || segs.empty()) {
    S.outcome.assign(points.size(), FeelerStats::kNoStart);
    return out;
  }
  SegmentGrid grid(segs, std::max(opt.h, 1e-3));
  const double tol = 1e-6 * std::max(1.0, norm(opt.box.max - opt.box.min));
  const double apart = 2 * opt.radius + 0.2, stub = 4 * opt.radius;
  // beyond stub from its start, a feeler passes no strut and no other feeler (not even one from
  // the same start: two at a shallow angle would make one long node hull) nearer than apart
  // dot(x - sidePoint, sideNormal): > 0 past the plane
  auto past = [&](V3 x) { return opt.sided ? dot(x - opt.sidePoint, opt.sideNormal) : -1e300; };
  auto clashFree = [&](V3 a, V3 b, double from) {
    const double L = norm(b - a);
    for (double t = from; t <= L; t += 0.25) {
      V3 x = a + (b - a) * (t / L);
      if (grid.distance(x, apart) < apart) return false;
      // an across feeler's swept path keeps off the pins (seen along the normal)
      const double h = past(x);
      if (opt.across && h > -opt.radius)
        for (const V3& s : opt.avoid)
          if (norm(x - opt.sideNormal * h - s) < opt.avoidRadius) return false;
      for (const Seg& f : out)
        if (segmentDistance(x, f) < apart) return false;
    }
    return true;
  };
  const double limit = opt.goal > 0 ? opt.goal : opt.reach;
  // the side the feelers keep to (across: none)
  auto side = [&](V3 x) { return opt.across ? -1e300 : past(x); };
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
  // the whole of a -> b (past a itself) keeps the clearance, the half's side and its way off
  auto legClear = [&](V3 a, V3 b) {
    const int n = std::max(1, int(std::ceil(norm(b - a) / std::min(0.25, 0.5 * opt.pull->cell()))));
    for (int i = 1; i <= n; i++) {
      const V3 x = a + (b - a) * (double(i) / n);
      if (art.distance(x, opt.keep + 1) < opt.keep + 0.05 || side(x) > -sideKeep || opt.pull->blocked(x)) return false;
    }
    return true;
  };
  // a feeler with one bend, for a point no straight one holds: its second leg ends at one of
  // the places the half could come off from (targets), coming from a bend a quarter to a whole
  // goal off it (64 directions) that the first leg reaches straight from one of the 16 nearest
  // starts, turning by at most 120 degrees; both legs whole, clear of the artefact, of the
  // half's way off and of other struts
  auto bend = [&](V3 pt, const std::vector<std::pair<double, V3>>& starts, const std::vector<V3>& targets) {
    constexpr int kDirs = 64;
    for (size_t k = 0; k < targets.size() && k < 6; k++) {
      const V3 T = targets[k];
      if (!(segmentDistance(pt, {T, T, 0, 0}) <= limit)) continue;
      for (double R : {0.25 * limit, 0.5 * limit, 0.75 * limit, limit})
        for (int a = 0; a < kDirs; a++) {
          const double z = 1 - 2 * (a + 0.5) / kDirs, rr = std::sqrt(1 - z * z), phi = a * 2.399963229728653;
          const V3 V = T + V3(rr * std::cos(phi), rr * std::sin(phi), z) * R;
          if (side(V) > -sideKeep || art.distance(V, opt.keep + 1) < opt.keep + 0.05 || opt.pull->blocked(V)) continue;
          if (!legClear(V, T) || !clashFree(V, T, 0)) continue;
          for (size_t c = 0; c < starts.size() && c < 16; c++) {
            const V3 q = starts[c].second;
            if (norm(V - q) < stub || dot(normalized(V - q), normalized(T - V)) < -0.5) continue;
            if (!legClear(q, V) || !clashFree(q, V, stub)) continue;
            out.push_back({q, V, opt.radius, opt.radius});
            out.push_back({V, T, opt.radius, opt.radius});
            return true;
          }
        }
    }
    return false;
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
      if (opt.across && past(q) > -(2 * opt.radius + 0.05)) return;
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
      S.outcome.push_back(FeelerStats::kNoStart);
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
          const double de = segmentDistance(pt, {q, e, 0, 0});
          if (!reaches && !(de < bestD)) continue;
          if (!clashFree(q, e, stub)) continue;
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
    if (!have && opt.pull && opt.bends && !targets.empty() && bend(pt, cand, targets)) {
      S.added++, S.bent++;
      const bool within = norm(out.back().b - pt) <= opt.reach;
      if (!within) S.near++;
      S.outcome.push_back(within ? FeelerStats::kMade : FeelerStats::kNear);
      continue;
    }
    if (have) {
      out.push_back(best);
      S.added++;
      if (!made) S.near++;
      S.outcome.push_back(made ? FeelerStats::kMade : FeelerStats::kNear);
      continue;
    }
    S.blocked++;
    if (undercut) S.undercut++;
    S.outcome.push_back(undercut ? FeelerStats::kUndercut : FeelerStats::kNoStraight);
    if (opt.pull && opt.other) {
      // no feeler: is there a place within the limit from which this half could come off, on its
      // side of the plane, or the other half, on the other side (across: either half, on the
      // wrong side), or none (enclosed)?
      const bool here = !own.empty() || !freePlaces(pt, *opt.other, limit, 1).empty();
      const bool there =
          !here && opt.sided &&
          (!freePlaces(pt, *opt.pull, limit, 1).empty() || !freePlaces(pt, *opt.other, limit, -1).empty());
      if (!here && there) S.across++, S.outcome.back() = FeelerStats::kAcross;
      if (!here && !there) S.enclosed++, S.outcome.back() = FeelerStats::kEnclosed;
    }
  }
  return out;
}

}  // namespace gk
