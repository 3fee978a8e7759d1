#pragma once
// Fast parsing of the plain decimals that fill BVH and AMC files ("-12.3456"). Clinger's fast
// path: when the digits form an integer below 2^53 and there are at most 22 decimals, the
// integer and the power of ten are exact doubles and one division rounds correctly, so the result
// equals std::from_chars'; anything else (exponents, long mantissas, nan, inf) goes to
// std::from_chars.
#include <charconv>
#include <cstdint>
#include <system_error>

namespace kp {

inline std::from_chars_result parse_decimal(const char* first, const char* last, double& value) {
  static constexpr double kPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                         1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = first;
  const bool negative = p < last && *p == '-';
  if (negative) ++p;
  std::uint64_t digits = 0;
  int count = 0, decimals = 0;
  const char* start = p;
  while (p < last && unsigned(*p - '0') < 10) digits = digits * 10 + unsigned(*p++ - '0'), ++count;
  const bool had_integer = p > start;
  if (p < last && *p == '.') {
    ++p;
    const char* fraction = p;
    while (p < last && unsigned(*p - '0') < 10)
      digits = digits * 10 + unsigned(*p++ - '0'), ++count;
    decimals = int(p - fraction);
    if (!had_integer && decimals == 0) return std::from_chars(first, last, value);
  } else if (!had_integer) {
    return std::from_chars(first, last, value);
  }
  const bool plain = p == last || (*p != 'e' && *p != 'E');
  if (!plain || count > 15 || decimals > 22) return std::from_chars(first, last, value);
  const double magnitude = double(digits) / kPowers[decimals];
  value = negative ? -magnitude : magnitude;
  return {p, std::errc()};
}

}  // namespace kp
