// names.cpp: interning of names. Strings are stored once; the index maps views of them to ids.
#include "names.h"

#include "errors.h"

namespace gml {

Names& Names::get() {
  static Names names;
  return names;
}

uint32_t Names::intern(std::string_view s) {
  auto it = index_.find(s);
  if (it != index_.end()) return it->second;
  // The deque keeps the bytes in place as the table grows, so views into them stay valid.
  storage_.emplace_back(s);
  bytes_ += s.size() + 96;
  uint32_t id = uint32_t(strings_.size());
  strings_.push_back(storage_.back());
  index_.emplace(strings_.back(), id);
  return id;
}

uint32_t internLimited(std::string_view s) {
  if (s.size() > Names::kMaxLength)
    raise(Err::limitcheck, "a name of " + std::to_string(s.size()) + " characters is over the limit of " +
                               std::to_string(Names::kMaxLength));
  return intern(s);
}

}  // namespace gml
