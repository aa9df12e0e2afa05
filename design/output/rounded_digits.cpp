#include "output/rounded_digits.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace truckopt {

namespace {

// 10^0 .. 10^22, each a double exactly.
constexpr double kExactPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                   1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxExactPower = 22;
constexpr int kMaxDigits = 15;  // the scaled value's integer below 10^15, in 64 bits with room

// a x 10^k with one rounding (an exact power, one correctly rounded product or quotient);
// NaN where 10^|k| is no double exactly.
double scaled_by_power_of_ten(double a, int k) {
  if (k > kMaxExactPower || k < -kMaxExactPower) return std::nan("");
  return k >= 0 ? a * kExactPowers[k] : a / kExactPowers[-k];
}

// `scaled` (a x 10^k, within half an ulp of the exact product) rounded to the integer
// nearest the exact product; false where the two could round differently (within a few
// ulps of a half, which holds every exact tie) or where the scaling was not exact.
bool nearest_integer(double scaled, std::uint64_t& integer) {
  if (!(scaled < kExactPowers[kMaxDigits])) return false;  // and NaN
  const double whole = double(std::uint64_t(scaled));  // floor: scaled >= 0
  const double fraction = scaled - whole;               // exact
  if (std::abs(fraction - 0.5) <= scaled * 0x1p-50) return false;
  integer = std::uint64_t(whole) + (fraction > 0.5);
  return true;
}

// The decimal digits of `n`, `count` of them with leading zeros, ending at `end`.
void write_digits(char* end, std::uint64_t n, int count) {
  for (int i = 0; i < count; ++i, n /= 10) *--end = char('0' + n % 10);
}

using Written = std::optional<std::to_chars_result>;

// printf's "%.{places}e" of a >= 0, or nothing where this cannot tell the digits.
Written scientific(char* p, char* last, double a, bool negative, int places) {
  const int digits = places + 1;
  if (digits > kMaxDigits) return std::nullopt;
  std::uint64_t integer = 0;
  int exponent = 0;
  if (a != 0.0) {
    // floor(log10(a)) or one less, from a's binary exponent b (2^b <= a < 2^(b+1)):
    // floor(b log10(2)), as floor(b 78913 / 2^18) is for |b| < 1,650.
    std::uint64_t bits;
    std::memcpy(&bits, &a, sizeof bits);
    const int binary_exponent = int(bits >> 52) - 1023;
    exponent = (binary_exponent * 78913) >> 18;
    double scaled = scaled_by_power_of_ten(a, digits - 1 - exponent);
    if (scaled >= kExactPowers[digits]) scaled = scaled_by_power_of_ten(a, digits - 1 - ++exponent);
    if (!nearest_integer(scaled, integer)) return std::nullopt;
    if (integer == std::uint64_t(kExactPowers[digits])) {  // 9.99...96 rounded to 10.0...0
      integer /= 10;
      ++exponent;
    }
  }
  // Two digits: within the exact powers' reach the exponent lies in -22 .. 36.
  const int e = std::abs(exponent), exponent_digits = 2;
  if (last - p < negative + 1 + (places > 0) + places + 2 + exponent_digits)
    return std::to_chars_result{last, std::errc::value_too_large};
  if (negative) *p++ = '-';
  write_digits(p + 1, integer / std::uint64_t(kExactPowers[places]), 1);
  ++p;
  if (places > 0) *p++ = '.';
  write_digits(p + places, integer, places);
  p += places;
  *p++ = 'e';
  *p++ = exponent < 0 ? '-' : '+';
  write_digits(p + exponent_digits, std::uint64_t(e), exponent_digits);
  return std::to_chars_result{p + exponent_digits, std::errc{}};
}

// printf's "%.{places}f" of a >= 0, or nothing where this cannot tell the digits.
Written fixed(char* p, char* last, double a, bool negative, int places) {
  std::uint64_t integer;
  if (!nearest_integer(scaled_by_power_of_ten(a, places), integer)) return std::nullopt;
  const std::uint64_t unit = std::uint64_t(kExactPowers[places]);
  const std::uint64_t whole = integer / unit;
  int whole_digits = 1;
  for (std::uint64_t w = whole; w >= 10; w /= 10) ++whole_digits;
  if (last - p < negative + whole_digits + (places > 0) + places)
    return std::to_chars_result{last, std::errc::value_too_large};
  if (negative) *p++ = '-';
  write_digits(p + whole_digits, whole, whole_digits);
  p += whole_digits;
  if (places > 0) *p++ = '.';
  write_digits(p + places, integer % unit, places);
  return std::to_chars_result{p + places, std::errc{}};
}

}  // namespace

std::to_chars_result to_chars_rounded(char* first, char* last, double v, std::chars_format format, int places) {
  // Subnormals fall to std::to_chars: they are out of the exact powers' reach anyway.
  const int kind = std::fpclassify(v);
  // At most kMaxDigits places: each one's unit, 10^places, is then an integer in 64 bits.
  if ((kind == FP_NORMAL || kind == FP_ZERO) && places >= 0 && places <= kMaxDigits) {
    const bool negative = std::signbit(v);
    Written written;
    if (format == std::chars_format::scientific) written = scientific(first, last, std::abs(v), negative, places);
    if (format == std::chars_format::fixed) written = fixed(first, last, std::abs(v), negative, places);
    if (written) return *written;
  }
  return std::to_chars(first, last, v, format, places);
}

}  // namespace truckopt
