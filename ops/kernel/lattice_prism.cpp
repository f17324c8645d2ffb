// lattice_prism.cpp: one closed n-sided prism per segment, and the exact volume of one (lattice.h).
#include "lattice_detail.h"

namespace gk {
using namespace latticedetail;

// ------------------------------------------------------------------------------ prism

Mesh prism(const Lines& segs, double radius, int sides) {
  checkSides(sides);
  const Ring ring(sides);
  const uint32_t n = uint32_t(sides);
  Mesh m;
  if (double(segs.size()) * 2 * n >= double(0xFFFFFFFFu)) throw GeomError("prism: too many segments for one mesh");
  m.V.reserve(segs.size() * 2 * n);
  m.F.reserve(segs.size() * (4 * n - 4));
  std::vector<V3> ringV(2 * n);
  for (const Seg& s : segs) {
    if (!prismVertices(s, radius, ring, ringV.data())) continue;
    const uint32_t A = uint32_t(m.V.size()), B = A + n;
    m.V.insert(m.V.end(), ringV.begin(), ringV.end());
    for (uint32_t k = 0; k < n; ++k) {  // sides, outward for the right-handed (u, v, w)
      uint32_t k1 = (k + 1) % n;
      m.F.push_back({A + k, A + k1, B + k1});
      m.F.push_back({A + k, B + k1, B + k});
    }
    for (uint32_t k = 1; k + 1 < n; ++k) {  // caps: +w at b, -w at a
      m.F.push_back({B, B + k, B + k + 1});
      m.F.push_back({A, A + k + 1, A + k});
    }
  }
  return m;
}

double prismVolume(const Seg& s, double radius, int sides) {
  checkSides(sides);
  if (!finite(s.a) || !finite(s.b)) return 0;
  double L = norm(s.b - s.a);
  if (!(L > 0)) return 0;
  double ra, rb;
  endRadii(s, radius, ra, rb);
  const double k = 0.5 * sides * std::sin(2 * std::numbers::pi / sides);  // n-gon area / r^2
  const double Aa = k * ra * ra, Ab = k * rb * rb;
  return L / 3 * (Aa + Ab + std::sqrt(Aa * Ab));
}

}  // namespace gk
