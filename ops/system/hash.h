// hash.h: the one hash mixer of gmlrun, for the open-addressed tables (dictionaries, the welds,
// the tolerance grid): Murmur3's 64-bit finaliser, first round. Tables that index by the low
// bits take hashWords as it is; the dictionaries multiply by kHashSpread and take the high bits.
#pragma once
#include <cstdint>

namespace gk {

inline uint64_t hashMix(uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  return x;
}

// A word mixed into a running hash; hashWords(a, b, c) hashes three words in order.
inline uint64_t hashCombine(uint64_t h, uint64_t word) { return hashMix(h ^ word); }
inline uint64_t hashWords(uint64_t a, uint64_t b, uint64_t c) { return hashCombine(hashCombine(hashMix(a), b), c); }

// Fibonacci hashing's multiplier (2^64 / golden ratio): spreads a hash into its high bits.
inline constexpr uint64_t kHashSpread = 0x9E3779B97F4A7C15ull;

}  // namespace gk
