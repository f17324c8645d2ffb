// fuzz_solidify.cpp: libFuzzer target for gk::solidify. The input's bytes are decoded into a
// small strut graph (byte 0: polygon sides 3..18; byte 1: 1-8 nodes; 3 bytes a node, on a
// 0.125 mm lattice so ends coincide, cross and overlap; then 4 bytes a strut: its two nodes,
// or a stub of length 0, and a radius per end, 0.3-2 mm), solidified under a work limit.
//
// A GeomError (a refusal, or the work limit) is fine. Anything else escaping, a sanitizer
// report, or a mesh solidify reports clean (no fallback node, detached strut or clash) that is
// not closed, 2-manifold and outward oriented with one shell per piece it reports
// (tests/unit/solid_check.h) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "refusals.h"
#include "solid_check.h"
#include "solidify.h"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_solidify: %s %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::string bad = solidcheck::selfTest();  // the checks prove themselves first
  if (!bad.empty()) finding("the mesh checks fail their controls:", bad);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  gk::SolidifyOptions opt;
  opt.sides = 3 + data[0] % 16;
  opt.maxWork = 2e7;  // ~20 ms of hull work: a slow input is a hang only past that
  const size_t nn = 1 + data[1] % 8;
  size_t at = 2;
  std::vector<gk::V3> nodes;
  for (size_t i = 0; i < nn && at + 3 <= size; i++, at += 3)
    nodes.push_back(gk::V3(int8_t(data[at]) * 0.125, int8_t(data[at + 1]) * 0.125, int8_t(data[at + 2]) * 0.125));
  if (nodes.empty()) return 0;
  gk::Lines segs;
  for (; at + 4 <= size && segs.size() < 32; at += 4) {
    const size_t a = data[at] % nodes.size(), b = data[at + 1] % (nodes.size() + 1);
    gk::Seg s;
    s.a = nodes[a];
    s.b = b == nodes.size() ? nodes[a] : nodes[b];
    s.ra = 0.3 + 1.7 * data[at + 2] / 255.0;
    s.rb = 0.3 + 1.7 * data[at + 3] / 255.0;
    segs.push_back(s);
  }
  if (segs.empty()) return 0;
  refusalsOnly(
      "solidify",
      [&] {
        gk::SolidifyStats st;
        const gk::Mesh m = gk::solidify(segs, opt, &st);
        if (st.fallbackNodes || st.detachedStruts || st.clashes) return;
        const solidcheck::Topology t = solidcheck::topology(m);
        const std::string counts =
            std::to_string(t.boundaryEdges) + " boundary edges, " + std::to_string(t.overusedEdges) +
            " overused edges, " + std::to_string(t.fanVertices) + " pinched vertices, " +
            std::to_string(t.sameWayEdges) + " same-way edges, " + std::to_string(t.inwardShells) + " inward shells";
        if (!t.closed() || !t.manifold() || !t.oriented())
          finding("a mesh solidify reports clean is not a closed oriented 2-manifold:", counts);
        if (t.shells != st.pieces)
          finding("shells and solidify's pieces differ:",
                  std::to_string(t.shells) + " vs " + std::to_string(st.pieces));
      },
      finding);
  return 0;
}
