// test_zip_write.cpp: ZipWriter (zip_write.h), read back by hand from the archive's own records:
// the end record finds the central directory, each entry's header there and in front of its data
// agree, and zlib inflates every entry to the bytes written, with their CRC-32 and size; an empty
// entry and one written in many pieces included; the same entries give the same bytes.
#include <doctest/doctest.h>
#include <zlib.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

TEST_CASE("zip write: sizes and offsets past the ZIP64 threshold go into ZIP64 records that Python's zipfile reads") {
  // The threshold is lowered from 4 GiB to 1000 bytes so the ZIP64 records are written for small
  // entries: the large entry's sizes, the later entries' offsets, the directory's place.
  std::mt19937 rng(11);
  std::string noise(300000, '\0');
  for (char& c : noise) c = char(rng() % 5 + 'a');
  const std::vector<std::pair<std::string, std::string>> entries{
      {"first", "small"}, {"3D/3dmodel.model", noise}, {"after", std::string(2000, 'x')}, {"empty", ""}};
  auto build = [&](uint64_t at) {
    ZipWriter zip("test.zip", 1, at);
    for (const auto& [name, body] : entries) {
      zip.begin(name);
      zip.write(body);
    }
    return zip.finish();
  };
  const std::string plain = build(0xFFFFFFFFull), z64 = build(1000);
  // The plain archive has no ZIP64 record; the other has the record and its locator in front of
  // the end record, which points to them with 0xFFFFFFFF.
  CHECK(plain.find(std::string("PK\x06\x06", 4)) == std::string::npos);
  REQUIRE(z64.size() > 22 + 20 + 56);
  const size_t end = z64.size() - 22, locator = end - 20;
  REQUIRE(le(z64, end, 4) == 0x06054b50);
  CHECK(le(z64, end + 16, 4) == 0xFFFFFFFFu);
  REQUIRE(le(z64, locator, 4) == 0x07064b50);
  const size_t record = le(z64, locator + 8, 4);
  REQUIRE(le(z64, record, 4) == 0x06064b50);
  CHECK(le(z64, record + 24, 4) == entries.size());
  // Python's zipfile (independent of this writer) reads both, checks every CRC and gives the
  // bytes back; a control cut out of the ZIP64 record must fail it.
  if (std::system("/usr/bin/python3 -c 'import zipfile' 2>/dev/null") != 0) {
    MESSAGE("skipped the zipfile check: no /usr/bin/python3");
    return;
  }
  const std::string dir = std::filesystem::temp_directory_path() / ("zip64_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto pythonReads = [&](const std::string& name, const std::string& bytes) {
    const std::string path = dir + "/" + name;
    FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    std::string expect;
    for (const auto& [n, body] : entries) expect += n + ":" + std::to_string(body.size()) + ",";
    const std::string cmd =
        "/usr/bin/python3 -c 'import sys, zipfile\n"
        "z = zipfile.ZipFile(sys.argv[1])\n"
        "assert z.testzip() is None\n"
        "got = \"\".join(\"%s:%d,\" % (i.filename, len(z.read(i))) for i in z.infolist())\n"
        "sys.exit(0 if got == sys.argv[2] else 3)' " +
        path + " '" + expect + "' 2>/dev/null";
    return std::system(cmd.c_str()) == 0;
  };
  CHECK(pythonReads("plain.zip", plain));
  CHECK(pythonReads("zip64.zip", z64));
  std::string broken = z64;
  broken[record + 48] ^= 0x10;  // the directory's offset in the ZIP64 record
  CHECK_FALSE(pythonReads("broken.zip", broken));
  std::filesystem::remove_all(dir);
}
