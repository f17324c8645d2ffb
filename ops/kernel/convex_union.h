// convex_union.h: the exact union of convex polytopes as one closed, oriented triangle mesh of its
// boundary, by plane-based geometry: every plane is quantized to integers in a local frame, a
// vertex is a triple of planes and every predicate (a vertex against a plane) is the sign of an
// exact determinant, so the union's topology never depends on rounding. Used by solidify's exact
// union mode (SolidifyOptions::exactUnion).
#pragma once
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geom.h"

namespace gk {

// A bounding plane: the polytope lies on the side n . (x - p) <= 0; n need not be unit. A plane
// through a point that several polytopes share (a node) should be given that point as p: the
// quantized plane then passes through the quantized point exactly. With beyond > 0 it passes
// that far (mm) beyond p itself instead (not its rounding), so that p (a strut's end on its axis)
// is strictly inside the polytope, never outside the union by a rounding; such a plane is never
// taken as one with a plane without. fit (optional): points meant to lie on the plane (a face's
// corners): its integer normal is then the one near n, and its offset the one, that keep them
// closest (for faces at a grazing angle to their neighbours, whose shared vertices a normal's
// rounding would move far).
// open: the union's boundary on this plane (facing this way) is left out; its outline comes back
// as loops (a strut's ring plane where a sleeve goes on).
struct UnionPlane {
  V3 n, p;
  double beyond = 0;
  std::vector<V3> fit;
  bool open = false;
};

// A convex polytope: the points behind every plane; box must hold it.
struct UnionPolytope {
  std::vector<UnionPlane> planes;
  Box box;
};

struct ConvexUnionStats {
  size_t pieces = 0;               // polytopes with an interior (after quantization)
  size_t planes = 0;               // distinct planes after snapping
  size_t snapped = 0;              // input planes found equal (or opposite) to an earlier one
  size_t polygons = 0;             // convex boundary polygons of the union
  size_t vertices = 0;             // distinct vertices
  size_t tJunctions = 0;           // vertices inserted on other polygons' edges
  size_t welded = 0;               // vertices merged with one that rounds to within 1e-3 quantization units
  size_t voids = 0;                // cavities of the union (inward shells), filled: their shells dropped
  size_t clashes = 0;              // triangle pairs crossing once rounded (exact check; 0 unless every try failed)
  size_t tries = 0;                // frames tried (another when the rounded mesh had a clash)
  size_t boundaryEdges = 0;        // edges used once (0 when the union was computed right)
  size_t nonManifoldEdges = 0;     // edges used by more than two triangles: pieces touching along an edge
  size_t nonManifoldVertices = 0;  // vertices whose triangles form several fans: pieces touching at a point
};

// The frustum solidify's struts are: regular n-gons of radius ra about a and rb about b, in the
// frame gk::perpendicularFrame((b - a) / |b - a|), corner k at angle 2 pi k / sides, and their
// convex hull (one plane per side; caps 3e-8 mm beyond a and b, less where its sides graze them:
// moved out by t, a side at slope L / |rb - ra| grows the ring by t |rb - ra| / L, kept under
// 1e-6 of its radius). Empty (no planes) when a == b.
UnionPolytope frustumPolytope(V3 a, V3 b, double ra, double rb, int sides);
// The same with the polygons' frame given (e1, e2: unit, perpendicular to each other and to b - a;
// corner k at a + (e1 cos + e2 sin)(2 pi k / sides) ra): pieces of one strut that must share
// their corners (a strut cut into parts) take its frame, not one found again from each part.
UnionPolytope frustumPolytope(V3 a, V3 b, double ra, double rb, int sides, V3 e1, V3 e2);

// The union of the polytopes. Planes whose unit normals agree within 1e-7 and whose points lie
// within 1e-7 of the polytopes' extent of each other are taken as one plane (or one plane and its
// opposite), so faces meant to be coplanar are. Faces shared by two polytopes facing the same way
// are kept once, facing each other are removed. Returns a mesh whose vertices are the exact
// vertices rounded to doubles (each distinct exact vertex once), its triangles oriented outward,
// with no degenerate triangle and no T-junction; it is a closed 2-manifold unless polytopes touch
// only along an edge or at a point (counted in stats: such contacts are reported, not repaired).
// Cavities (closed inward shells) are filled. Returns true when the mesh is a closed 2-manifold. Throws GeomError when
// the polytopes' extent is not finite or a polytope has more planes than it can handle (1 << 16).
// loops (optional): the outlines of the boundary left open on open planes, each a cycle of vertex
// indices into out running as the removed face did (counter-clockwise seen from outside, so the
// mesh's boundary half-edges run the other way); the mesh is then closed but for them.
bool convexUnion(const std::vector<UnionPolytope>& pieces, Mesh& out, ConvexUnionStats* stats = nullptr,
                 std::vector<std::vector<uint32_t>>* loops = nullptr);

// Unions met before, by their quantized planes (see convexUnionAt). Not thread-safe: one per thread.
class ConvexUnionCache {
 public:
  explicit ConvexUnionCache(size_t maxEntries = 4096) : maxEntries_(maxEntries) {}
  size_t hits = 0, misses = 0;  // calls served by a copy, and computed
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::vector<int64_t> key;
    Mesh mesh;                                 // about the point
    std::vector<std::vector<uint32_t>> loops;  // into mesh
    bool ok = false;
    ConvexUnionStats stats;
  };
  size_t maxEntries_;
  std::unordered_map<uint64_t, std::vector<size_t>> index_;  // key hash -> entries
  std::vector<Entry> entries_;
  friend bool convexUnionAt(V3, const std::vector<UnionPolytope>&, Mesh&, ConvexUnionStats*, ConvexUnionCache*,
                            std::vector<std::vector<uint32_t>>*);
};

// The union of pieces about a point o (a node; pieces in the same coordinates as o), appended to
// out: their union computed about o in a frame of its own (origin o, a power-of-two unit, plane
// points on multiples of 1/16 unit and normals on 2^-40 of their largest component: moved by
// under 1e-9 of the extent), then moved by o rounded to the output grid of the pieces where they
// are (exactly: the vertices are on that grid; the whole lies within half a grid step of where it
// would be). So the same struts about another point (a regular lattice's nodes) are the same
// numbers once snapped, but where one falls within a rounding of a half-step: with a cache the
// union is then a copy of the first one's, moved (cache->hits), the same mesh as computing it
// there, when the two share an output grid (coordinates in the same power-of-two range). loops: as convexUnion's (open
// planes). Returns as convexUnion does.
bool convexUnionAt(V3 o, const std::vector<UnionPolytope>& pieces, Mesh& out, ConvexUnionStats* stats = nullptr,
                   ConvexUnionCache* cache = nullptr, std::vector<std::vector<uint32_t>>* loops = nullptr);

}  // namespace gk
