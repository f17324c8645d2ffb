// zip_write.h: a ZIP archive built in memory (PKWARE APPNOTE: local headers, central directory,
// end record, and ZIP64's records where a size or offset passes 32 bits), its entries deflated by
// zlib as they are written: the container of a 3MF (write_3mf.cpp). Entries carry no time
// (1980-01-01), so the same content gives the same bytes.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gk {

class ZipWriter {
 public:
  // level: zlib's, 1 (fastest) to 9. Throws GeomError "WHERE: WHY" on a zlib failure.
  // A size or offset at or past zip64At (ZIP's own 0xFFFFFFFF unless a test asks for less) is
  // written in ZIP64's records; an archive that needs none is plain ZIP.
  ZipWriter(std::string where, int level, uint64_t zip64At = 0xFFFFFFFFull);
  ~ZipWriter();
  ZipWriter(const ZipWriter&) = delete;
  ZipWriter& operator=(const ZipWriter&) = delete;
  void begin(const std::string& name);  // a new entry (the last one ended)
  void write(std::string_view bytes);   // more of it
  void end();                           // the entry done
  std::string finish();                 // the archive (ends an entry still open)

 private:
  struct Entry {
    std::string name;
    uint32_t crc = 0;
    uint64_t size = 0, packed = 0, offset = 0;
    bool local64 = false;  // its local header carries ZIP64 sizes
  };
  void deflateSome(std::string_view in, bool last);
  void fail(const std::string& why) const;
  std::string where_, out_;
  std::vector<Entry> entries_;
  struct Z;
  std::unique_ptr<Z> z_;
  int level_;
  uint64_t zip64At_;
  bool open_ = false;
};

}  // namespace gk
