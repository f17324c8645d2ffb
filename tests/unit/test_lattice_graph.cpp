// test_lattice_graph.cpp: nodes, crossings and struts of lattice lines (ops/kernel/lattice_graph.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "hull3.h"
#include "lattice_graph.h"
#include "mesh_check.h"
#include "octet_lines.h"

using namespace gk;
using namespace testmesh;

TEST_CASE("solidify: node finding splits crossings, merges shared ends, drops duplicates") {
  Lines ls = {{{-10, 0, 0}, {10, 0, 0}},
              {{0, -10, 0}, {0, 10, 0}},  // a crossing
              {{10, 0, 0}, {20, 0, 0}},   // collinear, end to end
              {{5, 0, 0}, {5, 5, 0}},     // T on the first
              {{12, 0, 0}, {15, 0, 0}}};  // overlaps the third
  LatticeGraph g = buildLatticeGraph(ls);
  // nodes: the ends, the crossing (0,0,0), (5,0,0) split point, 12 and 15 on the third
  std::vector<uint32_t> comp;
  CHECK(graphComponents(g, comp) == 1);
  CHECK(g.crossings == 1);  // (0,0,0); the T and the overlap split at input ends
  size_t maxVal = 0;
  for (uint32_t v = 0; v < g.nodes.size(); ++v) maxVal = std::max(maxVal, g.valence(v));
  CHECK(maxVal == 4);
  // strut count: x axis -10..0..5..10..12..15..20 (6), y axis 2, T 1; overlap duplicates gone
  CHECK(g.struts.size() == 9);
  CHECK(g.duplicates == 1);
}

TEST_CASE("solidify: lattice lines clipped to a box become the octet's struts") {
  const Lines lines = octetLines(3, 10);
  LatticeGraph g = buildLatticeGraph(lines);
  // interior FCC nodes have 12 struts
  size_t twelve = 0;
  for (uint32_t v = 0; v < g.nodes.size(); ++v) twelve += g.valence(v) == 12;
  CHECK(twelve > 0);
  double lenSegs = totalLength(lines), lenStruts = 0;
  for (auto& s : g.struts) lenStruts += norm(g.nodes[s.b] - g.nodes[s.a]);
  CHECK(relDiff(lenStruts, lenSegs) < 1e-9);
  for (auto& s : g.struts) CHECK(norm(g.nodes[s.b] - g.nodes[s.a]) <= 10 / std::sqrt(2.0) + 1e-9);
}

// ---------------------------------------------------------------------------- solidify
