// dict.cpp: the dictionary hash table: key normalisation, hashing, lookup, insertion and growth.
#include "dict.h"

#include <bit>
#include <cmath>
#include <cstddef>

#include "hash.h"
#include "names.h"

namespace gml {

DictObj::DictObj(uint32_t cap) : capacity(cap) {
  // The capacity asked for is a hint: tables grow as needed, so a huge request (72036854 dict)
  // costs nothing until it is filled.
  size_t n = std::bit_ceil(std::max<size_t>(8, std::min<size_t>(cap, 1u << 16) * 2));
  slots.resize(n);
}

Value normKey(const Value& k) {
  if (k.type == T::String) return Value::Name(internLimited(k.sv()));
  if (k.type == T::Real && std::isfinite(k.r) && k.r == std::floor(k.r) && std::fabs(k.r) < 9.2e18)
    return Value::Int(int64_t(k.r));
  if (k.type == T::Name) return Value::Name(k.name);  // executable and literal names are one key
  Value c = k;
  c.flags = 0;
  return c;
}

using gk::hashMix;

uint64_t hashKey(const Value& k) {
  switch (k.type) {
    case T::Name:
      return hashName(k.name);
    case T::Int:
      return hashMix(uint64_t(k.i)) * gk::kHashSpread;
    case T::Real: {
      uint64_t b;
      std::memcpy(&b, &k.r, 8);
      return hashMix(b) * gk::kHashSpread;
    }
    case T::Bool:
      return k.b ? 0x1234567ull << 32 : 0x7654321ull << 32;
    case T::Vec2:
    case T::Vec3: {
      uint64_t h = 0;
      for (int i = 0; i < 3; i++) {
        uint64_t b;
        std::memcpy(&b, &k.v[i], 8);
        h = gk::hashCombine(h, b);
      }
      return h * gk::kHashSpread;
    }
    case T::Op:
      return hashMix(uint64_t(uintptr_t(k.op))) * gk::kHashSpread;
    default:
      return hashMix(uint64_t(uintptr_t(k.ref.obj)) ^ (uint64_t(k.ref.off) << 40) ^ k.len) * gk::kHashSpread;
  }
}

bool sameValue(const Value& a, const Value& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case T::Null:
    case T::Mark:
      return true;
    case T::Name:
      return a.name == b.name;
    case T::Int:
      return a.i == b.i;
    case T::Real:
      return a.r == b.r;
    case T::Bool:
      return a.b == b.b;
    case T::Vec2:
    case T::Vec3:
      return a.v[0] == b.v[0] && a.v[1] == b.v[1] && a.v[2] == b.v[2];
    case T::Op:
      return a.op == b.op;
    case T::RegLoad:
    case T::RegStore:
      return a.name == b.name && a.aux == b.aux;  // aux: ;x or :x
    default:
      return a.ref.obj == b.ref.obj && a.ref.off == b.ref.off && a.len == b.len;
  }
}

Value* DictObj::find(const Value& key) {
  if (key.type == T::Name) return findName(key.name);
  size_t mask = slots.size() - 1;
  size_t h = size_t(hashKey(key) >> 32) & mask;
  for (;;) {
    Slot& s = slots[h];
    if (s.key.type == T::Null) {
      if (s.key.aux == 0) return nullptr;
    } else if (sameValue(s.key, key)) {
      return &s.val;
    }
    h = (h + 1) & mask;
  }
}

void DictObj::put(const Value& key, const Value& val) {
  if (Value* v = find(key)) {
    *v = val;
    return;
  }
  gDictEpoch++;
  if ((used + 1) * 4 > slots.size() * 3) grow();
  size_t mask = slots.size() - 1;
  size_t h = size_t(hashKey(key) >> 32) & mask;
  while (slots[h].key.type != T::Null) h = (h + 1) & mask;
  if (slots[h].key.aux == 0) used++;
  slots[h].key = key;
  slots[h].key.aux = 0;
  slots[h].val = val;
  count++;
  if (key.type == T::Name && nfew <= kFewNames) {
    if (nfew < kFewNames) few[nfew] = key.name;
    nfew++;
  }
}

bool DictObj::remove(const Value& key) {
  Value* v = find(key);
  if (!v) return false;
  Slot* s = reinterpret_cast<Slot*>(reinterpret_cast<char*>(v) - offsetof(Slot, val));
  s->key = Value();
  s->key.aux = 1;  // deleted: lookups probe past it
  s->val = Value();
  count--;
  gDictEpoch++;
  return true;
}

void DictObj::grow() {
  gDictEpoch++;
  std::vector<Slot> old;
  old.swap(slots);
  size_t n = old.size();
  if (size_t(count + 1) * 2 > n) n *= 2;
  slots.assign(n, Slot{});
  count = used = nfew = 0;
  for (auto& s : old)
    if (s.key.type != T::Null) put(s.key, s.val);
}

void DictObj::trace(std::vector<Obj*>& work) {
  for (auto& s : slots) {
    if (s.key.type == T::Null) continue;
    pushChild(work, s.key);
    pushChild(work, s.val);
  }
}

}  // namespace gml
