// test_brep.cpp: the half-edge B-rep (ops/kernel/brep.h). A property test runs random sequences
// of make and kill operators, checking after every step the full consistency check, the change
// each operator must make to (V, E, F, R, shells, genus), that a refused call changes nothing,
// and that each kill undoes its make (the consistency check and the triangulation are tested in
// test_brep_check.cpp, the rebuild from polygons and OpenMesh's tools in test_brep_tools.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "brep.h"

using namespace gk;

namespace {

// What the shape is, independent of slot numbers that a make and its kill leave dead: every live
// half-edge with its vertex, next, and its loop and base loop named by their least half-edge.
std::string signature(const Brep& b) {
  const auto& he = b.halfedges();
  std::vector<int> key(b.faceTable().size(), -1);
  for (size_t h = 0; h < he.size(); h++)
    if (he[h].alive && (key[he[h].face] < 0 || int(h) < key[he[h].face])) key[he[h].face] = int(h);
  std::string s;
  for (size_t h = 0; h < he.size(); h++) {
    if (!he[h].alive) continue;
    const auto& F = b.faceTable()[he[h].face];
    V3 p = b.verts()[he[h].vert].pos;
    s += std::to_string(h) + ":" + std::to_string(he[h].vert) + ">" + std::to_string(he[h].next) + "@" +
         std::to_string(key[he[h].face]) + "/" + std::to_string(key[F.base]) + "(" + std::to_string(p.x) + "," +
         std::to_string(p.y) + "," + std::to_string(p.z) + ") ";
  }
  return s;
}

struct Counts {
  long v, e, f, r, s, h;
  explicit Counts(const Brep& b)
      : v(long(b.vertices())),
        e(long(b.edges())),
        f(long(b.faces())),
        r(long(b.rings())),
        s(long(b.shells())),
        h(b.genus()) {}
};

int randomEdge(const Brep& b, std::mt19937& rng) {
  std::vector<int> live;
  for (size_t h = 0; h < b.halfedges().size(); h++)
    if (b.halfedges()[h].alive) live.push_back(int(h));
  if (live.empty()) return -1;
  return live[rng() % live.size()];
}

int randomRingEdge(const Brep& b, std::mt19937& rng) {
  std::vector<int> rings;
  for (size_t f = 0; f < b.faceTable().size(); f++)
    if (b.faceTable()[f].alive && b.faceTable()[f].base != int(f)) rings.push_back(b.faceTable()[f].edge);
  if (rings.empty()) return -1;
  std::vector<int> loop = b.faceLoop(rings[rng() % rings.size()]);
  return loop[rng() % loop.size()];
}

V3 randomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace

TEST_CASE("brep: random Euler sequences keep the B-rep valid, and each kill undoes its make") {
  std::mt19937 rng(19);
  const int kSequences = 10000, kSteps = 24;
  long steps = 0, refused = 0, undone = 0;
  std::map<std::string, long> ran;
  for (int seq = 0; seq < kSequences; seq++) {
    Brep b;
    for (int step = 0; step < kSteps; step++) {
      const Brep before = b;
      const std::string sig = signature(b);
      const Counts c0(b);
      int op = int(rng() % 11);
      if (b.edges() == 0) op = 0;
      int e = randomEdge(b, rng);
      const int er = op == 4 || op == 5 ? randomRingEdge(b, rng) : -1;  // makeEkillR's and makeFkillRH's ring
      std::string name;
      long dv = 0, de = 0, df = 0, dr = 0;
      bool shellOrHole = false;  // makeFkillRH / killFmakeRH: a shell or a hole changes
      std::function<void(Brep&)> undo;
      try {
        switch (op) {
          case 0: {
            name = "makeVEFS";
            int n = b.makeVEFS(randomPoint(rng), randomPoint(rng));
            dv = 2, de = 1, df = 1;
            undo = [n](Brep& x) { x.killVEFS(n); };
            break;
          }
          case 1: {
            name = "makeEVone";
            int n = b.makeEVone(e, randomPoint(rng));
            dv = 1, de = 1;
            undo = [n](Brep& x) { x.killEV(n); };
            break;
          }
          case 2: {
            name = "makeEV";
            int e1 = e;
            for (int k = int(rng() % 4); k > 0; k--) e1 = b.vertexCW(e1);
            int n = b.makeEV(e, e1, randomPoint(rng));
            dv = 1, de = 1;
            undo = [n](Brep& x) { x.killEV(n); };
            break;
          }
          case 3: {
            name = "makeEF";
            std::vector<int> loop = b.faceLoop(e);
            int n = b.makeEF(e, loop[rng() % loop.size()]);
            de = 1, df = 1;
            undo = [n](Brep& x) { x.killEF(n); };
            break;
          }
          case 4: {
            name = "makeEkillR";
            if (er < 0) continue;
            std::vector<int> loop = b.faceLoop(b.baseface(er));
            int n = b.makeEkillR(er, loop[rng() % loop.size()]);
            de = 1, dr = -1;
            undo = [n](Brep& x) { x.killEmakeR(n); };
            break;
          }
          case 5: {
            name = "makeFkillRH";
            if (er < 0) continue;
            int base = b.baseface(er);
            b.makeFkillRH(er);
            df = 1, dr = -1, shellOrHole = true;
            undo = [er, base](Brep& x) { x.killFmakeRH(er, base); };
            break;
          }
          case 6:
            name = "killEV";
            b.killEV(e);
            dv = -1, de = -1;
            break;
          case 7:
            name = "killEF";
            b.killEF(e);
            de = -1, df = -1;
            break;
          case 8:
            name = "killEmakeR";
            b.killEmakeR(e);
            de = -1, dr = 1;
            break;
          case 9: {
            name = "killFmakeRH";
            b.killFmakeRH(e, randomEdge(b, rng));
            df = -1, dr = 1, shellOrHole = true;
            break;
          }
          default: {
            name = "killVEFS";
            b.killVEFS(e);
            dv = -2, de = -1, df = -1;
            break;
          }
        }
      } catch (const GeomError&) {
        refused++;
        REQUIRE_MESSAGE(signature(b) == sig, "a refused " << name << " changed the B-rep");
        continue;
      }
      steps++;
      ran[name]++;
      std::string why;
      REQUIRE_MESSAGE(b.valid(&why), name << " left it invalid: " << why);
      const Counts c(b);
      CHECK(c.v - c0.v == dv);
      CHECK(c.e - c0.e == de);
      CHECK(c.f - c0.f == df);
      CHECK(c.r - c0.r == dr);
      CHECK(c.v - c.e + c.f - c.r == 2 * (c.s - c.h));
      CHECK(c.h >= 0);
      long ds = c.s - c0.s, dh = c.h - c0.h;
      if (shellOrHole) {
        CHECK_MESSAGE(std::abs(ds) + std::abs(dh) == 1, name << " changed shells by " << ds << ", genus by " << dh);
      } else if (name == "makeVEFS" || name == "killVEFS") {
        CHECK(ds == dv / 2);
        CHECK(dh == 0);
      } else {
        CHECK_MESSAGE(ds == 0, name << " changed the shells");
        CHECK_MESSAGE(dh == 0, name << " changed the genus");
      }
      if (undo) {
        Brep back = b;
        undo(back);
        REQUIRE_MESSAGE(signature(back) == sig, "the kill did not undo " << name);
        REQUIRE(back.valid());
        undone++;
      }
      (void)before;
    }
  }
  MESSAGE("sequences " << kSequences << ", steps applied " << steps << ", refused " << refused
                       << ", kills checked as undoing " << undone);
  for (auto& [n, k] : ran) MESSAGE(n << " " << k);
  CHECK(steps > 100000);
  for (const char* n : {"makeVEFS", "makeEVone", "makeEV", "makeEF", "makeEkillR", "makeFkillRH", "killEV", "killEF",
                        "killEmakeR", "killFmakeRH", "killVEFS"})
    CHECK_MESSAGE(ran[n] > 100, n << " ran only " << ran[n] << " times");
}

TEST_CASE("brep: a wrong handle is refused, never followed") {
  Brep b;
  int e = b.makeVEFS({0, 0, 0}, {1, 0, 0});
  CHECK_THROWS_AS(b.faceCCW(99), GeomError);
  CHECK_THROWS_AS(b.faceCCW(-1), GeomError);
  CHECK_THROWS_AS(b.killEV(e), GeomError);  // alone in its shell: killVEFS's job
  b.killVEFS(e);
  CHECK_THROWS_AS(b.faceCCW(e), GeomError);  // killed
  CHECK(b.valid());
}
