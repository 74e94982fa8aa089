#include "algo/core/decimal.h"

#include <cctype>
#include <cstdio>

#include "algo/core/error.h"

namespace ql {

std::string milliText(int64_t t) {
  std::string s = t < 0 ? "-" : "";
  const uint64_t a = t < 0 ? uint64_t(-(t + 1)) + 1 : uint64_t(t);
  s += std::to_string(a / 1000);
  const uint64_t f = a % 1000;
  if (f != 0) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%03u", unsigned(f));
    std::string fs = buf;
    while (fs.back() == '0') fs.pop_back();
    s += "." + fs;
  }
  return s;
}

std::string milliTextFixed(int64_t t) {
  const uint64_t a = t < 0 ? uint64_t(-(t + 1)) + 1 : uint64_t(t);
  char frac[8];
  std::snprintf(frac, sizeof frac, "%03u", unsigned(a % 1000));
  return std::string(t < 0 ? "-" : "") + std::to_string(a / 1000) + "." + frac;
}

int64_t parseAlphaMilli(const std::string& text) {
  const std::string bad = "alpha '" + text + "' ";
  size_t i = 0;
  int64_t whole = 0, frac = 0;
  int fracDigits = 0;
  bool digits = false;
  while (i < text.size() && std::isdigit((unsigned char)text[i])) {
    whole = whole * 10 + (text[i] - '0');
    digits = true;
    if (whole > 1000000) throw InputError(bad + "is too large (at most 1000000)");
    ++i;
  }
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit((unsigned char)text[i])) {
      if (++fracDigits > 3) throw InputError(bad + "has more than three decimals");
      frac = frac * 10 + (text[i] - '0');
      digits = true;
      ++i;
    }
  }
  if (!digits || i != text.size()) throw InputError(bad + "is not a decimal number");
  while (fracDigits < 3) {
    frac *= 10;
    ++fracDigits;
  }
  const int64_t milli = whole * 1000 + frac;
  if (milli < 1000) throw InputError(bad + "is below 1 (the paper requires alpha >= 1)");
  return milli;
}

} // namespace ql
