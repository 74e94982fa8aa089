// Mixing integers into well-spread hashes, for the hash tables of exact searches (a hash only picks a slot or rules
// a candidate out; equality is always decided on the values themselves).
#pragma once
#include <cstdint>

namespace ql {

// splitmix64's finalizer: every input bit reaches every output bit.
inline uint64_t scrambleBits(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

// The hash h with the value x mixed in.
inline uint64_t mixHash(uint64_t h, uint64_t x) { return scrambleBits(h ^ (x + 0x9e3779b97f4a7c15ull)); }

} // namespace ql
