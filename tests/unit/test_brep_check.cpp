// test_brep_check.cpp: the B-rep's consistency check and its triangulation (brep_check.cpp).
// valid() must pass a box built by Euler operators and refuse each kind of corruption, naming it;
// toMesh() must give a closed, oriented, manifold mesh of the solid's volume and area, faces with
// rings (holes) included.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>

#include "brep.h"
#include "mesh_check.h"

using namespace gk;

namespace {

// The cube of Factor's extra/gml examples, step by step as its script does: 6 faces, 8 vertices,
// 12 edges, genus 0, the unit cube.
Brep eulerBox() {
  Brep b;
  V3 v[8] = {{1, 1, 1}, {1, 0, 1}, {0, 0, 1}, {0, 1, 1}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  int e = b.makeVEFS(v[0], v[1]);
  int e3 = b.makeEVone(b.makeEVone(e, v[2]), v[3]);
  int a = b.makeEF(b.mate(e), e3);
  int x = b.makeEVone(a, v[7]);
  int c = b.faceCCW(b.faceCCW(x));
  for (int k = 4; k < 7; k++) {
    int n = b.makeEVone(c, v[k]);
    x = b.vertexCW(b.makeEF(x, n));
    c = b.faceCCW(b.faceCCW(x));
    REQUIRE(b.valid());
  }
  b.makeEF(x, b.faceCCW(c));
  return b;
}

// A flat quadrilateral with two faces (a lamina); returns a half-edge of the face whose normal
// points along +z when up, else along -z.
int lamina(Brep& b, const V3 (&p)[4], bool up) {
  int e = b.makeVEFS(p[0], p[1]);
  int e3 = b.makeEVone(b.makeEVone(e, p[2]), p[3]);
  int a = b.makeEF(b.mate(e), e3);
  return (b.faceNormal(a).z > 0) == up ? a : b.mate(a);
}

void checkSolidMesh(const Mesh& m, size_t triangles, double volume, double area) {
  CHECK(m.F.size() == triangles);
  const MeshStats r = analyze(m);
  CHECK(r.closed());
  CHECK(r.manifold());
  CHECK(r.oriented);
  CHECK(r.degenerate == 0);
  CHECK(std::fabs(r.volume - volume) < 1e-9);
  CHECK(r.area == doctest::Approx(area));
}

// The B-rep's tables, writable: only for corrupting a copy on purpose (the object is not const).
template <class T>
std::vector<T>& writable(const std::vector<T>& v) {
  return const_cast<std::vector<T>&>(v);
}

}  // namespace

TEST_CASE("brep check: a closed box by Euler operators is valid and triangulates closed and manifold") {
  const Brep b = eulerBox();
  std::string why;
  CHECK_MESSAGE(b.valid(&why), why);
  CHECK(b.faces() == 6);
  CHECK(b.vertices() == 8);
  CHECK(b.edges() == 12);
  CHECK(b.genus() == 0);
  CHECK(b.eulerChar() == 2);
  Mesh m = b.toMesh();
  CHECK(m.V.size() == 8);
  checkSolidMesh(m, 12, 1.0, 6.0);
}

TEST_CASE("brep check: a face with a ring triangulates round its hole") {
  // A 10 x 10 lamina and a 4 x 4 one inside it; the small one's downward face becomes a ring of
  // the large one's upward face: a sheet with a plugged hole, one shell.
  Brep b;
  const int top = lamina(b, {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}, true);
  const int plug = lamina(b, {{3, 3, 0}, {7, 3, 0}, {7, 7, 0}, {3, 7, 0}}, false);
  CHECK(b.shells() == 2);
  b.killFmakeRH(plug, top);
  std::string why;
  REQUIRE_MESSAGE(b.valid(&why), why);
  CHECK(b.rings() == 1);
  CHECK(b.faces() == 3);
  CHECK(b.shells() == 1);
  // the holed face takes n + 2h - 2 = 8 triangles, the two full ones 2 each; its area is the
  // outer square's less the hole's
  checkSolidMesh(b.toMesh(), 12, 0.0, (100 - 16) + 100 + 16);
}

TEST_CASE("brep check: faces with many rings, and loops touching themselves at a vertex") {
  // A 10 x 10 lamina with plugs (laminae whose downward faces become rings of its upward face). A
  // touching plug is joined to the outer loop by an edge from its first corner (makeEkillR), then
  // that edge is killed (killEV), so the face's loop passes the outer corner twice. A face of c
  // loop corners takes c - 2 + 2b triangles, b the rings left to bridge.
  struct Plug {
    std::array<V3, 4> p;
    bool touches;  // p[0] is a corner of the outer loop
  };
  struct Case {
    std::string name;
    std::vector<Plug> plugs;
    size_t holedTriangles;
    double plugArea;
  };
  auto same = [](V3 a, V3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  std::vector<Plug> grid;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const double x = 2 + 3 * i, y = 2 + 3 * j;
      grid.push_back({{V3(x, y, 0), V3(x + 1, y, 0), V3(x + 1, y + 1, 0), V3(x, y + 1, 0)}, false});
    }
  const std::vector<Case> cases{
      {"a 3 x 3 grid of rings", grid, 4 + 36 - 2 + 2 * 9, 9},
      {"a loop through two outer corners twice, beside a ring",
       {{{V3(0, 0, 0), V3(2, 1, 0), V3(2, 2, 0), V3(1, 2, 0)}, true},
        {{V3(10, 10, 0), V3(8, 9, 0), V3(8, 8, 0), V3(9, 8, 0)}, true},
        {{V3(4, 4, 0), V3(6, 4, 0), V3(6, 6, 0), V3(4, 6, 0)}, false}},
       16 - 2 + 2 * 1,
       2 + 2 + 4},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    Brep b;
    const int top = lamina(b, {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}, true);
    size_t rings = 0;
    for (const Plug& pl : c.plugs) {
      const V3 mid = (pl.p[0] + pl.p[2]) * 0.5, first = pl.touches ? (pl.p[0] + mid) * 0.5 : pl.p[0];
      const int down = lamina(b, {first, pl.p[1], pl.p[2], pl.p[3]}, false);
      b.killFmakeRH(down, top);
      if (!pl.touches) {
        rings++;
        continue;
      }
      // the ring's half-edge from its first corner, the face's from the outer corner
      int er = -1, ef = -1;
      const auto& he = b.halfedges();
      for (int h = 0; h < int(he.size()); h++) {
        if (!he[h].alive) continue;
        const V3 at = b.verts()[he[h].vert].pos;
        if (he[h].face == he[down].face && same(at, first)) er = h;
        if (he[h].face == he[top].face && same(at, pl.p[0])) ef = h;
      }
      REQUIRE(er >= 0);
      REQUIRE(ef >= 0);
      b.killEV(b.makeEkillR(er, ef));
    }
    std::string why;
    REQUIRE_MESSAGE(b.valid(&why), why);
    CHECK(b.rings() == rings);
    CHECK(b.shells() == 1);
    // the holed face, the full face under it, and each plug's upward face (2 triangles each)
    checkSolidMesh(b.toMesh(), c.holedTriangles + 2 + 2 * c.plugs.size(), 0.0, (100 - c.plugArea) + 100 + c.plugArea);
  }
}

TEST_CASE("brep check: valid() refuses each kind of corruption and names it") {
  const Brep box = eulerBox();
  REQUIRE(box.valid());
  // a live half-edge, its mate, and a half-edge of another face
  int h = 0;
  while (!box.halfedges()[h].alive) h++;
  int other = 0;
  while (!box.halfedges()[other].alive || box.halfedges()[other].face == box.halfedges()[h].face) other++;
  const int v = box.halfedges()[h].vert;
  struct Case {
    std::string name;
    std::function<void(Brep&)> corrupt;
    std::string says;
  };
  const std::vector<Case> cases{
      {"a dead mate", [&](Brep& b) { writable(b.halfedges())[h ^ 1].alive = false; }, "mate is dead"},
      {"a dead vertex", [&](Brep& b) { writable(b.verts())[v].alive = false; }, "dead vertex"},
      {"a vertex out of range", [&](Brep& b) { writable(b.halfedges())[h].vert = 1 << 20; }, "dead vertex"},
      {"a face out of range", [&](Brep& b) { writable(b.halfedges())[h].face = -1; }, "dead face"},
      {"a next out of range", [&](Brep& b) { writable(b.halfedges())[h].next = -5; }, "dead next"},
      {"a next on another loop", [&](Brep& b) { writable(b.halfedges())[h].next = other; }, "another loop"},
      {"a vertex's edge elsewhere", [&](Brep& b) { writable(b.verts())[v].edge = b.halfedges()[h].next; },
       "does not start there"},
      {"a face's edge not on it", [&](Brep& b) { writable(b.faceTable())[b.halfedges()[h].face].edge = other; },
       "not on it"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    Brep b = box;
    c.corrupt(b);
    std::string why;
    CHECK_FALSE(b.valid(&why));
    CHECK_MESSAGE(why.find(c.says) != std::string::npos, why);
    CHECK(box.valid());  // the copy was corrupted, not the original
  }
}
