// Exact rationals (algo/rational.h): reduction on both paths of fromWide (64-bit and 128-bit), signs, comparisons.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "algo/core/rational.h"

namespace {

using ql::Rat;

// gcd by Euclid on 128 bits, independent of the code under test.
__int128 gcdWide(__int128 a, __int128 b) {
  if (a < 0) a = -a;
  if (b < 0) b = -b;
  while (b != 0) {
    __int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

// Checks that r is num/den (den > 0) in lowest terms: both divided by their gcd (no products that could overflow).
void expectReduced(const Rat& r, __int128 num, __int128 den) {
  const __int128 g = num == 0 ? den : gcdWide(num, den);
  EXPECT_TRUE(r.n == num / g && r.d == den / g) << r.str();
}

TEST(Rational, FromWideReducesOnBothPaths) {
  std::mt19937_64 rng(77);
  for (int i = 0; i < 20000; ++i) {
    // Small values (the 64-bit path) and products of two 40-bit values (often the 128-bit path).
    const bool wide = i % 2 == 1;
    const int64_t lim = wide ? (int64_t(1) << 40) : 1000;
    std::uniform_int_distribution<int64_t> v(-lim, lim);
    const int64_t g = std::uniform_int_distribution<int64_t>(1, 50)(rng);
    __int128 num = (__int128)v(rng) * g, den = (__int128)std::max<int64_t>(1, std::abs(v(rng))) * g;
    if (wide) num *= v(rng) | 1, den *= std::max<int64_t>(1, std::abs(v(rng)));
    if (i % 3 == 0) den = -den;
    // Keep the reduced value within 64 bits (the type's range).
    const __int128 gg = gcdWide(num, den);
    if (num / gg > INT64_MAX || num / gg < -INT64_MAX || (den < 0 ? -den : den) / gg > INT64_MAX) continue;
    expectReduced(Rat::fromWide(num, den), den < 0 ? -num : num, den < 0 ? -den : den);
  }
}

TEST(Rational, ArithmeticAndOrder) {
  const Rat a(1, 3), b(1, 6);
  EXPECT_EQ(a + b, Rat(1, 2));
  EXPECT_EQ(a - b, Rat(1, 6));
  EXPECT_EQ(a * b, Rat(1, 18));
  EXPECT_EQ(a / b, Rat(2));
  EXPECT_EQ(Rat::fromWide(0, -7), Rat(0));
  EXPECT_EQ(Rat::fromWide(6, -4), Rat(-3, 2));
  EXPECT_LT(Rat(-1, 2), Rat(1, 3));
  EXPECT_EQ(ql::sign(Rat(-2, 5)), -1);
  EXPECT_TRUE(Rat(4, 2).isInteger());
}

} // namespace
