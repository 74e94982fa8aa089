// Exact decimals of thousandths (core/decimal.h): the one parser and the two formats.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "algo/core/decimal.h"
#include "algo/core/error.h"

using namespace ql;

TEST(Decimal, ShortestTextDropsTrailingZeros) {
  EXPECT_EQ(milliText(0), "0");
  EXPECT_EQ(milliText(12000), "12");
  EXPECT_EQ(milliText(12500), "12.5");
  EXPECT_EQ(milliText(1125), "1.125");
  EXPECT_EQ(milliText(-125), "-0.125");
  EXPECT_EQ(milliText(-3010), "-3.01");
  EXPECT_EQ(milliText(INT64_MIN), "-9223372036854775.808");
}

TEST(Decimal, FixedTextHasThreeDecimals) {
  EXPECT_EQ(milliTextFixed(0), "0.000");
  EXPECT_EQ(milliTextFixed(1500), "1.500");
  EXPECT_EQ(milliTextFixed(508000), "508.000");
  EXPECT_EQ(milliTextFixed(7), "0.007");
  EXPECT_EQ(milliTextFixed(-125), "-0.125");
  EXPECT_EQ(milliTextFixed(-2001), "-2.001");
}

TEST(Decimal, AlphaIsParsedExactly) {
  EXPECT_EQ(parseAlphaMilli("1"), 1000);
  EXPECT_EQ(parseAlphaMilli("2.5"), 2500);
  EXPECT_EQ(parseAlphaMilli("1.125"), 1125);
  EXPECT_EQ(parseAlphaMilli("10."), 10000);
  EXPECT_EQ(parseAlphaMilli("1000000"), 1000000000);
  // Each text and the first words of its message.
  const char* bad[][2] = {{"0.999", "is below 1"},         {"1.0001", "has more than three decimals"},
                          {"abc", "is not a decimal number"}, {"", "is not a decimal number"},
                          {"1,5", "is not a decimal number"}, {"-2", "is not a decimal number"},
                          {"2000000", "is too large"}};
  for (const auto& b : bad) {
    try {
      parseAlphaMilli(b[0]);
      ADD_FAILURE() << "'" << b[0] << "' was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b[1]), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string("'") + b[0] + "'"), std::string::npos) << e.what();
    }
  }
}
