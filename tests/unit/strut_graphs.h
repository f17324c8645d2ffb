// strut_graphs.h: random small strut graphs for the solidify property tests, reproducible from
// a seed on any platform (own generator, no std distributions): 1-8 nodes, struts from length 0
// (a stub) to several radii, a radius per strut end (0.3-2 mm, tapers), angles down to 10
// degrees between struts at a node, up to 26 struts at a node, collinear and overlapping
// struts, struts overlapping off their nodes, dangling ends, axis-aligned struts (exact coplanar
// faces) and translated frames.
#pragma once
#include <cstdint>
#include <string>

#include "geom.h"

namespace strutgen {

// splitmix64: a tiny, well-mixed, portable sequence.
struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed) {}
  uint64_t next();
  double uniform(double a, double b);  // in [a, b)
  int below(int n);                    // in [0, n)
  bool chance(double p) { return uniform(0, 1) < p; }
};

// The graph families, in kFamilies: star (one node of valence 2-26, 30 %), tree (2-8 nodes with
// a few extra struts closing cycles, 30 %), pair (two struts at 10-180 degrees, 20 %), chain
// (collinear struts end to end, 10 %), offnode (two struts overlapping with their axes apart, no
// shared node, 10 %).
constexpr int kFamilyCount = 5;
extern const char* const kFamilies[kFamilyCount];

// Graph number `seed`; kind (optional) names its family.
gk::Lines randomGraph(uint64_t seed, std::string* kind = nullptr);

// The smallest angle (degrees) between two struts that share an end point, over the graph
// (180 when no two share one); struts of length 0 are skipped.
double smallestAngle(const gk::Lines& g);

}  // namespace strutgen
