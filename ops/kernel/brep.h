// brep.h: a half-edge boundary representation with rings (holes in faces), as in Havemann and
// Fellner's combined B-reps that GML models with, and its Euler operators. Plain C++: the
// interpreter's words (ops/brep.cpp) are thin wrappers.
//
// Why not OpenMesh's PolyMesh itself: an Euler sequence passes through states it cannot hold
// (a face of two half-edges after makeVEFS, a face with rings, a loop edge), and every operator
// must refuse a bad handle before changing anything. OpenMesh does the work it is good at on the
// finished shape (brep_tools.cpp and ops/openmesh/: Catmull-Clark subdivision, decimation).
//
// Half-edges come in pairs: h and h^1 are mates. A half-edge starts at its vertex and belongs to
// one loop (a face or a ring); next is the following half-edge of that loop (GML's faceCCW).
// A face is a base face (base == itself) with a list of rings, or a ring (base = its face).
// Slots are never reused, so a handle to a killed element stays an error, never another element.
// Every operator checks its preconditions before it changes anything and throws GeomError.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "geom.h"

namespace gk {

class Brep {
 public:
  struct HalfEdge {
    int vert = -1, face = -1, next = -1;
    bool alive = false, sharp = false;
  };
  struct Vertex {
    V3 pos;
    int edge = -1;
    bool alive = false;
  };
  struct Face {
    int edge = -1, base = -1, nextRing = -1;
    bool alive = false;
  };

  // ---- Euler operators (GML's names and stack effects; edges are half-edge indices)
  int makeVEFS(V3 p0, V3 p1);            // → half-edge from p1's vertex to p0's
  int makeEVone(int e, V3 p);            // spike at e's vertex; → half-edge from the new vertex
  int makeEV(int e0, int e1, V3 p);      // splits the vertex of e0, e1; → half-edge from the new vertex
  int makeEF(int e0, int e1);            // e0, e1 on one loop; → half-edge of the new face
  int makeEkillR(int ering, int eface);  // joins a ring to its face; → the new half-edge
  void makeFkillRH(int ering);           // the ring becomes a face of its own
  void killVEFS(int e);
  void killEV(int e);                      // removes e's vertex, joining it to e's other end
  void killEF(int e);                      // removes e's face, joining it to its mate's
  int killEmakeR(int e);                   // splits e's loop into it and a ring; → half-edge of the ring
  void killFmakeRH(int eface, int ebase);  // face of eface becomes a ring of ebase's face
  void moveV(int e, V3 p);
  void moveE(int e, V3 d);
  void moveF(int e, V3 d);

  // ---- navigation (checked)
  int mate(int e) const {
    check(e);
    return e ^ 1;
  }
  int faceCCW(int e) const {
    check(e);
    return he_[e].next;
  }
  int faceCW(int e) const {
    check(e);
    return prev(e);
  }
  int vertexCW(int e) const {
    check(e);
    return he_[e ^ 1].next;
  }
  int vertexCCW(int e) const {
    check(e);
    return prev(e) ^ 1;
  }
  int baseface(int e) const;  // a half-edge of the base face of e's loop
  int nextring(int e) const;  // the next ring of e's base face, or back to the base face
  bool isBaseface(int e) const {
    check(e);
    return isBase(he_[e].face);
  }
  // ---- queries
  V3 vertexPos(int e) const {
    check(e);
    return vs_[he_[e].vert].pos;
  }
  int valence(int e) const;
  int faceDegree(int e) const;
  V3 faceNormal(int e) const;  // unit Newell normal; throws for a degenerate loop
  V3 faceMidpoint(int e) const;
  std::vector<int> faceLoop(int e) const;
  bool alive(int e) const { return e >= 0 && size_t(e) < he_.size() && he_[e].alive; }
  void check(int e) const;  // throws unless e is a live half-edge
  void setSharp(int e, bool s) {
    check(e);
    he_[e].sharp = he_[e ^ 1].sharp = s;
  }
  bool sharp(int e) const {
    check(e);
    return he_[e].sharp;
  }

  // ---- whole shape
  size_t vertices() const { return nV_; }
  size_t edges() const { return nE_; }  // mate pairs
  size_t faces() const { return nF_; }  // base faces
  size_t rings() const { return nR_; }
  size_t shells() const;  // connected components (a ring joins its face)
  long eulerChar() const { return long(nV_) - long(nE_) + long(nF_) - long(nR_); }
  long genus() const { return long(shells()) - eulerChar() / 2; }  // V-E+F-R = 2(S-H)
  // Full consistency check; on failure, why says what is wrong.
  bool valid(std::string* why = nullptr) const;
  // Triangulates every base face with its rings (fillPolygons in the face's plane); loops of
  // fewer than three vertices give no triangles.
  Mesh toMesh() const;
  // A closed, oriented polygon surface as a B-rep (brep_tools.cpp); throws unless every edge
  // has one face on each side and every vertex is manifold.
  static Brep fromPolygons(const std::vector<V3>& points, const std::vector<std::vector<int>>& faces);
  size_t slots() const { return he_.size() + vs_.size() + fs_.size(); }
  // Half-edges stepped over by walks round loops and vertices since the last call (so a word
  // on a face of a million edges is charged for it under --max-steps).
  size_t takeWalked() const {
    size_t w = walked_;
    walked_ = 0;
    return w;
  }
  const std::vector<HalfEdge>& halfedges() const { return he_; }
  const std::vector<Vertex>& verts() const { return vs_; }
  const std::vector<Face>& faceTable() const { return fs_; }

 private:
  int prev(int e) const;
  int newVertex(V3 p);
  int newFace(int base);
  int newPair();
  void killPair(int e);
  void addRing(int ring, int base);
  void removeRing(int ring);
  bool isBase(int f) const { return fs_[f].base == f; }
  void setLoopFace(int from, int until, int f);  // from..until (exclusive) along next
  void fixVertex(int v, int a, int b);           // v.edge := a or b if it pointed at a dead edge
  void fixFace(int f, int a, int b);
  [[noreturn]] static void fail(const std::string& m);

  std::vector<HalfEdge> he_;
  std::vector<Vertex> vs_;
  std::vector<Face> fs_;
  size_t nV_ = 0, nE_ = 0, nF_ = 0, nR_ = 0;
  mutable size_t walked_ = 0;
};

// OpenMesh's uniform Catmull-Clark subdivider, steps times, on a B-rep without rings.
Brep catmullClark(const Brep& b, int steps);
// OpenMesh's quadric decimater, down to about targetTriangles (a manifold triangle mesh).
Mesh decimate(const Mesh& m, size_t targetTriangles);

}  // namespace gk
