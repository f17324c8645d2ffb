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
  uint32_t intern(std::string_view s);
  std::string_view str(uint32_t id) const { return strings_[id]; }
  size_t size() const { return strings_.size(); }

 private:
  Names() { strings_.reserve(4096); }
  std::vector<std::string_view> strings_;  // views into storage_, stable
  std::deque<std::string> storage_;
  std::unordered_map<std::string_view, uint32_t> index_;
};

inline uint32_t intern(std::string_view s) { return Names::get().intern(s); }
inline std::string_view nameStr(uint32_t id) { return Names::get().str(id); }

}  // namespace gml
