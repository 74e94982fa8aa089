// Exact decimals of fixed-point values in thousandths (energies, alpha): the one place that parses and formats them.
#pragma once
#include <cstdint>
#include <string>

namespace ql {

// The shortest exact decimal: 12000 -> "12", 12500 -> "12.5", -125 -> "-0.125".
std::string milliText(int64_t thousandths);

// Three decimals always: 1500 -> "1.500", -125 -> "-0.125".
std::string milliTextFixed(int64_t thousandths);

// Parses a decimal alpha such as "1", "2.5", "1.125" exactly into thousandths; throws InputError when it has
// more than three decimals, is not a number, is above 1000000 or is below 1.
int64_t parseAlphaMilli(const std::string& text);

} // namespace ql
