// solidify_joints.cpp: solidify's exact joints (SolidifyJoints::exact): ring offsets that clear
// the other struts' frustums, clusters of nodes where a strut has no room for a sleeve or two
// struts touch away from a shared node, each cluster the exact union of its pieces
// (convex_union.h) with its rings left open, and the sleeves stitched between those loops.
#include <algorithm>
#include <cmath>

#include "solidify_impl.h"

namespace gk::solidify_detail {

namespace {

struct P2 {
  double x, y;
};

double pointSeg2(P2 p, P2 a, P2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  const double ex = a.x + dx * t - p.x, ey = a.y + dy * t - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

double cross2(P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// The distance between segments ab and cd in the plane (0 where they cross).
double segSeg2(P2 a, P2 b, P2 c, P2 d) {
  const double d1 = cross2(a, b, c), d2 = cross2(a, b, d), d3 = cross2(c, d, a), d4 = cross2(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return std::min({pointSeg2(a, c, d), pointSeg2(b, c, d), pointSeg2(c, a, b), pointSeg2(d, a, b)});
}

// How far from a node that struts i and j share i's frustum can meet j's: the largest a in
// [0, Li] where i's section at a (within Ri of i's axis point) comes within Rj of j's axis (0 ..
// Lj from the node, at angle acos(c) to i's); every point of j's frustum lies within Rj of its
// axis, so past it i is clear of j. Planar: both axes lie in one plane through the node, and
// i's cylinder is symmetric about its axis. g below (the section's distance from j's axis) is
// convex in a and 0 at the node: its sublevel set is [0, a*], a* one of the closed forms tried.
double sharedReach(double c, double Li, double Ri, double Lj, double Rj) {
  c = std::clamp(c, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1 - c * c)), T = Rj;
  const P2 O{0, 0}, P{Lj * c, Lj * s};
  auto g = [&](double a) { return segSeg2({a, -Ri}, {a, Ri}, O, P); };
  if (g(Li) <= T) return Li;
  double best = 0;
  auto cand = [&](double a) {
    if (a > best && a <= Li && g(a) <= T * (1 + 1e-12)) best = a;
  };
  cand(T);                                    // the node's point of j's axis
  const double dy = std::max(0.0, P.y - Ri);  // j's far end against the section
  if (dy <= T) cand(P.x + std::sqrt(T * T - dy * dy));
  if (c > 0) cand(s > 0 ? std::min(P.x, Ri * c / s) : P.x);  // j's axis crossing the section
  if (s > 0) cand((Ri * c + T) / s);                         // the section's edge to j's axis line
  const double ey = Ri - P.y;                                // the section's edge to j's far end
  if (std::fabs(ey) <= T) cand(P.x + std::sqrt(T * T - ey * ey));
  if (T > Ri) cand(std::sqrt(T * T - Ri * Ri));  // the section's edge to the node
  // Past best the section must be clear; where the closed forms missed, bisect.
  const double step = 1e-9 * (Ri + Rj + Li);
  if (best + step < Li && g(best + step) <= T) {
    double lo = best, hi = Li;
    for (int it = 0; it < 80 && hi - lo > step; ++it) (g(0.5 * (lo + hi)) <= T ? lo : hi) = 0.5 * (lo + hi);
    best = hi;
  }
  return best;
}

double pointSeg3(V3 p, V3 a, V3 b) {
  const V3 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(a + d * t - p);
}

// The parameters (s on p1-q1, t on p2-q2, in [0, 1]) of the closest points of two segments.
void closestSegSeg(V3 p1, V3 q1, V3 p2, V3 q2, double& s, double& t) {
  const V3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r), eps = 1e-300;
  if (a <= eps && e <= eps) {
    s = t = 0;
    return;
  }
  if (a <= eps) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = dot(d1, r);
  if (e <= eps) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = dot(d1, d2), den = a * e - b * b;
  s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

// The range [a0, a1] of strut si's axis (distance from si.a) within T of strut sj's axis, about
// its closest point am (h below is convex: the range is an interval).
void contactRange(const StrutGeo& si, const StrutGeo& sj, double T, double am, double& a0, double& a1) {
  const V3 b0 = sj.a, b1 = sj.a + sj.d * sj.L;
  auto h = [&](double a) { return pointSeg3(si.a + si.d * a, b0, b1); };
  const double step = 1e-9 * (si.L + si.R + sj.R);
  auto edge = [&](double in, double outv) {  // h(in) <= T; the crossing towards outv
    if (h(outv) <= T) return outv;
    for (int it = 0; it < 80 && std::fabs(outv - in) > step; ++it)
      (h(0.5 * (in + outv)) <= T ? in : outv) = 0.5 * (in + outv);
    return outv;
  };
  a0 = edge(am, 0.0);
  a1 = edge(am, si.L);
}

}  // namespace

// Candidate pairs of struts: their capsules' boxes overlap. A grid of cells about a strut long
// (each strut in the cells its box meets; a pair once, in the cell of its overlap's corner);
// struts whose box meets over 64 cells are tested against every strut.
void Solidifier::strutPairs(std::vector<std::pair<uint32_t, uint32_t>>& pairs) {
  const uint32_t NS = uint32_t(g.struts.size());
  pairs.clear();
  if (NS < 2) return;
  std::vector<Box> bx(NS);
  std::vector<double> lens(NS);
  double Rmax = 0;
  Box bb;
  for (uint32_t i = 0; i < NS; ++i) {
    const StrutGeo& s = sg[i];
    const double R = s.R * (1 + 1e-9) + 1e-12 * (std::fabs(s.a.x) + std::fabs(s.a.y) + std::fabs(s.a.z));
    bx[i].add(s.a - V3{R, R, R});
    bx[i].add(s.a + V3{R, R, R});
    bx[i].add(s.a + s.d * s.L - V3{R, R, R});
    bx[i].add(s.a + s.d * s.L + V3{R, R, R});
    bb.add(bx[i].min);
    bb.add(bx[i].max);
    lens[i] = s.L;
    Rmax = std::max(Rmax, s.R);
  }
  std::nth_element(lens.begin(), lens.begin() + NS * 9 / 10, lens.end());
  const double c = std::max(lens[NS * 9 / 10], 4 * Rmax) * 1.5;
  auto cell = [&](double x, int k) { return std::min<int64_t>(floorInt((x - bb.min[k]) / c), (int64_t(1) << 20)); };
  auto key = [](int64_t x, int64_t y, int64_t z) { return uint64_t(x) | (uint64_t(y) << 21) | (uint64_t(z) << 42); };
  auto overlap = [&](uint32_t i, uint32_t j) {
    for (int k = 0; k < 3; ++k)
      if (bx[i].max[k] < bx[j].min[k] || bx[j].max[k] < bx[i].min[k]) return false;
    return true;
  };
  std::vector<std::pair<uint64_t, uint32_t>> cells;
  cells.reserve(size_t(NS) * 4);
  std::vector<uint32_t> big;
  std::vector<uint8_t> isBig(NS, 0);
  for (uint32_t i = 0; i < NS; ++i) {
    int64_t lo[3], hi[3];
    double count = 1;
    for (int k = 0; k < 3; ++k) {
      lo[k] = cell(bx[i].min[k], k);
      hi[k] = cell(bx[i].max[k], k);
      count *= double(hi[k] - lo[k] + 1);
    }
    if (count > 64) {
      big.push_back(i);
      isBig[i] = 1;
      continue;
    }
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x) cells.push_back({key(x, y, z), i});
  }
  std::sort(cells.begin(), cells.end());
  for (size_t b = 0, e; b < cells.size(); b = e) {
    for (e = b + 1; e < cells.size() && cells[e].first == cells[b].first;) ++e;
    if ((b & 255) == 0) poll(double(st.work));
    const uint64_t here = cells[b].first;
    for (size_t p = b; p < e; ++p)
      for (size_t q = p + 1; q < e; ++q) {
        const uint32_t i = cells[p].second, j = cells[q].second;
        st.work += 1;
        if (!overlap(i, j)) continue;
        const uint64_t at =
            key(cell(std::max(bx[i].min.x, bx[j].min.x), 0), cell(std::max(bx[i].min.y, bx[j].min.y), 1),
                cell(std::max(bx[i].min.z, bx[j].min.z), 2));
        if (at == here) pairs.push_back({i, j});
      }
  }
  for (uint32_t i : big) {
    poll(double(NS));
    st.work += NS;
    for (uint32_t j = 0; j < NS; ++j)
      if (j != i && (!isBig[j] || j > i) && overlap(i, j)) pairs.push_back({i, j});
  }
}

// Raises the ring offsets of struts i and j so that each one's sleeve is clear of the other's
// frustum: at a node they share, past where the other can reach; where they touch away from a
// shared node, past the contact from the nearer end of each, those two ends' nodes joined.
void Solidifier::pairNeeds(uint32_t i, uint32_t j, std::vector<uint8_t>& dirty) {
  const auto &gi = g.struts[i], &gj = g.struts[j];
  const StrutGeo &si = sg[i], &sj = sg[j];
  const double mi = opt.ringMargin * si.R, mj = opt.ringMargin * sj.R;
  bool shared = false;
  for (uint32_t ei = 0; ei < 2; ++ei)
    for (uint32_t ej = 0; ej < 2; ++ej) {
      if ((ei ? gi.b : gi.a) != (ej ? gj.b : gj.a)) continue;
      shared = true;
      const double c = dot(ei ? -si.d : si.d, ej ? -sj.d : sj.d);
      st.work += 40;
      double& xi = ringX[2 * i + ei];
      double& xj = ringX[2 * j + ej];
      xi = std::max(xi, sharedReach(c, si.L, si.R, sj.L, sj.R) + mi);
      xj = std::max(xj, sharedReach(c, sj.L, sj.R, si.L, si.R) + mj);
    }
  if (shared) return;
  double s, t;
  closestSegSeg(si.a, si.a + si.d * si.L, sj.a, sj.a + sj.d * sj.L, s, t);
  const double T = si.R + sj.R;
  st.work += 10;
  if (norm((si.a + si.d * (s * si.L)) - (sj.a + sj.d * (t * sj.L))) > T) return;
  st.work += 400;
  double a0, a1, b0, b1;
  contactRange(si, sj, T, s * si.L, a0, a1);
  contactRange(sj, si, T, t * sj.L, b0, b1);
  const uint32_t ei = a0 <= si.L - a1 ? 0 : 1, ej = b0 <= sj.L - b1 ? 0 : 1;
  double& xi = ringX[2 * i + ei];
  double& xj = ringX[2 * j + ej];
  xi = std::max(xi, (ei ? si.L - a0 : a1) + mi);
  xj = std::max(xj, (ej ? sj.L - b0 : b1) + mj);
  const uint32_t A = ei ? gi.b : gi.a, B = ej ? gj.b : gj.a;
  for (uint32_t v : {A, B})
    if (g.valence(v) == 1) endJoined[v] = 1;
  join(A, B, dirty);
}

}  // namespace gk::solidify_detail
