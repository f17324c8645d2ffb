// test_polyfill.cpp: fillPolygons and loopArea2 (polyfill.cpp), by invariants: the fill's area
// equals the polygon's (the outer loops' less the holes'), every triangle turns counter-clockwise,
// every triangle's centroid lies in the region (the loops wind once round it: in no hole), every
// loop edge is an edge of exactly one triangle and every inner edge of two (one each way), and a
// region of n vertices with h holes takes n + 2h - 2 triangles.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <functional>
#include <string>

#include "polyfill.h"

using namespace gk;

namespace {

using Loops = std::vector<std::vector<uint32_t>>;

struct Region {
  std::vector<P2> pts;
  Loops loops;
  // A loop of the given points, appended; ccw false reverses it (a hole).
  void loop(const std::vector<P2>& ps, bool ccw = true) {
    std::vector<uint32_t> l;
    for (size_t i = 0; i < ps.size(); ++i) {
      l.push_back(uint32_t(pts.size()));
      pts.push_back(ps[ccw ? i : ps.size() - 1 - i]);
    }
    loops.push_back(l);
  }
  // A regular-ish n-gon round (cx, cy) of radius r, each vertex's radius scaled by jitter(i).
  void ring(double cx, double cy, double r, int n, bool ccw, const std::function<double(int)>& jitter = nullptr) {
    std::vector<P2> ps;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n, rr = r * (jitter ? jitter(i) : 1.0);
      ps.push_back({cx + rr * std::cos(a), cy + rr * std::sin(a)});
    }
    loop(ps, ccw);
  }
};

double triArea2(const std::vector<P2>& p, const std::array<uint32_t, 3>& t) {
  return (p[t[1]].x - p[t[0]].x) * (p[t[2]].y - p[t[0]].y) - (p[t[1]].y - p[t[0]].y) * (p[t[2]].x - p[t[0]].x);
}

// How many times the loop winds counter-clockwise round p.
int winding(const std::vector<P2>& pts, const std::vector<uint32_t>& loop, P2 p) {
  int w = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const P2 a = pts[loop[i]], b = pts[loop[(i + 1) % loop.size()]];
    const double side = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (a.y <= p.y && b.y > p.y && side > 0) ++w;
    if (a.y > p.y && b.y <= p.y && side < 0) --w;
  }
  return w;
}

// Fills the region and checks the invariants every fill must keep; returns twice the fill's area.
// Loops that touch through different indices of one point may meet there under either index, so
// edges are compared by their ends' points.
double fillAndCheck(const Region& r, std::vector<std::array<uint32_t, 3>>& tris, FillStats& st,
                    const std::vector<bool>& filled) {
  fillPolygons(r.pts, r.loops, tris, &st);
  std::vector<uint32_t> canon(r.pts.size());
  std::map<std::pair<double, double>, uint32_t> first;
  for (uint32_t i = 0; i < r.pts.size(); ++i)
    canon[i] = first.emplace(std::pair{r.pts[i].x, r.pts[i].y}, i).first->second;
  double area = 0;
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  size_t clockwise = 0, outside = 0;
  for (const auto& t : tris) {
    const double a = triArea2(r.pts, t);
    clockwise += !(a > 0);
    area += a;
    for (int e = 0; e < 3; ++e) uses[{canon[t[e]], canon[t[(e + 1) % 3]]}]++;
    const P2 c{(r.pts[t[0]].x + r.pts[t[1]].x + r.pts[t[2]].x) / 3,
               (r.pts[t[0]].y + r.pts[t[1]].y + r.pts[t[2]].y) / 3};
    int w = 0;
    for (size_t k = 0; k < r.loops.size(); ++k)
      if (filled[k]) w += winding(r.pts, r.loops[k], c);
    outside += w != 1;
  }
  CHECK(clockwise == 0);
  CHECK(outside == 0);
  size_t loopEdges = 0, loopEdgesOnce = 0;
  for (size_t k = 0; k < r.loops.size(); ++k) {
    if (!filled[k]) continue;
    const auto& l = r.loops[k];
    for (size_t i = 0; i < l.size(); ++i, ++loopEdges)
      loopEdgesOnce += uses[{canon[l[i]], canon[l[(i + 1) % l.size()]]}] == 1;
  }
  CHECK(loopEdgesOnce == loopEdges);
  // every other edge is inner: used once each way
  size_t twice = 0, unpaired = 0;
  for (const auto& [e, k] : uses) {
    twice += k != 1;
    unpaired += !uses.count({e.second, e.first});
  }
  CHECK(twice == 0);
  CHECK(unpaired == loopEdges);
  return area;
}

}  // namespace

TEST_CASE("polyfill: loopArea2 is twice the signed area, negated by reversing the loop") {
  Region r;
  r.loop({{0, 0}, {3, 0}, {3, 2}, {0, 2}});
  r.loop({{0, 0}, {3, 0}, {3, 2}, {0, 2}}, false);
  r.ring(5, -7, 2, 720, true);
  CHECK(loopArea2(r.pts, r.loops[0]) == doctest::Approx(12));
  CHECK(loopArea2(r.pts, r.loops[1]) == doctest::Approx(-12));
  // a fine polygon inscribed in a circle: n r^2 sin(2 pi / n), twice
  CHECK(loopArea2(r.pts, r.loops[2]) == doctest::Approx(720 * 4 * std::sin(2 * std::numbers::pi / 720)));
}

TEST_CASE("polyfill: simple shapes take n + 2h - 2 triangles and their exact area") {
  struct Case {
    std::string name;
    std::function<void(Region&)> build;
    size_t outers, holes;
  };
  const std::vector<Case> cases{
      {"a square",
       [](Region& r) {
         r.loop({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
       },
       1, 0},
      {"a comb of 20 teeth",
       [](Region& r) {
         std::vector<P2> ps{{0, 0}, {40, 0}};
         for (int t = 19; t >= 0; --t)
           for (P2 p : std::vector<P2>{{2.0 * t + 2, 10}, {2.0 * t + 1, 10}, {2.0 * t + 1, 1}, {2.0 * t, 1}})
             ps.push_back(p);
         r.loop(ps);
       },
       1, 0},
      {"a square with a square hole",
       [](Region& r) {
         r.loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
         r.loop({{3, 3}, {7, 3}, {7, 7}, {3, 7}}, false);
       },
       1, 1},
      {"a spiral-jittered 64-gon with three holes",
       [](Region& r) {
         r.ring(0, 0, 50, 64, true, [](int i) { return i % 2 ? 0.8 : 1.0; });
         r.ring(-20, 0, 5, 9, false);
         r.ring(20, 0, 5, 10, false);
         r.ring(0, 15, 6, 11, false);
       },
       1, 3},
      {"two squares side by side, one with a hole",
       [](Region& r) {
         r.loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
         r.loop({{10, 0}, {14, 0}, {14, 4}, {10, 4}});
         r.loop({{11, 1}, {13, 1}, {13, 3}, {11, 3}}, false);
       },
       2, 1},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    Region r;
    c.build(r);
    std::vector<std::array<uint32_t, 3>> tris;
    FillStats st;
    const double area = fillAndCheck(r, tris, st, std::vector<bool>(r.loops.size(), true));
    double expect = 0;
    for (const auto& l : r.loops) expect += loopArea2(r.pts, l);
    CHECK(area == doctest::Approx(expect).epsilon(1e-12));
    CHECK(st.outers == c.outers);
    CHECK(st.holes == c.holes);
    CHECK(st.dropped == 0);
    CHECK(st.forced == 0);
    CHECK(st.triangles == tris.size());
    CHECK(tris.size() == r.pts.size() + 2 * c.holes - 2 * c.outers);
  }
}

TEST_CASE("polyfill: a loop of no area and a hole in no outer loop are dropped, the rest filled") {
  Region r;
  r.loop({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  r.loop({{10, 0}, {14, 0}, {14, 4}, {10, 4}});
  r.loop({{20, 1}, {22, 1}, {22, 3}, {20, 3}}, false);  // a hole beside both squares
  r.loop({{1, 1}, {2, 2}, {3, 3}});                     // collinear: no area
  std::vector<std::array<uint32_t, 3>> tris;
  FillStats st;
  const double area = fillAndCheck(r, tris, st, {true, true, false, false});
  CHECK(st.dropped == 2);
  CHECK(st.outers == 2);
  CHECK(area == doctest::Approx(2 * 32.0));
  CHECK(tris.size() == 4);
}

// polyfill.h allows loops that touch at vertices (by one index or at one point): holes touching
// their outer loop (at a corner, a reflex corner, mid-edge, at two points, which splits the region
// in two), holes touching each other, and a lattice of diamond holes each touching its four
// neighbours or the outer loop. The fill must keep every invariant and cut no ear by force.
TEST_CASE("polyfill: holes touching their outer loop or each other at vertices") {
  struct Case {
    std::string name;
    std::function<void(Region&)> build;
    size_t holes;
    double area2;
  };
  auto indexed = [](std::vector<P2> pts, Loops loops) {
    return [=](Region& r) {
      r.pts = pts;
      r.loops = loops;
    };
  };
  const std::vector<Case> cases{
      {"at a corner, one index",
       indexed({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 2}, {2, 4}}, {{0, 1, 2, 3}, {0, 5, 4}}), 1, 188},
      {"at a corner, one point",
       indexed({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}, {4, 2}, {2, 4}}, {{0, 1, 2, 3}, {4, 6, 5}}), 1, 188},
      {"mid-edge, one index",
       indexed({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 3}, {6, 3}}, {{0, 1, 2, 3, 4}, {1, 5, 6}}), 1, 194},
      {"mid-edge, one point",
       [](Region& r) {
         r.loop({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}});
         r.loop({{5, 0}, {6, 3}, {4, 3}}, false);
       },
       1, 194},
      {"at the far corner, beside a hole bridged the usual way",
       [](Region& r) {
         r.loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
         r.loop({{10, 10}, {8, 6}, {6, 8}});
         r.loop({{1, 1}, {1, 3}, {3, 3}, {3, 1}});
       },
       2, 200 - 12 - 8},
      {"at a reflex corner",
       [](Region& r) {
         r.loop({{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}});
         r.loop({{4, 4}, {3, 2}, {2, 3}});
       },
       1, 128 - 3},
      {"two holes touching each other",
       [](Region& r) {
         r.loop({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
         r.loop({{2, 2}, {5, 2}, {5, 5}, {2, 5}}, false);
         r.loop({{5, 5}, {8, 5}, {8, 8}, {5, 8}}, false);
       },
       2, 200 - 18 - 18},
      {"a hole touching at two points, the region split in two",
       [](Region& r) {
         r.loop({{0, 0}, {10, 0}, {10, 5}, {10, 10}, {0, 10}, {0, 5}});
         r.loop({{0, 5}, {5, 2}, {10, 5}, {5, 8}}, false);
       },
       1, 200 - 60},
      {"a lattice of 64 diamond holes, each touching four others or the outer loop",
       [](Region& r) {
         std::vector<P2> outer;
         for (int i = 0; i < 8; ++i) outer.insert(outer.end(), {{double(i), 0}, {i + 0.5, 0}});
         for (int i = 0; i < 8; ++i) outer.insert(outer.end(), {{8, double(i)}, {8, i + 0.5}});
         for (int i = 8; i > 0; --i) outer.insert(outer.end(), {{double(i), 8}, {i - 0.5, 8}});
         for (int i = 8; i > 0; --i) outer.insert(outer.end(), {{0, double(i)}, {0, i - 0.5}});
         r.loop(outer);
         for (int i = 0; i < 8; ++i)
           for (int j = 0; j < 8; ++j)
             r.loop({{i + 0.5, double(j)}, {i + 1.0, j + 0.5}, {i + 0.5, j + 1.0}, {double(i), j + 0.5}}, false);
       },
       64, 128 - 64},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    Region r;
    c.build(r);
    for (size_t k = 1; k < r.loops.size(); ++k) REQUIRE(loopArea2(r.pts, r.loops[k]) < 0);
    std::vector<std::array<uint32_t, 3>> tris;
    FillStats st;
    const double area = fillAndCheck(r, tris, st, std::vector<bool>(r.loops.size(), true));
    CHECK(st.holes == c.holes);
    CHECK(st.dropped == 0);
    CHECK(st.forced == 0);
    CHECK(area == doctest::Approx(c.area2).epsilon(1e-12));
  }
}

TEST_CASE("polyfill: polygons with holes are covered exactly once, every loop edge used once") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  auto jitter = [&](int) { return 0.7 + 0.3 * u(rng); };
  Region r;
  r.ring(0, 0, 100, 400, true, jitter);  // outer
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (i * i + j * j <= 16) r.ring(12.0 * i, 12.0 * j, 4, 12, false, jitter);  // holes
  r.ring(0, 0, 2, 5, true, jitter);                                               // an island inside the centre hole
  double expect = 0;
  for (auto& l : r.loops) expect += loopArea2(r.pts, l);
  std::vector<std::array<uint32_t, 3>> tris;
  FillStats st;
  const double area = fillAndCheck(r, tris, st, std::vector<bool>(r.loops.size(), true));
  CHECK(st.forced == 0);
  CHECK(st.dropped == 0);
  CHECK(st.outers == 2);
  CHECK(area == doctest::Approx(expect).epsilon(1e-12));
}
