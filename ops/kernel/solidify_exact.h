// solidify_exact.h: solidify's exact union mode (SolidifyOptions::exactUnion).
#pragma once
#include "solidify.h"

namespace gk {

// The union of segs' frustums (convex_union.h frustumPolytope, each end's radius ra/rb, else
// opt.radius; opt.sides sides), exact up to the planes' quantization (~1e-7 of the graph's
// extent): a closed, oriented 2-manifold wherever no two frustums only touch (those contacts are
// counted in stats->exactContacts), every surface point on a frustum's boundary. Length-0
// segments have no shape. stats: struts, unionTriangles, pieces (closed shells), exactContacts;
// no node bounds (the solid never leaves the frustums). Throws GeomError where an end radius
// would be <= 0. Meant for small graphs: the cost grows with the product of overlapping frustums.
Mesh solidifyExactUnion(const Lines& segs, const SolidifyOptions& opt, SolidifyStats* stats);

}  // namespace gk
