// Quantities with units at the input boundary (design/input/units.cpp).
#include "input/units.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace truckopt {
namespace {

TEST(ParseQuantity, PlainNumbersAreSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("12.5", dim::length), 12.5);
  EXPECT_DOUBLE_EQ(parse_quantity("1e-6", dim::none), 1e-6);
}

TEST(ParseQuantity, ConvertsTheThesisUnits) {
  // 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N exactly; 1 slug = 1 lbf s^2/ft.
  EXPECT_NEAR(parse_quantity("2.46 ft", dim::length), 0.749808, 1e-12);
  EXPECT_NEAR(parse_quantity("76.6 slug", dim::mass), 76.6 * 4.4482216152605 / 0.3048, 1e-9);
  EXPECT_NEAR(parse_quantity("38e6 lbf/ft", dim::stiffness), 38e6 * 4.4482216152605 / 0.3048, 1e-3);
  EXPECT_NEAR(parse_quantity("448.5 slug*ft^2", dim::inertia),
              448.5 * 4.4482216152605 / 0.3048 * 0.3048 * 0.3048, 1e-9);
  // The thesis writes products with dashes: ft-lb-sec/rad.
  EXPECT_NEAR(parse_quantity("9318 ft-lb-sec/rad", dim::rotational_damping),
              9318 * 0.3048 * 4.4482216152605, 1e-6);
  EXPECT_NEAR(parse_quantity("77.7 ft2-lb", dim::moment_length),
              77.7 * 0.3048 * 0.3048 * 4.4482216152605, 1e-9);
  EXPECT_NEAR(parse_quantity("2.5 deg", dim::none), 2.5 * 3.14159265358979323846 / 180, 1e-15);
  EXPECT_NEAR(parse_quantity("50 ft/s", dim::speed), 15.24, 1e-12);
}

TEST(ParseQuantity, RejectsAUnitOfTheWrongKind) {
  EXPECT_THROW(parse_quantity("76.6 ft", dim::mass), std::invalid_argument);
  EXPECT_THROW(parse_quantity("5 lbf", dim::stiffness), std::invalid_argument);
  try {
    parse_quantity("3 s", dim::length);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("length"), std::string::npos) << e.what();
  }
}

TEST(ParseQuantity, RejectsUnknownUnitsAndNonNumbers) {
  EXPECT_THROW(parse_quantity("3 furlongs", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_quantity("heavy", dim::mass), std::invalid_argument);
  EXPECT_THROW(parse_quantity("nan", dim::mass), std::invalid_argument);
  EXPECT_THROW(parse_quantity("1 ft^x", dim::length), std::invalid_argument);
}

// A power beyond those of mechanics is refused, not multiplied into the dimension's
// integer exponents (which overflowed for the fuzzer's 4554249058164262685).
TEST(ParseQuantity, RejectsPowersBeyondNine) {
  EXPECT_DOUBLE_EQ(parse_quantity("1 m^9/m^8", dim::length), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity("3 ft^2/ft", dim::length), 3.0 * 0.3048);
  for (const char* text : {"1 Pa^10", "1 Pa^4554249058164262685", "1 s^99999999999999999999"}) {
    try {
      parse_quantity(text, dim::pressure);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("a whole power up to 9"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace truckopt
