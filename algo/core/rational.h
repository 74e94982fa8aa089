// Exact rational numbers on 64-bit integers (products taken in 128 bits): every geometric decision is exact.
#pragma once
#include <cstdint>
#include <numeric>
#include <string>

#include "algo/core/error.h"

namespace ql {

struct Rat {
  int64_t n = 0; // numerator
  int64_t d = 1; // denominator, always > 0, gcd(n, d) == 1

  Rat() = default;
  Rat(int64_t num) : n(num), d(1) {}
  Rat(int64_t num, int64_t den) : n(num), d(den) { normalize(); }

  void normalize() {
    QL_ASSERT(d != 0, "rational with zero denominator");
    if (d < 0) { n = -n; d = -d; }
    if (d == 1) return;
    uint64_t g = gcd64(uint64_t(n < 0 ? -n : n), uint64_t(d));
    if (g > 1) { n /= int64_t(g); d /= int64_t(g); }
  }
  // Binary gcd (Stein): no divisions, fast for the small values of chart coordinates.
  static uint64_t gcd64(uint64_t a, uint64_t b) {
    if (a == 0) return b;
    if (b == 0) return a;
    int shift = __builtin_ctzll(a | b);
    a >>= __builtin_ctzll(a);
    do {
      b >>= __builtin_ctzll(b);
      if (a > b) { uint64_t t = a; a = b; b = t; }
      b -= a;
    } while (b != 0);
    return a << shift;
  }
  static Rat fromWide(__int128 num, __int128 den) {
    if (den < 0) { num = -num; den = -den; }
    // Most results fit in 64 bits: reduce them with the binary gcd instead of 128-bit divisions.
    if (den <= INT64_MAX && num <= INT64_MAX && num >= -INT64_MAX) {
      Rat r; r.n = (int64_t)num; r.d = (int64_t)den;
      if (r.d == 1) return r;
      uint64_t g = gcd64(uint64_t(r.n < 0 ? -r.n : r.n), uint64_t(r.d));
      if (g > 1) { r.n /= int64_t(g); r.d /= int64_t(g); }
      return r;
    }
    __int128 a = num < 0 ? -num : num, b = den;
    while (b != 0) { __int128 t = a % b; a = b; b = t; }
    if (a > 1) { num /= a; den /= a; }
    QL_ASSERT(num <= INT64_MAX && num >= INT64_MIN && den <= INT64_MAX, "rational overflow");
    Rat r; r.n = (int64_t)num; r.d = (int64_t)den; return r;
  }
  double toDouble() const { return double(n) / double(d); }
  bool isInteger() const { return d == 1; }
  std::string str() const { return d == 1 ? std::to_string(n) : std::to_string(n) + "/" + std::to_string(d); }
};

inline Rat operator+(const Rat& a, const Rat& b) { return Rat::fromWide((__int128)a.n * b.d + (__int128)b.n * a.d, (__int128)a.d * b.d); }
inline Rat operator-(const Rat& a, const Rat& b) { return Rat::fromWide((__int128)a.n * b.d - (__int128)b.n * a.d, (__int128)a.d * b.d); }
inline Rat operator*(const Rat& a, const Rat& b) { return Rat::fromWide((__int128)a.n * b.n, (__int128)a.d * b.d); }
inline Rat operator/(const Rat& a, const Rat& b) {
  QL_ASSERT(b.n != 0, "rational division by zero");
  return Rat::fromWide((__int128)a.n * b.d, (__int128)a.d * b.n);
}
inline Rat operator-(const Rat& a) { Rat r = a; r.n = -r.n; return r; }
inline int cmp(const Rat& a, const Rat& b) {
  __int128 l = (__int128)a.n * b.d, r = (__int128)b.n * a.d;
  return l < r ? -1 : (l > r ? 1 : 0);
}
inline bool operator<(const Rat& a, const Rat& b) { return cmp(a, b) < 0; }
inline bool operator>(const Rat& a, const Rat& b) { return cmp(a, b) > 0; }
inline bool operator<=(const Rat& a, const Rat& b) { return cmp(a, b) <= 0; }
inline bool operator>=(const Rat& a, const Rat& b) { return cmp(a, b) >= 0; }
inline bool operator==(const Rat& a, const Rat& b) { return a.n == b.n && a.d == b.d; }
inline bool operator!=(const Rat& a, const Rat& b) { return !(a == b); }
inline int sign(const Rat& a) { return a.n > 0 ? 1 : (a.n < 0 ? -1 : 0); }

} // namespace ql
