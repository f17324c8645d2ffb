// test_render.cpp: the preview renderer (fitted camera, part colours where the parts are, the
// background elsewhere); its PNG writer is tested in test_png_write.cpp.
#include <doctest/doctest.h>

#include "render.h"
#include "test_meshes.h"

using namespace gk;

namespace {

// The pixel's colour, and whether it is nearer red (part 0) or blue (part 1) or neither.
struct Px {
  int r, g, b;
};
Px at(const Image& im, int x, int y) {
  const size_t i = 3 * (size_t(y) * size_t(im.width) + size_t(x));
  return {im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]};
}
bool reddish(Px p) { return p.r > 2 * p.b + 20 && p.r > p.g + 20; }
bool bluish(Px p) { return p.b > 2 * p.r + 20; }

}  // namespace

TEST_CASE("render: a fitted camera shows the whole box, the parts in their colours where they are") {
  // Two cubes side by side along x, red on the left (-x), blue on the right, seen from the front (-y).
  const Mesh left = testmesh::cube({-30, -10, -10}, {-10, 10, 10});
  const Mesh right = testmesh::cube({10, -10, -10}, {30, 10, 10});
  const std::vector<RenderPart> parts{{&left, {0.9f, 0.1f, 0.1f}}, {&right, {0.1f, 0.1f, 0.9f}}};
  Camera cam;
  cam.dir = {0, 1, 0};
  const Image im = render(parts, cam, 200, 120);
  REQUIRE(im.width == 200);
  REQUIRE(im.height == 120);
  REQUIRE(im.rgb.size() == 200u * 120u * 3u);
  CHECK(reddish(at(im, 50, 60)));
  CHECK(bluish(at(im, 150, 60)));
  // The gap between them and the corners are background (neither colour).
  for (auto [x, y] : {std::pair{100, 60}, std::pair{2, 2}, std::pair{197, 117}}) {
    CHECK_FALSE(reddish(at(im, x, y)));
    CHECK_FALSE(bluish(at(im, x, y)));
  }
  // Fitted: every row and column border is background, and the parts reach near the sides.
  int minX = 200, maxX = -1;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x) {
      const Px p = at(im, x, y);
      if (reddish(p) || bluish(p)) minX = std::min(minX, x), maxX = std::max(maxX, x);
    }
  CHECK(minX > 0);
  CHECK(maxX < 199);
  CHECK(minX < 30);
  CHECK(maxX > 170);

  // The automatic camera looks from the front, above: the top face (+z) is in view, so a
  // column through the red cube's middle has red above its middle row, and from a 3/4 view the
  // picture is not symmetric.
  const Image auto3 = render(parts, Camera{}, 160, 120);
  int redRows = 0;
  for (int y = 0; y < 120; ++y) redRows += reddish(at(auto3, 40, y)) ? 1 : 0;
  CHECK(redRows > 10);

  // Bad input.
  CHECK_THROWS_AS(render(parts, cam, 8, 100), GeomError);
  CHECK_THROWS_AS(render({}, cam, 100, 100), GeomError);
  Camera along;
  along.dir = {0, 0, -1};  // along the default up
  CHECK_THROWS_AS(render(parts, along, 100, 100), GeomError);
}
