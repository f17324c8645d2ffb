// zip_write.cpp: ZipWriter (zip_write.h).
#include "zip_write.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "geom.h"

namespace gk {

struct ZipWriter::Z {
  z_stream s{};
};

namespace {

void put16(std::string& o, uint32_t v) {
  o += char(v & 0xFF);
  o += char((v >> 8) & 0xFF);
}
void put32(std::string& o, uint32_t v) {
  put16(o, v & 0xFFFF);
  put16(o, v >> 16);
}
void put64(std::string& o, uint64_t v) {
  put32(o, uint32_t(v));
  put32(o, uint32_t(v >> 32));
}
void set32(std::string& o, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) o[at + k] = char((v >> (8 * k)) & 0xFF);
}
void set16(std::string& o, size_t at, uint32_t v) {
  for (int k = 0; k < 2; ++k) o[at + k] = char((v >> (8 * k)) & 0xFF);
}

constexpr uint32_t kDate = (1 << 5) | 1;                          // 1980-01-01, MS-DOS format; time 00:00
constexpr uint32_t kFull = std::numeric_limits<uint32_t>::max();  // "see the ZIP64 record"
constexpr uint32_t kVersion = 20, kVersion64 = 45;                // 2.0: deflate; 4.5: ZIP64

}  // namespace

ZipWriter::ZipWriter(std::string where, int level, uint64_t zip64At)
    : where_(std::move(where)), z_(new Z), level_(level), zip64At_(std::min<uint64_t>(zip64At, kFull)) {}

ZipWriter::~ZipWriter() {
  if (open_) deflateEnd(&z_->s);
}

void ZipWriter::fail(const std::string& why) const { throw GeomError(where_ + ": " + why); }

void ZipWriter::begin(const std::string& name) {
  if (open_) end();
  z_->s = z_stream{};
  if (deflateInit2(&z_->s, level_, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) fail("zlib could not start");
  open_ = true;
  entries_.push_back({name, 0, 0, 0, out_.size()});
  // the local header; crc and sizes are filled in at end()
  put32(out_, 0x04034b50);
  put16(out_, 20);  // version needed: 2.0 (deflate)
  put16(out_, 0);   // flags
  put16(out_, 8);   // deflated
  put16(out_, 0);
  put16(out_, kDate);
  put32(out_, 0);
  put32(out_, 0);
  put32(out_, 0);
  put16(out_, uint32_t(name.size()));
  put16(out_, 0);
  out_ += name;
}

void ZipWriter::deflateSome(std::string_view in, bool last) {
  z_stream& s = z_->s;
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  s.avail_in = uInt(in.size());
  char buf[1 << 16];
  int rc;
  do {
    s.next_out = reinterpret_cast<Bytef*>(buf);
    s.avail_out = sizeof buf;
    rc = deflate(&s, last ? Z_FINISH : Z_NO_FLUSH);
    if (rc == Z_STREAM_ERROR) fail("zlib could not deflate");
    out_.append(buf, sizeof buf - s.avail_out);
  } while (s.avail_out == 0 || (last && rc != Z_STREAM_END));
}

void ZipWriter::write(std::string_view bytes) {
  Entry& e = entries_.back();
  // zlib counts in uInt: large pieces go in parts
  for (size_t at = 0; at < bytes.size(); at += 1u << 30) {
    const std::string_view part = bytes.substr(at, 1u << 30);
    e.crc = uint32_t(crc32_z(e.crc, reinterpret_cast<const Bytef*>(part.data()), part.size()));
    deflateSome(part, false);
  }
  e.size += bytes.size();
}

void ZipWriter::end() {
  if (!open_) return;
  deflateSome({}, true);
  deflateEnd(&z_->s);
  open_ = false;
  Entry& e = entries_.back();
  const size_t head = e.offset + 30 + e.name.size();  // where the extra field (or the data) starts
  e.packed = out_.size() - head;
  set32(out_, e.offset + 14, e.crc);
  if (e.size >= zip64At_ || e.packed >= zip64At_) {
    // The sizes go into a ZIP64 extra field in front of the data (the data moves by 20 bytes;
    // no later entry is written yet).
    std::string extra;
    put16(extra, 1);  // ZIP64 extended information
    put16(extra, 16);
    put64(extra, e.size);
    put64(extra, e.packed);
    out_.insert(head, extra);
    set16(out_, e.offset + 4, kVersion64);
    set32(out_, e.offset + 18, kFull);
    set32(out_, e.offset + 22, kFull);
    set16(out_, e.offset + 28, uint32_t(extra.size()));
    e.local64 = true;
  } else {
    set32(out_, e.offset + 18, uint32_t(e.packed));
    set32(out_, e.offset + 22, uint32_t(e.size));
  }
}

std::string ZipWriter::finish() {
  end();
  const uint64_t dir = out_.size();
  for (const Entry& e : entries_) {
    // ZIP64 fields in their order (sizes, then offset), for those that do not fit
    std::string extra;
    const bool big = e.local64 || e.size >= zip64At_ || e.packed >= zip64At_;
    const bool far = e.offset >= zip64At_;
    if (big || far) {
      put16(extra, 1);
      put16(extra, (big ? 16 : 0) + (far ? 8 : 0));
      if (big) {
        put64(extra, e.size);
        put64(extra, e.packed);
      }
      if (far) put64(extra, e.offset);
    }
    const uint32_t version = extra.empty() ? kVersion : kVersion64;
    put32(out_, 0x02014b50);
    put16(out_, version);  // made by: MS-DOS attributes
    put16(out_, version);
    put16(out_, 0);
    put16(out_, 8);
    put16(out_, 0);
    put16(out_, kDate);
    put32(out_, e.crc);
    put32(out_, big ? kFull : uint32_t(e.packed));
    put32(out_, big ? kFull : uint32_t(e.size));
    put16(out_, uint32_t(e.name.size()));
    put16(out_, uint32_t(extra.size()));
    put16(out_, 0);  // comment
    put16(out_, 0);  // disk
    put16(out_, 0);  // internal attributes
    put32(out_, 0);  // external attributes
    put32(out_, far ? kFull : uint32_t(e.offset));
    out_ += e.name;
    out_ += extra;
  }
  const uint64_t dirSize = out_.size() - dir;
  const uint64_t count = entries_.size();
  const bool many = count >= 0xFFFF, bigDir = dirSize >= zip64At_, farDir = dir >= zip64At_;
  if (many || bigDir || farDir) {
    const uint64_t record = out_.size();
    put32(out_, 0x06064b50);  // ZIP64 end of central directory record
    put64(out_, 44);          // its size past this field
    put16(out_, kVersion64);
    put16(out_, kVersion64);
    put32(out_, 0);  // this disk
    put32(out_, 0);  // the directory's disk
    put64(out_, count);
    put64(out_, count);
    put64(out_, dirSize);
    put64(out_, dir);
    put32(out_, 0x07064b50);  // its locator
    put32(out_, 0);
    put64(out_, record);
    put32(out_, 1);  // disks
  }
  put32(out_, 0x06054b50);
  put16(out_, 0);
  put16(out_, 0);
  put16(out_, many ? 0xFFFF : uint32_t(count));
  put16(out_, many ? 0xFFFF : uint32_t(count));
  put32(out_, bigDir ? kFull : uint32_t(dirSize));
  put32(out_, farDir ? kFull : uint32_t(dir));
  put16(out_, 0);
  return std::move(out_);
}

}  // namespace gk
