// octet_lines.h: the octet's lattice lines for the solidify and lattice-graph tests, and a
// relative difference to compare lengths and volumes by.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "geom.h"
#include "lattice.h"

namespace testmesh {

using namespace gk;

// The six <110> directions of the octet's struts.
inline const V3 kDirs110[6] = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};

inline double relDiff(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// The octet's lattice lines through the box [0, cells*a]^3, clipped to it (long segments that
// cross at the nodes), as the frame script builds them: one ray per line through the FCC nodes.
inline gk::Lines octetLines(int cells, double a) {
  std::vector<Ray> rays;
  const int N = 2 * cells;
  const double far = 4 * cells * a;
  for (V3 d0 : kDirs110) {
    const V3 d = normalized(d0);
    std::vector<std::array<long, 3>> seen;
    for (int i = 0; i <= N; ++i)
      for (int j = 0; j <= N; ++j)
        for (int k = 0; k <= N; ++k) {
          if ((i + j + k) % 2) continue;
          const V3 p{i * a / 2, j * a / 2, k * a / 2};
          const V3 q = p - d * dot(p, d);  // the line's foot: one key per line
          std::array<long, 3> key{std::lround(q.x * 64 / a), std::lround(q.y * 64 / a), std::lround(q.z * 64 / a)};
          if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
          seen.push_back(key);
          rays.push_back({p - d * far, d});
        }
  }
  return clip(rays, {0, 0, 0}, {cells * a, cells * a, cells * a});
}

}  // namespace testmesh
