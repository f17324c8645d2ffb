// dict.h: PostScript dictionaries, open-addressed hash tables keyed by values. Names hash by id,
// so a lookup on the hot path is a multiply, a mask and one or two compares.
#pragma once
#include "hash.h"
#include "value.h"

namespace gml {

struct DictObj : Obj {
  struct Slot {
    Value key;  // type Null = empty (aux 1 = deleted)
    Value val;
  };
  std::vector<Slot> slots;  // size is a power of two
  uint32_t count = 0;       // live entries
  uint32_t used = 0;        // live + deleted
  uint32_t capacity = 0;    // the capacity asked for at creation, reported by maxlength
  // The first few name keys ever put (kFewNames + 1: more), so begin and end can forget the
  // cached lookups of just those names instead of all of them (Interp::forgetNames).
  static constexpr uint8_t kFewNames = 8;
  uint8_t nfew = 0;
  uint32_t few[kFewNames];

  explicit DictObj(uint32_t cap = 8);
  Value* find(const Value& key);        // key must be normalised (normKey)
  inline Value* findName(uint32_t id);  // fast path for name keys
  void put(const Value& key, const Value& val);
  // The bytes of the new table when one more key would make put() grow it, else 0.
  size_t growBytes() const {
    if ((size_t(used) + 1) * 4 <= slots.size() * 3) return 0;
    return (size_t(count + 1) * 2 > slots.size() ? 2 : 1) * slots.size() * sizeof(Slot);
  }
  bool remove(const Value& key);

  void trace(std::vector<Obj*>& work) override;
  size_t bytes() const override { return sizeof(*this) + slots.capacity() * sizeof(Slot); }

 private:
  void grow();
};

// Bumped whenever any dictionary gains or loses a key or moves its slots, and whenever the
// dictionary stack changes: name lookups cache their result per name until it moves.
inline uint64_t gDictEpoch = 1;

// Strings become names and integral reals become integers, as PostScript does for keys.
Value normKey(const Value& k);
uint64_t hashKey(const Value& k);

inline uint64_t hashName(uint32_t id) { return uint64_t(id) * gk::kHashSpread; }

inline Value* DictObj::findName(uint32_t id) {
  size_t mask = slots.size() - 1;
  size_t h = size_t(hashName(id) >> 32) & mask;
  for (;;) {
    Slot& s = slots[h];
    if (s.key.type == T::Name) {
      if (s.key.name == id) return &s.val;
    } else if (s.key.type == T::Null && s.key.aux == 0) {
      return nullptr;
    }
    h = (h + 1) & mask;
  }
}

}  // namespace gml
