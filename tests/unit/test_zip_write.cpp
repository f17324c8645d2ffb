// test_zip_write.cpp: ZipWriter (zip_write.h), read back by hand from the archive's own records:
// the end record finds the central directory, each entry's header there and in front of its data
// agree, and zlib inflates every entry to the bytes written, with their CRC-32 and size; an empty
// entry and one written in many pieces included; the same entries give the same bytes.
#include <doctest/doctest.h>
#include <zlib.h>

#include <random>
#include <string>
#include <vector>

#include "zip_write.h"

using namespace gk;

namespace {

uint32_t le(const std::string& s, size_t at, int n) {
  uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = v << 8 | uint8_t(s[at + k]);
  return v;
}

std::string inflated(const std::string& packed, size_t size) {
  std::string out(size, '\0');
  z_stream z{};
  REQUIRE(inflateInit2(&z, -15) == Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  z.avail_in = uInt(packed.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int rc = inflate(&z, Z_FINISH);
  CHECK(rc == Z_STREAM_END);
  CHECK(z.avail_out == 0);
  inflateEnd(&z);
  return out;
}

}  // namespace

TEST_CASE("zip write: entries come back through the central directory, inflated, with CRC and size") {
  std::mt19937 rng(7);
  std::string noise(300000, '\0');
  for (char& c : noise) c = char(rng() % 7 + 'a');  // compressible, not trivially
  const std::vector<std::pair<std::string, std::string>> entries{
      {"[Content_Types].xml", "<Types/>\n"}, {"empty", ""}, {"3D/3dmodel.model", noise}};
  auto build = [&] {
    ZipWriter zip("test.zip", 1);
    for (const auto& [name, body] : entries) {
      zip.begin(name);
      for (size_t at = 0; at < body.size(); at += 4099) zip.write(std::string_view(body).substr(at, 4099));
    }
    return zip.finish();
  };
  const std::string z = build();
  CHECK(build() == z);
  REQUIRE(z.size() >= 22);
  const size_t end = z.size() - 22;
  REQUIRE(le(z, end, 4) == 0x06054b50);
  CHECK(le(z, end + 8, 2) == entries.size());
  const size_t dirSize = le(z, end + 12, 4), dir = le(z, end + 16, 4);
  CHECK(dir + dirSize == end);
  size_t at = dir;
  for (const auto& [name, body] : entries) {
    CAPTURE(name);
    REQUIRE(le(z, at, 4) == 0x02014b50);
    const uint32_t crc = le(z, at + 16, 4), packed = le(z, at + 20, 4), size = le(z, at + 24, 4);
    const uint32_t nameLen = le(z, at + 28, 2), local = le(z, at + 42, 4);
    CHECK(le(z, at + 10, 2) == 8);  // deflated
    CHECK(z.substr(at + 46, nameLen) == name);
    CHECK(size == body.size());
    CHECK(crc == uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
    // the local header says the same
    REQUIRE(le(z, local, 4) == 0x04034b50);
    CHECK(le(z, local + 14, 4) == crc);
    CHECK(le(z, local + 18, 4) == packed);
    CHECK(le(z, local + 22, 4) == size);
    CHECK(z.substr(local + 30, le(z, local + 26, 2)) == name);
    const size_t data = local + 30 + le(z, local + 26, 2) + le(z, local + 28, 2);
    CHECK(inflated(z.substr(data, packed), size) == body);
    if (body.size() > 1000) CHECK(packed < body.size() / 2);
    at += 46 + nameLen + le(z, at + 30, 2) + le(z, at + 32, 2);
  }
  CHECK(at == end);
}
