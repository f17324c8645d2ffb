// brepvalues.h: the heap object behind B-rep values and the helpers the B-rep and modelling
// words share. An edge value is {T::Edge, obj: its BrepObj, off: the half-edge number}.
#pragma once
#include "brep.h"
#include "geomvalues.h"

namespace gml {

struct BrepObj : Obj {
  gk::Brep b;
  uint32_t id = 0;  // for printing: -brep3:...-, -edge:12@brep3-
  size_t bytes() const override {
    return sizeof(*this) + b.halfedges().capacity() * sizeof(gk::Brep::HalfEdge) +
           b.verts().capacity() * sizeof(gk::Brep::Vertex) + b.faceTable().capacity() * sizeof(gk::Brep::Face);
  }
  std::string describe() const override;
};

inline BrepObj* brepOf(const Value& v) { return static_cast<BrepObj*>(v.ref.obj); }
inline Value edgeValue(BrepObj* o, int e) { return Value::Ref(T::Edge, o, uint32_t(e)); }

BrepObj* newBrepObj(Interp& I);
BrepObj* currentBrep(Interp& I);               // made on first use, held in Interp::roots
int edgeArg(const Value& v);                   // the half-edge, or rangecheck when it was killed
int edgeIn(const Value& v, const BrepObj* o);  // and it must belong to o
gk::V3 pointArg(const Value& v, const char* what);
void chargeMake(Interp& I);
// Reports the walks round loops a word made: a probe a half-edge, in the word's cost unit.
inline void chargeWalk(const gk::Brep& b) { gk::tick(b.takeWalked()); }

}  // namespace gml
