// pins.h: registration of the two halves (issue 21.1): where the pins go on the parting plane,
// and a pin (on the base) or a socket (in the summit) built into a half's flat cut face.
#pragma once
#include <string>
#include <vector>

#include "geom.h"

namespace gk {

class Scene;

// One pin: q lies in the parting plane; below and above are lattice nodes of the base's and the
// summit's segments on the line through q along the plane's normal, to which the pads (thick
// struts carrying the pin and the socket) run. A blocker is a pad of the summit alone (below = q),
// with no socket, where a pin would come if the summit were put on turned and no strut of the
// summit is in its way already.
struct PinSite {
  V3 q, below, above;
  bool blocker = false;
};

struct PinSiteOptions {
  Box box;            // the lattice's box; its grid points are box.min + h * (i, j, k)
  double h = 0;       // the node grid's step
  double keep = 0;    // the least distance from the pad's line (its whole run across the box)
                      // to the artefact: pad radius + clearance, and the hull's bulge
  double minRun = 0;  // the least length of a socket's pad (the summit's, over the plane)
  double minPin = 0;  // the least length of a pin's pad (the base's) and of a blocker
  int count = 3;      // pins wanted (3 or more)
  double block = 0;   // a summit strut whose axis comes this near a place (pin radius + strut
                      // radius) stops a pin there: no blocker is needed
  double pad = 0;     // a pad's radius, and a pin's: a pin this near a pad off its socket stops
  double pin = 0;
  int pullAxis = -1;                           // for a cut across the frame (a bed's): the parting normal's axis; the
  double pullLo = 0, pullHi = 0, pullRun = 0;  // lines along it from pullLo to pullHi through
                                               // the pad (pullRun each side of the plane) must keep opt.keep too
};

// Chooses opt.count pin sites on the plane (normal along a coordinate axis): the first three
// nearest three corners of the plane's rectangle (inset by the pad), further ones nearest the
// middles of its sides, each on a grid column whose pad line keeps opt.keep from the artefact
// over the box's whole height (so the pads never block the artefact's way out) and has a node
// of `below` under the plane and of `above` over it, the nearest at least minRun (the socket's)
// or minPin (the pin's, a blocker's) away; the nodes a pad passes are cleared (clearOfPads). The sites form a
// triangle (or polygon) that no turn of the summit about the normal maps onto itself, so the
// summit seats one way only; blockers follow the pins (see PinSite). Throws GeomError, saying why, when there are not
// enough sites.
std::vector<PinSite> pinSites(const Lines& below, const Lines& above, const Scene& artefact, const Plane& plane,
                              const PinSiteOptions& opt);

// The turns about the plane's normal (through the rectangle's centre c) of the 4 that keep a
// rectangle's sides along the axes (90, 180 and 270 degrees; 0 excluded) and, for the sites
// given, whether any maps every site onto a site within tol. False means: seats one way only.
bool pinsSymmetric(const std::vector<V3>& sites, V3 c, int axis, double tol);

// Whether p lies within tol of a segment of l (a node of the lattice there, for a pad or a post).
bool onLines(V3 p, const Lines& l, double tol);

// segs with the parts cut out that come nearer a pad than it and they can join cleanly: nearer
// than (pad radius + own radius + gap) to the axis of any of the pad's pieces. A segment that
// passes within tol of the pad's node (its last piece's far end) joins the pad there and is kept
// whole for it; nodes the pad passes lose their struts round it. A stub ending beside a
// pad, or a strut passing it, would otherwise be hulled with the pad's node by solidify, and
// the hull grow into its neighbours (a blob). Pieces shorter than tol are dropped.
Lines clearOfPads(const Lines& segs, const std::vector<Lines>& pads, double gap, double tol);

struct PinStats {
  size_t capTriangles = 0;   // triangles of the flat cut face around the pin, replaced
  size_t fillTriangles = 0;  // triangles that fill it again around the pin's polygon
  double volume = 0;         // volume added (a pin) or taken away (a socket), mm3
  double room = 0;           // distance from the pin's centre to the edge of that face, mm
};

// half with a pin or a socket at c on its flat face in the plane through point with normal out
// (the face's outward normal, towards the other half). The polygon (sides, of apothem `apothem`,
// with a vertex at angle 0 of the frame perpendicularFrame(axis), so that a pin and a socket built
// about the same axis are alike and their gap is the difference of their apothems) is cut into
// the face, which is filled again around it (polyfill), and either a pin rises from it along out
// (height, its top edge chamfered by `chamfer`) or a socket goes into the half (depth `height`,
// flat ceiling). The half stays closed and manifold. Throws GeomError when c is not on such a
// face or the polygon does not fit it with `margin` to spare.
Mesh addPin(const Mesh& half, V3 point, V3 out, V3 axis, V3 c, double apothem, double height, double chamfer, int sides,
            bool socket, double margin, PinStats* stats = nullptr);

}  // namespace gk
