// lattice_graph.h: the node/strut graph of a set of segments: shared ends and crossings found
// within a tolerance by spatial hashing, segments split there, and connected components.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "geom.h"

namespace gk {

// int64_t(std::floor(x)) for |x| < 2^63, inline (without SSE4.1 std::floor is a library call,
// and the grid lookups here and in solidify take several per point).
inline int64_t floorInt(double x) {
  const int64_t i = int64_t(x);
  return i - int64_t(double(i) > x);
}

// Sorts (key, index) pairs as std::sort does (by key, then index) when they come in index
// order: a stable LSD radix sort on the key, 11-bit digits, as many as the largest key needs.
void sortByKey(std::vector<std::pair<uint64_t, uint32_t>>& v);

// The graph of a frame. A node is a point where segments end, meet or cross (all points within
// tolerance of each other are one node); a strut is a piece of one input segment between two
// consecutive distinct nodes along it.
struct LatticeGraph {
  struct Strut {
    uint32_t a, b;  // end nodes (a != b), in the direction of the input segment
    uint32_t seg;   // index of the input segment it is a piece of
    double t0, t1;  // where it starts and ends along that segment, 0..1, t0 < t1
  };
  std::vector<V3> nodes;      // node positions (an input end point where there is one), in
                              // Morton order (near in space, near in memory)
  std::vector<Strut> struts;  // ordered by their lower node index
  // Incident strut ends, CSR: node i has adj[adjStart[i] .. adjStart[i+1]), each entry
  // 2 * strut + end (end 0: the node is the strut's a, 1: its b).
  std::vector<uint32_t> adjStart, adj;
  size_t crossings = 0;        // nodes that are a crossing or T-junction (not an input end)
  size_t duplicates = 0;       // struts dropped because another strut joined the same two nodes
  size_t droppedSegments = 0;  // input segments shorter than the tolerance or not finite
  double tolerance = 0;        // the tolerance actually used

  size_t valence(uint32_t node) const { return adjStart[node + 1] - adjStart[node]; }
};

// Builds the graph of segs.
//   segs       the segments (radii are ignored here)
//   tolerance  distance under which points are one node and segments touch; <= 0 means
//              1e-6 x the diagonal of the segments' bounding box
// Two segments that pass within the tolerance of each other at interior points are both split
// there (a crossing); a segment end within the tolerance of another segment's interior splits
// that segment (a T-junction). Collinear overlapping segments split each other at their ends,
// and the resulting duplicate struts are dropped. Segments shorter than the tolerance, or
// with a non-finite coordinate, are dropped. Expected time O(n log n) for lattices: a uniform
// grid (sized from the total length and the bounding volume) finds the candidate pairs.
// maxWork > 0: throws WorkLimitError once more than that many candidate pairs were tested (a
// star of 10,000 segments through one cell tests 50 M pairs; solidify passes its limit);
// *pairsTested, when given, receives how many were.
LatticeGraph buildLatticeGraph(const Lines& segs, double tolerance = 0, double maxWork = 0,
                               double* pairsTested = nullptr);

// Connected components of the graph: comp[node] in 0..count-1, numbered in order of their
// first node (0xFFFFFFFF for a node without struts). Returns count.
size_t graphComponents(const LatticeGraph& g, std::vector<uint32_t>& comp);

}  // namespace gk
