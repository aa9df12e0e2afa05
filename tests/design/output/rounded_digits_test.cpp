#include "output/rounded_digits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace truckopt {
namespace {

std::string exact(double v, std::chars_format format, int places) {
  char buffer[400];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v, format, places);
  return std::string(buffer, r.ptr);
}

std::string rounded(double v, std::chars_format format, int places) {
  char buffer[400];
  const std::to_chars_result r = to_chars_rounded(buffer, buffer + sizeof buffer, v, format, places);
  return std::string(buffer, r.ptr);
}

// Every form the histories use and those around them, against std::to_chars's exact digits.
void expect_as_exact(double v) {
  for (int places = 0; places <= 24; ++places) {
    ASSERT_EQ(rounded(v, std::chars_format::scientific, places), exact(v, std::chars_format::scientific, places))
        << "scientific, " << places << " places";
    ASSERT_EQ(rounded(v, std::chars_format::fixed, places), exact(v, std::chars_format::fixed, places))
        << "fixed, " << places << " places";
  }
}

TEST(RoundedDigits, AreTheExactDigitsOfDoublesOfEveryMagnitude) {
  std::mt19937_64 random(20261224);
  for (int n = 0; n < 20000; ++n) {
    // One in ten a subnormal (exponent bits zero), which the shortest digits cannot round.
    const std::uint64_t bits = n % 10 == 0 ? random() & 0x800fffffffffffffULL : random();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) expect_as_exact(v);
  }
}

TEST(RoundedDigits, AreTheExactDigitsOfTheHistoriesRangeOfValues) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 8);
  for (int n = 0; n < 20000; ++n) expect_as_exact(mantissa(random) * std::pow(10.0, exponent(random)));
  for (int step = 0; step <= 20000; ++step) expect_as_exact(step * 0.001);  // the output grid's times
}

// Where the shortest digits alone cannot tell: decimals one half a unit from a rounding,
// the doubles nearest them and their neighbours, and exact ties (1.25, 0.125).
TEST(RoundedDigits, AreTheExactDigitsBesideEveryRoundingMidpoint) {
  std::mt19937_64 random(11);
  for (int digits = 1; digits <= 16; ++digits) {
    std::uniform_int_distribution<std::int64_t> leading(std::int64_t(std::pow(10.0, digits - 1)),
                                                        std::int64_t(std::pow(10.0, digits)) - 1);
    for (int n = 0; n < 300; ++n) {
      const std::string midpoint = std::to_string(leading(random)) + "5e" + std::to_string(int(random() % 40) - 20);
      const double v = std::stod(midpoint);
      for (double w : {v, std::nextafter(v, 0.0), std::nextafter(v, 1e300), -v}) expect_as_exact(w);
    }
  }
  for (double tie : {0.5, 1.5, 2.5, 1.25, 0.125, 0.375, 1e23, 5e-324, 9.5, 99.5, 0.0625}) expect_as_exact(tie);
}

TEST(RoundedDigits, AreTheExactDigitsOfZerosLimitsAndTheNonFinite) {
  for (double v : {0.0, -0.0, 1.0, -1.0, 9.9999999999999995, 0.99999995, 999999.5, 1e-7, 5e-7, 4.9999999e-7,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    expect_as_exact(v);
}

TEST(RoundedDigits, RefuseABufferTooSmallAsToCharsDoes) {
  char buffer[16];
  for (double v : {-1.2345678e-100, 123.456, 9.9999999, -0.0, -4.75e-3, 6.02e23, 99999.99999999})
    for (int size = 0; size <= 16; ++size)
      for (std::chars_format format : {std::chars_format::scientific, std::chars_format::fixed}) {
        const std::to_chars_result expected = std::to_chars(buffer, buffer + size, v, format, 6);
        const std::to_chars_result got = to_chars_rounded(buffer, buffer + size, v, format, 6);
        EXPECT_EQ(got.ec, expected.ec) << v << " in " << size << " characters";
        EXPECT_EQ(got.ptr - buffer, expected.ptr - buffer) << v << " in " << size << " characters";
      }
}

}  // namespace
}  // namespace truckopt
