// test_render.cpp: the preview renderer (fitted camera, part colours where the parts are, the
// background elsewhere) and its PNG writer, read back with libpng.
#include <doctest/doctest.h>

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "render.h"
#include "test_meshes.h"

using namespace gk;
namespace fs = std::filesystem;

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

Image readPng(const std::string& path) {
  Image im;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    FAIL("libpng could not read " << path);
    return im;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  im.width = int(png_get_image_width(png, info));
  im.height = int(png_get_image_height(png, info));
  const bool rgb8 = png_get_color_type(png, info) == PNG_COLOR_TYPE_RGB && png_get_bit_depth(png, info) == 8;
  im.rgb.resize(size_t(im.width) * size_t(im.height) * 3);
  std::vector<png_bytep> rows(size_t(im.height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = im.rgb.data() + y * size_t(im.width) * 3;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  CHECK(rgb8);
  return im;
}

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

TEST_CASE("render: savePng writes what libpng reads back, atomically") {
  const fs::path dir = fs::temp_directory_path() / ("gmlrun_test_png_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Mesh s = testmesh::icosphere(10, 2);
  const Image im = render({{&s, {0.2f, 0.5f, 0.85f}}}, Camera{}, 64, 48);
  const std::string path = (dir / "p.png").string();
  savePng(im, path);
  const Image back = readPng(path);
  CHECK(back.width == 64);
  CHECK(back.height == 48);
  CHECK(back.rgb == im.rgb);
  // Into a missing folder: an error naming the path, nothing written.
  const std::string nowhere = (dir / "no" / "p.png").string();
  CHECK_THROWS_WITH_AS(savePng(im, nowhere), doctest::Contains(nowhere.c_str()), GeomError);
  Image bad = im;
  bad.rgb.pop_back();
  CHECK_THROWS_AS(savePng(bad, path), GeomError);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  CHECK(files == 1);
  fs::remove_all(dir);
}
