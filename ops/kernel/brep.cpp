// brep.cpp: the half-edge B-rep's Euler operators, navigation and consistency check. Loop order
// follows GML: a half-edge's vertex is where it starts, next runs counter-clockwise round its
// face seen from outside, and vertexCW(e) = next(mate(e)) is the next half-edge leaving e's vertex.
#include "brep.h"

#include <cmath>
#include <numeric>

namespace gk {

void Brep::fail(const std::string& m) { throw GeomError(m); }

void Brep::check(int e) const {
  if (e < 0 || size_t(e) >= he_.size()) fail("edge " + std::to_string(e) + " is not an edge of this B-rep");
  if (!he_[e].alive) fail("edge " + std::to_string(e) + " was killed");
}

int Brep::prev(int e) const {
  int p = e;
  size_t guard = he_.size() + 1;
  while (he_[p].next != e) {
    p = he_[p].next;
    walked_++;
    if (--guard == 0) fail("broken loop at edge " + std::to_string(e));
  }
  return p;
}

int Brep::newVertex(V3 p) {
  vs_.push_back({p, -1, true});
  nV_++;
  return int(vs_.size() - 1);
}

int Brep::newFace(int base) {
  int f = int(fs_.size());
  fs_.push_back({-1, base < 0 ? f : base, -1, true});
  if (base < 0) nF_++;
  return f;
}

int Brep::newPair() {
  he_.push_back({});
  he_.push_back({});
  he_[he_.size() - 2].alive = he_[he_.size() - 1].alive = true;
  nE_++;
  return int(he_.size() - 2);
}

void Brep::killPair(int e) {
  he_[e].alive = he_[e ^ 1].alive = false;
  nE_--;
}

void Brep::addRing(int ring, int base) {
  if (isBase(ring)) nF_--, nR_++;
  fs_[ring].base = base;
  fs_[ring].nextRing = fs_[base].nextRing;
  fs_[base].nextRing = ring;
}

void Brep::removeRing(int ring) {
  int f = fs_[ring].base;
  while (fs_[f].nextRing != ring) f = fs_[f].nextRing;
  fs_[f].nextRing = fs_[ring].nextRing;
  fs_[ring].nextRing = -1;
  fs_[ring].base = ring;
  nR_--, nF_++;
}

void Brep::setLoopFace(int from, int until, int f) {
  for (int e = from; e != until; e = he_[e].next) he_[e].face = f;
}

void Brep::fixVertex(int v, int a, int b) {
  int& x = vs_[v].edge;
  if (x >= 0 && he_[x].alive && he_[x].vert == v) return;
  x = (he_[a].alive && he_[a].vert == v) ? a : b;
}

void Brep::fixFace(int f, int a, int b) {
  int& x = fs_[f].edge;
  if (x >= 0 && he_[x].alive && he_[x].face == f) return;
  x = (he_[a].alive && he_[a].face == f) ? a : b;
}

// ---------------------------------------------------------------- make

int Brep::makeVEFS(V3 p0, V3 p1) {
  int v0 = newVertex(p0), v1 = newVertex(p1), f = newFace(-1);
  int e = newPair();  // e: v0 → v1, e^1: v1 → v0
  he_[e] = {v0, f, e ^ 1, true, false};
  he_[e ^ 1] = {v1, f, e, true, false};
  vs_[v0].edge = e;
  vs_[v1].edge = e ^ 1;
  fs_[f].edge = e;
  return e ^ 1;
}

int Brep::makeEVone(int e, V3 p) {
  check(e);
  int ep = prev(e), u = he_[e].vert, f = he_[e].face;
  int v = newVertex(p);
  int n = newPair();  // n: v → u (returned, before e), n^1: u → v (after ep)
  he_[n] = {v, f, e, true, false};
  he_[n ^ 1] = {u, f, n, true, false};
  he_[ep].next = n ^ 1;
  vs_[v].edge = n;
  return n;
}

int Brep::makeEV(int e0, int e1, V3 p) {
  check(e0);
  check(e1);
  if (e0 == e1) return makeEVone(e0, p);
  int u = he_[e0].vert;
  if (he_[e1].vert != u) fail("makeEV: the two edges do not start at the same vertex");
  for (int x = he_[e0 ^ 1].next;; x = he_[x ^ 1].next) {  // e1 must be in u's cycle after e0
    if (x == e1) break;
    if (x == e0) fail("makeEV: the second edge is not in the first edge's vertex cycle");
  }
  int p0 = prev(e0), p1 = prev(e1);
  int v = newVertex(p);
  // e0 and the half-edges after it round u, up to e1, move to v
  for (int x = e0; x != e1; x = he_[x ^ 1].next) he_[x].vert = v;
  int n = newPair();  // n: v → u before e1, n^1: u → v before e0
  he_[n] = {v, he_[e1].face, e1, true, false};
  he_[n ^ 1] = {u, he_[e0].face, e0, true, false};
  he_[p1].next = n;
  he_[p0].next = n ^ 1;
  vs_[v].edge = n;
  vs_[u].edge = e1;
  return n;
}

int Brep::makeEF(int e0, int e1) {
  check(e0);
  check(e1);
  int f = he_[e0].face;
  if (he_[e1].face != f) fail("makeEF: the two edges are not on the same face");
  int p0 = prev(e0);
  int g = newFace(-1);
  int n = newPair();  // n: vert(e1) → vert(e0) on the new face, n^1: vert(e0) → vert(e1) on f
  he_[n] = {he_[e1].vert, g, n, true, false};
  he_[n ^ 1] = {he_[e0].vert, f, e1, true, false};
  if (e0 != e1) {
    int p1 = prev(e1);
    setLoopFace(e0, e1, g);
    he_[p1].next = n;
    he_[n].next = e0;
  }
  he_[p0].next = n ^ 1;
  fs_[g].edge = n;
  fs_[f].edge = n ^ 1;
  return n;
}

int Brep::makeEkillR(int er, int ef) {
  check(er);
  check(ef);
  int r = he_[er].face, f = he_[ef].face;
  if (isBase(r) || fs_[r].base != f) fail("makeEkillR: the first edge is not on a ring of the second edge's face");
  int pr = prev(er), pf = prev(ef);
  setLoopFace(er, pr, f);
  he_[pr].face = f;
  int n = newPair();  // n: vert(er) → vert(ef) before ef, n^1: vert(ef) → vert(er) before er
  he_[n] = {he_[er].vert, f, ef, true, false};
  he_[n ^ 1] = {he_[ef].vert, f, er, true, false};
  he_[pf].next = n ^ 1;
  he_[pr].next = n;
  removeRing(r);  // counted as a face now, then killed
  fs_[r].alive = false;
  nF_--;
  return n;
}

void Brep::makeFkillRH(int er) {
  check(er);
  int r = he_[er].face;
  if (isBase(r)) fail("makeFkillRH: the edge is not on a ring");
  removeRing(r);
}

// ---------------------------------------------------------------- kill

void Brep::killVEFS(int e) {
  check(e);
  int m = e ^ 1;
  if (he_[e].next != m || he_[m].next != e)
    fail("killVEFS: the edge is not a lone edge with its two vertices and face");
  int f = he_[e].face;
  if (fs_[f].nextRing >= 0) fail("killVEFS: the face has rings");
  if (!isBase(f)) fail("killVEFS: the edge is on a ring of another face");
  vs_[he_[e].vert].alive = vs_[he_[m].vert].alive = false;
  fs_[f].alive = false;
  nV_ -= 2;
  nF_--;
  killPair(e);
}

void Brep::killEV(int e) {
  check(e);
  int m = e ^ 1, v = he_[e].vert, w = he_[m].vert;
  if (v == w) fail("killEV: the edge is a loop (it starts and ends at one vertex)");
  if (he_[e].next == m && he_[m].next == e) fail("killEV: the edge is alone in its shell; use killVEFS");
  int pe = prev(e), pm = prev(m), ne = he_[e].next, nm = he_[m].next;
  for (int x = nm; x != e; x = he_[x ^ 1].next) he_[x].vert = w;
  if (ne == m) {
    he_[pe].next = nm;  // w was a dead end: e and m go together
  } else if (nm == e) {
    he_[pm].next = ne;
  } else {
    he_[pe].next = ne;
    he_[pm].next = nm;
  }
  killPair(e);
  vs_[v].alive = false;
  nV_--;
  fixVertex(w, ne, nm);
  fixFace(he_[e].face, ne, pe);
  fixFace(he_[m].face, nm, pm);
}

void Brep::killEF(int e) {
  check(e);
  int m = e ^ 1, f1 = he_[e].face, f2 = he_[m].face;
  if (f1 == f2) fail("killEF: both sides of the edge are the same face (use killEmakeR or killEV)");
  if (!isBase(f1)) fail("killEF: the edge's face is a ring (use killEmakeR)");
  if (fs_[f2].base == f1) fail("killEF: the loop across the edge is a ring of the edge's own face");
  int n1 = he_[e].next, n2 = he_[m].next;
  if (n1 == e && n2 == m) fail("killEF: the edge is a loop alone in both its faces");
  int p1 = prev(e), p2 = prev(m);
  for (int x = n1; x != e; x = he_[x].next) he_[x].face = f2;
  if (n1 == e) {
    he_[p2].next = n2;
  } else if (n2 == m) {
    he_[p1].next = n1;
  } else {
    he_[p1].next = n2;
    he_[p2].next = n1;
  }
  const int keep = fs_[f2].base;   // f2 itself, or the face f2 is a ring of
  while (fs_[f1].nextRing >= 0) {  // rings of the killed face go to the one kept
    int r = fs_[f1].nextRing;
    fs_[f1].nextRing = fs_[r].nextRing;
    fs_[r].base = keep;
    fs_[r].nextRing = fs_[keep].nextRing;
    fs_[keep].nextRing = r;
  }
  killPair(e);
  fs_[f1].alive = false;
  nF_--;
  int a = n2 == m ? n1 : n2;
  fixFace(f2, a, n1);
  fixVertex(he_[e].vert, n2, n1);
  fixVertex(he_[m].vert, n1, n2);
}

int Brep::killEmakeR(int e) {
  check(e);
  int m = e ^ 1, f = he_[e].face;
  if (he_[m].face != f) fail("killEmakeR: the two sides of the edge are different faces (use killEF)");
  int n = he_[e].next, nm = he_[m].next;
  if (n == m || nm == e) fail("killEmakeR: the edge ends in a vertex of its own (use killEV)");
  int pe = prev(e), pm = prev(m);
  int r = newFace(-1);  // a base face until addRing makes it a ring
  setLoopFace(nm, e, r);
  he_[pe].next = nm;  // ring: nm .. pe
  he_[pm].next = n;   // face keeps n .. pm
  fs_[r].edge = nm;
  fs_[f].edge = n;
  addRing(r, fs_[f].base);
  killPair(e);
  fixVertex(he_[e].vert, n, nm);
  fixVertex(he_[m].vert, nm, n);
  return nm;
}

void Brep::killFmakeRH(int eface, int ebase) {
  check(eface);
  check(ebase);
  int f = he_[eface].face, b = he_[ebase].face;
  if (!isBase(f) || !isBase(b)) fail("killFmakeRH: both edges must be on base faces, not rings");
  if (f == b) fail("killFmakeRH: the two edges are on the same face");
  if (fs_[f].nextRing >= 0) fail("killFmakeRH: the face to become a ring has rings of its own");
  addRing(f, b);
}

void Brep::moveV(int e, V3 p) {
  check(e);
  vs_[he_[e].vert].pos = p;
}

void Brep::moveE(int e, V3 d) {
  check(e);
  vs_[he_[e].vert].pos = vs_[he_[e].vert].pos + d;
  if (he_[e ^ 1].vert != he_[e].vert) vs_[he_[e ^ 1].vert].pos = vs_[he_[e ^ 1].vert].pos + d;
}

void Brep::moveF(int e, V3 d) {
  for (int x : faceLoop(e)) {
    bool seen = false;  // a vertex met twice on the loop moves once
    for (int y = e; y != x; y = he_[y].next) seen |= he_[y].vert == he_[x].vert;
    if (!seen) vs_[he_[x].vert].pos = vs_[he_[x].vert].pos + d;
  }
}

// ---------------------------------------------------------------- queries

int Brep::baseface(int e) const {
  check(e);
  return fs_[fs_[he_[e].face].base].edge;
}

int Brep::nextring(int e) const {
  check(e);
  const Face& f = fs_[he_[e].face];
  return f.nextRing >= 0 ? fs_[f.nextRing].edge : fs_[f.base].edge;
}

std::vector<int> Brep::faceLoop(int e) const {
  check(e);
  std::vector<int> out;
  int x = e;
  do {
    out.push_back(x);
    x = he_[x].next;
    if (out.size() > he_.size()) fail("broken loop at edge " + std::to_string(e));
  } while (x != e);
  walked_ += out.size();
  return out;
}

int Brep::faceDegree(int e) const { return int(faceLoop(e).size()); }

int Brep::valence(int e) const {
  check(e);
  int n = 0, x = e;
  do {
    n++;
    x = he_[x ^ 1].next;
    if (size_t(n) > he_.size()) fail("broken vertex cycle at edge " + std::to_string(e));
  } while (x != e);
  walked_ += size_t(n);
  return n;
}

V3 Brep::faceNormal(int e) const {
  V3 n;
  for (int x : faceLoop(e)) {
    V3 a = vs_[he_[x].vert].pos, b = vs_[he_[he_[x].next].vert].pos;
    n = n + V3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  double l = std::sqrt(dot(n, n));
  if (!(l > 0)) fail("the face of edge " + std::to_string(e) + " has no normal (its points are collinear)");
  return n / l;
}

V3 Brep::faceMidpoint(int e) const {
  std::vector<int> loop = faceLoop(e);
  V3 s;
  for (int x : loop) s = s + vs_[he_[x].vert].pos;
  return s / double(loop.size());
}

size_t Brep::shells() const {
  std::vector<int> up(vs_.size());
  std::iota(up.begin(), up.end(), 0);
  auto find = [&](int x) {
    while (up[x] != x) x = up[x] = up[up[x]];
    return x;
  };
  auto join = [&](int a, int b) { up[find(a)] = find(b); };
  for (size_t h = 0; h < he_.size(); h += 2)
    if (he_[h].alive) join(he_[h].vert, he_[h + 1].vert);
  for (size_t f = 0; f < fs_.size(); f++)
    if (fs_[f].alive && !isBase(int(f))) join(he_[fs_[f].edge].vert, he_[fs_[fs_[f].base].edge].vert);
  size_t n = 0;
  for (size_t v = 0; v < vs_.size(); v++)
    if (vs_[v].alive && find(int(v)) == int(v)) n++;
  return n;
}

}  // namespace gk
