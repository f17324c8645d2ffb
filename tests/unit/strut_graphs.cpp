// strut_graphs.cpp: see strut_graphs.h.
#include "strut_graphs.h"

#include <cmath>
#include <numbers>
#include <vector>

using gk::V3;

namespace strutgen {

uint64_t Rng::next() {
  uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double Rng::uniform(double a, double b) { return a + (b - a) * double(next() >> 11) * 0x1.0p-53; }
int Rng::below(int n) { return int(next() % uint64_t(n)); }

namespace {

constexpr double kMinAngle = 10;  // degrees, the smallest angle between struts at a node

double angleDeg(V3 a, V3 b) {
  const double c = dot(a, b) / (norm(a) * norm(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi;
}

V3 randomDir(Rng& r) {
  switch (r.below(6)) {
    case 0: {  // an axis
      V3 d{0, 0, 0};
      d[r.below(3)] = r.chance(0.5) ? 1 : -1;
      return d;
    }
    case 1: {  // a face or body diagonal (lattice directions)
      V3 d{double(r.below(3) - 1), double(r.below(3) - 1), double(r.below(3) - 1)};
      if (norm(d) == 0) d.z = 1;
      return normalized(d);
    }
    default: {
      const double z = r.uniform(-1, 1), a = r.uniform(0, 2 * std::numbers::pi), s = std::sqrt(1 - z * z);
      return {s * std::cos(a), s * std::sin(a), z};
    }
  }
}

// A direction at least kMinAngle from every one in `used` (which it joins), or one rotated
// exactly kMinAngle (to 11 degrees) from one of them; empty when none was found.
bool pickDir(Rng& r, std::vector<V3>& used, V3& d) {
  if (!used.empty() && r.chance(0.1)) {  // close to another: the smallest angle allowed
    const V3 o = normalized(used[r.below(int(used.size()))]);
    V3 u, v;
    gk::perpendicularFrame(o, u, v);
    const double t = r.uniform(kMinAngle, kMinAngle + 1) * std::numbers::pi / 180,
                 a = r.uniform(0, 2 * std::numbers::pi);
    d = o * std::cos(t) + (u * std::cos(a) + v * std::sin(a)) * std::sin(t);
    bool ok = true;
    for (const V3& w : used) ok &= angleDeg(d, w) >= kMinAngle;
    if (ok) {
      used.push_back(d);
      return true;
    }
  }
  for (int tries = 0; tries < 30; tries++) {
    d = randomDir(r);
    bool ok = true;
    for (const V3& w : used) ok &= angleDeg(d, w) >= kMinAngle;
    if (ok) {
      used.push_back(d);
      return true;
    }
  }
  return false;
}

double radius(Rng& r) { return r.uniform(0.3, 2.0); }

// A strut length for mean end radius rm: mostly 0.5-6 radii, sometimes short, sometimes 0.
double length(Rng& r, double rm) {
  const double u = r.uniform(0, 1);
  if (u < 0.04) return 0;
  if (u < 0.2) return rm * r.uniform(0, 1);
  return rm * r.uniform(0.5, 6);
}

struct Builder {
  Rng& r;
  std::vector<V3> nodes;
  std::vector<double> nodeR;          // the radius struts use at a node (or per end, below)
  std::vector<std::vector<V3>> dirs;  // directions used at each node
  gk::Lines segs;
  bool perEnd;  // a random radius per strut end, not per node
  double endR(int node) { return perEnd ? radius(r) : nodeR[size_t(node)]; }
  int addNode(V3 p) {
    nodes.push_back(p);
    nodeR.push_back(radius(r));
    dirs.emplace_back();
    return int(nodes.size()) - 1;
  }
  // A strut from node a in a new direction; returns the new end node, or -1.
  int grow(int a, bool collinearOk) {
    V3 d;
    if (collinearOk && !dirs[size_t(a)].empty() && r.chance(0.15)) {
      d = dirs[size_t(a)][size_t(r.below(int(dirs[size_t(a)].size())))];  // overlapping, collinear
      if (r.chance(0.5)) d = -d;                                          // or straight through
      dirs[size_t(a)].push_back(d);
    } else if (!pickDir(r, dirs[size_t(a)], d)) {
      return -1;
    }
    const double ra = endR(a), rb0 = radius(r);
    const double L = length(r, 0.5 * (ra + rb0));
    const int b = addNode(nodes[size_t(a)] + d * L);
    if (L > 0) dirs[size_t(b)].push_back(-d);
    nodeR[size_t(b)] = rb0;
    segs.push_back({nodes[size_t(a)], nodes[size_t(b)], ra, perEnd ? rb0 : nodeR[size_t(b)]});
    return b;
  }
  // A strut between two existing nodes, when its angles at both allow it.
  void link(int a, int b) {
    const V3 d = nodes[size_t(b)] - nodes[size_t(a)];
    if (!(norm(d) > 0)) return;
    for (const V3& w : dirs[size_t(a)])
      if (angleDeg(d, w) < kMinAngle) return;
    for (const V3& w : dirs[size_t(b)])
      if (angleDeg(-d, w) < kMinAngle) return;
    dirs[size_t(a)].push_back(d);
    dirs[size_t(b)].push_back(-d);
    segs.push_back({nodes[size_t(a)], nodes[size_t(b)], endR(a), endR(b)});
  }
};

}  // namespace

const char* const kFamilies[kFamilyCount] = {"star", "tree", "pair", "chain", "offnode"};

gk::Lines randomGraph(uint64_t seed, std::string* kind) {
  Rng r(seed * 0x2545F4914F6CDD1Dull + 1);
  Builder b{r, {}, {}, {}, {}, r.chance(0.5)};
  b.addNode({0, 0, 0});
  const int pick = r.below(10);
  const int family = pick < 3 ? 0 : pick < 6 ? 1 : pick < 8 ? 2 : pick < 9 ? 3 : 4;
  if (family == 0) {  // star: one node of valence 2..26, plus a few struts further out
    const int k = 2 + (r.chance(0.3) ? r.below(25) : r.below(6));
    for (int i = 0; i < k; i++) b.grow(0, true);
    for (int i = 0, extra = r.below(3); i < extra && b.nodes.size() < 8; i++)
      b.grow(1 + r.below(int(b.nodes.size()) - 1), true);
  } else if (family == 1) {  // tree of 2..8 nodes with a few extra struts (cycles)
    const int n = 2 + r.below(7);
    while (int(b.nodes.size()) < n) {
      if (b.grow(r.below(int(b.nodes.size())), true) < 0) break;
    }
    for (int i = 0, extra = r.below(3); i < extra; i++)
      b.link(r.below(int(b.nodes.size())), r.below(int(b.nodes.size())));
  } else if (family == 2) {  // pair: two struts at a chosen angle, 10 to 180 degrees
    const double t = (r.chance(0.3) ? r.uniform(kMinAngle, 20) : r.uniform(kMinAngle, 180)) * std::numbers::pi / 180;
    const V3 d0 = randomDir(r);
    V3 u, v;
    gk::perpendicularFrame(d0, u, v);
    const V3 d1 = d0 * std::cos(t) + u * std::sin(t);
    for (const V3& d : {d0, d1}) {
      const double ra = b.endR(0), rb = radius(r);
      b.segs.push_back({b.nodes[0], b.nodes[0] + d * length(r, 0.5 * (ra + rb)), ra, rb});
    }
  } else if (family == 4) {  // offnode: two struts overlapping with axes apart (no shared node)
    const V3 d0 = randomDir(r);
    const double r0 = radius(r), r1 = radius(r), L0 = r0 * r.uniform(2, 6);
    b.segs.push_back({b.nodes[0], b.nodes[0] + d0 * L0, r0, b.perEnd ? radius(r) : r0});
    V3 u, v;
    gk::perpendicularFrame(d0, u, v);
    const double a = r.uniform(0, 2 * std::numbers::pi), f = r.uniform(0.3, 1.0);
    const V3 side = u * std::cos(a) + v * std::sin(a);
    const double t0 = r.uniform(0.2, 0.8);
    std::vector<V3> used = {d0, -d0, side, -side};  // not parallel to the first, nor towards its axis
    V3 d1;
    if (!pickDir(r, used, d1)) d1 = cross(d0, side);
    const double h0 = r1 * r.uniform(1, 3), h1 = r1 * r.uniform(1, 3), rb1 = b.perEnd ? radius(r) : r1;
    // The axes pass within 0.24..0.8 of the sum of the (tapered) radii where they pass: their
    // polygons (inradius r cos(pi / sides) >= 0.92 r at 8 sides) overlap there.
    const double t1 = h0 / (h0 + h1);
    const double gap = f * 0.8 * (r0 + t0 * (b.segs[0].rb - r0) + r1 + t1 * (rb1 - r1));
    const V3 c = b.nodes[0] + d0 * (L0 * t0) + side * gap;
    b.segs.push_back({c - d1 * h0, c + d1 * h1, r1, rb1});
  } else {  // chain: collinear struts end to end, tapering, some short
    const V3 d = randomDir(r);
    V3 p = b.nodes[0];
    double rp = radius(r);
    for (int i = 0, n = 1 + r.below(7); i < n; i++) {
      const double rq = radius(r);
      const V3 q = p + d * length(r, 0.5 * (rp + rq));
      b.segs.push_back({p, q, rp, rq});
      p = q;
      rp = b.perEnd ? radius(r) : rq;
    }
  }
  if (r.chance(0.5)) {  // away from the origin: coordinates that are not round
    const V3 t{r.uniform(-60, 60), r.uniform(-60, 60), r.uniform(-60, 60)};
    for (auto& s : b.segs) {
      s.a = s.a + t;
      s.b = s.b + t;
    }
  }
  bool any = false;  // at least one strut of positive length (else there is no solid to check)
  for (const auto& s : b.segs) any |= norm(s.b - s.a) > 0;
  if (!any)
    b.segs.push_back(
        {b.segs.empty() ? V3{0, 0, 0} : b.segs[0].a, (b.segs.empty() ? V3{0, 0, 0} : b.segs[0].a) + V3{0, 0, 3}, 1, 1});
  if (kind) *kind = kFamilies[family];
  return b.segs;
}

double smallestAngle(const gk::Lines& g) {
  double best = 180;
  for (size_t i = 0; i < g.size(); i++)
    for (size_t j = i + 1; j < g.size(); j++) {
      const gk::Seg &s = g[i], &t = g[j];
      auto eq = [](const V3& a, const V3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
      const V3 ds = s.b - s.a, dt = t.b - t.a;
      if (!(norm(ds) > 0 && norm(dt) > 0)) continue;
      if (eq(s.a, t.a)) best = std::min(best, angleDeg(ds, dt));
      if (eq(s.a, t.b)) best = std::min(best, angleDeg(ds, -dt));
      if (eq(s.b, t.a)) best = std::min(best, angleDeg(-ds, dt));
      if (eq(s.b, t.b)) best = std::min(best, angleDeg(ds, dt));
    }
  return best;
}

}  // namespace strutgen
