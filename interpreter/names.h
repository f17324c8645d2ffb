// names.h: the process-wide table of interned names. A name is a 32-bit id; comparing names
// is comparing ids, and dictionary lookup hashes the id.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>
#include <deque>

namespace gml {

class Names {
 public:
  static Names& get();
  // Names longer than this are refused (limitcheck), as in Ghostscript: names are never freed,
  // so a name is not a place to keep data.
  static constexpr size_t kMaxLength = 1023;
  uint32_t intern(std::string_view s);
  // Bytes held by the table: every name's text plus ~96 bytes of bookkeeping (the string, its view and the index node).
  // They are never collected, so --max-memory counts them too (Interp::memoryInUse).
  size_t bytes() const { return bytes_; }
  std::string_view str(uint32_t id) const { return strings_[id]; }
  size_t size() const { return strings_.size(); }

 private:
  Names() { strings_.reserve(4096); }
  std::vector<std::string_view> strings_;  // views into storage_, stable
  std::deque<std::string> storage_;
  std::unordered_map<std::string_view, uint32_t> index_;
  size_t bytes_ = 0;
};

inline uint32_t intern(std::string_view s) { return Names::get().intern(s); }
// intern for names made from data (cvn, string keys, source text): limitcheck past kMaxLength.
uint32_t internLimited(std::string_view s);
inline std::string_view nameStr(uint32_t id) { return Names::get().str(id); }

}  // namespace gml
