// bench_fit: the fitting kernels on a real scan scaled to 60 mm, median of 5:
// capHoles, a demoulding shadow (d = 1.75 mm), the removability ray test (every vertex of the
// scan against a 6-cell octet half would be typical; here against the scan itself, the worst
// case: every ray starts on the surface) and the support measure.
//   bench_fit [SCAN]   (default ../shared/artefacts/nefertiti_lowres.obj; skipped if absent)
#include <cstdio>
#include <filesystem>

#include "process_heap.h"
#include "fit.h"
#include "mesh_io.h"
#include "timing.h"

using namespace gk;

int main(int argc, char** argv) {
  gk::setUpProcessHeap();  // as gmlrun runs them
  std::string path = argc > 1 ? argv[1] : "../shared/artefacts/nefertiti_lowres.obj";
  if (!std::filesystem::exists(path)) {
    std::printf("skip: %s is absent\n", path.c_str());
    return 0;
  }
  Mesh m = loadMesh(path);
  Box b = m.bbox();
  double s = 60 / std::max({b.size().x, b.size().y, b.size().z});
  for (auto& p : m.V) p = p * s;
  std::printf("%s: %zu triangles, scaled to 60 mm\n", path.c_str(), m.F.size());
  Mesh capped;
  double tc = benchutil::median(5, [&] { capped = capHoles(m); });
  double ts = benchutil::median(5, [&] { Shadow sh(capped, {0, 0, -1}, 1.75); });
  Scene sc(capped);
  size_t nb = 0;
  double tr = benchutil::median(5, [&] { nb = blockedVertices(capped, capped, {0, 0, 1}); });
  Lines l;
  Box cb = capped.bbox();
  for (double x = cb.min.x; x <= cb.max.x; x += 5)
    for (double y = cb.min.y; y <= cb.max.y; y += 5) l.push_back({{x, y, cb.min.z - 5}, {x, y, cb.max.z + 5}});
  double sup = 0;
  double tsu = benchutil::median(5, [&] { sup = supportLength(l, sc, 6.75); });
  std::printf(
      "closeholes %8.2f ms\nshadow     %8.2f ms\npullblocked %7.2f ms (%zu vertices, %zu blocked)\n"
      "support    %8.2f ms (%zu lines, %.0f mm)\n",
      tc * 1e3, ts * 1e3, tr * 1e3, capped.V.size(), nb, tsu * 1e3, l.size(), sup);
}
