// test_png_write.cpp: savePng (png_write.cpp). The file is read back twice: by libpng, and by the
// test's own decoder (the chunk layout and every chunk's CRC by the PNG spec, the image data
// inflated by zlib and unfiltered here), which proves itself on a corrupted copy first. A failed
// write leaves nothing behind.
#include <doctest/doctest.h>

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "render.h"
#include "test_mesh_io.h"

namespace {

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

// CRC-32 as the PNG spec gives it (polynomial 0xEDB88320, over the chunk's type and data).
uint32_t crc32png(const std::string& s) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

uint32_t be32(const std::string& s, size_t at) {
  return uint32_t(uint8_t(s[at])) << 24 | uint32_t(uint8_t(s[at + 1])) << 16 | uint32_t(uint8_t(s[at + 2])) << 8 |
         uint8_t(s[at + 3]);
}

struct Decoded {
  std::string why;  // empty when the file is a well-formed 8-bit RGB PNG
  std::vector<std::string> chunks;
  Image image;
};

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The test's own PNG reader for what savePng writes (8-bit RGB, not interlaced).
Decoded decode(const std::string& f) {
  Decoded d;
  if (f.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return d.why = "no PNG signature", d;
  std::string idat;
  size_t at = 8;
  while (at + 12 <= f.size()) {
    const uint32_t n = be32(f, at);
    if (at + 12 + n > f.size()) return d.why = "a chunk runs past the end", d;
    const std::string body = f.substr(at + 4, 4 + n);
    if (crc32png(body) != be32(f, at + 8 + n)) return d.why = "a bad CRC in " + body.substr(0, 4), d;
    d.chunks.push_back(body.substr(0, 4));
    if (d.chunks.back() == "IHDR") {
      if (n != 13) return d.why = "IHDR is not 13 bytes", d;
      d.image.width = int(be32(body, 4));
      d.image.height = int(be32(body, 8));
      if (body[12] != 8 || body[13] != 2 || body[16] != 0) return d.why = "not 8-bit RGB without interlace", d;
    }
    if (d.chunks.back() == "IDAT") idat += body.substr(4);
    at += 12 + n;
  }
  if (at != f.size()) return d.why = "bytes after the last chunk", d;
  if (d.chunks.empty() || d.chunks.front() != "IHDR" || d.chunks.back() != "IEND")
    return d.why = "IHDR is not first or IEND not last", d;
  const size_t W = size_t(d.image.width), H = size_t(d.image.height), stride = 3 * W;
  std::string raw(H * (stride + 1), '\0');
  uLongf got = uLongf(raw.size());
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &got, reinterpret_cast<const Bytef*>(idat.data()),
                 uLong(idat.size())) != Z_OK ||
      got != raw.size())
    return d.why = "the image data do not inflate to the picture's size", d;
  d.image.rgb.assign(H * stride, 0);
  for (size_t y = 0; y < H; ++y) {
    const int filter = uint8_t(raw[y * (stride + 1)]);
    for (size_t x = 0; x < stride; ++x) {
      const int v = uint8_t(raw[y * (stride + 1) + 1 + x]);
      const int a = x >= 3 ? d.image.rgb[y * stride + x - 3] : 0, b = y ? d.image.rgb[(y - 1) * stride + x] : 0,
                c = x >= 3 && y ? d.image.rgb[(y - 1) * stride + x - 3] : 0;
      const int pred = filter == 0 ? 0 : filter == 1 ? a : filter == 2 ? b : filter == 3 ? (a + b) / 2 : paeth(a, b, c);
      if (filter > 4) return d.why = "an unknown row filter", d;
      d.image.rgb[y * stride + x] = uint8_t(v + pred);
    }
  }
  return d;
}

// A picture with every byte position telling: red along x, green along y, blue a hash.
Image gradient(int w, int h) {
  Image im{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = im.rgb.data() + 3 * (size_t(y) * size_t(w) + size_t(x));
      p[0] = uint8_t(x * 255 / std::max(1, w - 1));
      p[1] = uint8_t(y * 255 / std::max(1, h - 1));
      p[2] = uint8_t((x * 131 + y * 71) & 0xff);
    }
  return im;
}

}  // namespace

TEST_CASE("png: the file is a well-formed PNG: chunks, CRCs, header, and the pixels inflated by zlib") {
  TempDir tmp("png_decode");
  for (auto [w, h] : {std::pair{1, 1}, {7, 5}, {300, 2}, {64, 48}}) {
    CAPTURE(w);
    CAPTURE(h);
    const Image im = gradient(w, h);
    const std::string path = tmp / "g.png";
    savePng(im, path);
    const std::string bytes = readBytes(path);
    const Decoded d = decode(bytes);
    REQUIRE_MESSAGE(d.why.empty(), d.why);
    CHECK(d.image.width == w);
    CHECK(d.image.height == h);
    CHECK(d.image.rgb == im.rgb);
    CHECK(std::count(d.chunks.begin(), d.chunks.end(), "sRGB") == 1);
    CHECK(std::count(d.chunks.begin(), d.chunks.end(), "IDAT") >= 1);
    // The decoder's control: one byte changed inside the image data is a bad CRC.
    std::string bad = bytes;
    bad[bytes.size() - 12 - 4] ^= 0x10;  // the last byte of the last IDAT chunk's data
    CHECK(decode(bad).why.find("bad CRC") != std::string::npos);
    CHECK(decode(bytes.substr(0, bytes.size() - 1)).why != "");
  }
}

TEST_CASE("render: savePng writes what libpng reads back, atomically") {
  TempDir tmp("png");
  const Mesh s = testmesh::icosphere(10, 2);
  const Image im = render({{&s, {0.2f, 0.5f, 0.85f}}}, Camera{}, 64, 48);
  const std::string path = tmp / "p.png";
  savePng(im, path);
  const Image back = readPng(path);
  CHECK(back.width == 64);
  CHECK(back.height == 48);
  CHECK(back.rgb == im.rgb);
  // Into a missing folder: an error naming the path, nothing written.
  const std::string nowhere = tmp / "no/p.png";
  CHECK_THROWS_WITH_AS(savePng(im, nowhere), doctest::Contains(nowhere.c_str()), GeomError);
  Image bad = im;
  bad.rgb.pop_back();
  CHECK_THROWS_AS(savePng(bad, path), GeomError);
  CHECK_THROWS_AS(savePng(Image{0, 5, {}}, tmp / "empty.png"), GeomError);
  CHECK(tmp.files() == 1);
  CHECK(readPng(path).rgb == im.rgb);  // the refused writes left the first file as it was
}
