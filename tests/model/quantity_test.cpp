// Tests of model/quantity.cpp: physical domains (what a value may be) and their wording.
#include "quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace truckopt {
namespace {

TEST(Domain, PositiveExcludesZeroAndNonNegativeIncludesIt) {
  EXPECT_TRUE(Domain::positive.contains(1e-300));
  EXPECT_FALSE(Domain::positive.contains(0.0));
  EXPECT_FALSE(Domain::positive.contains(-1.0));
  EXPECT_TRUE(Domain::non_negative.contains(0.0));
  EXPECT_FALSE(Domain::non_negative.contains(-1e-300));
  EXPECT_TRUE(Domain::any.contains(-1e300));
}

TEST(Domain, RangeIsClosedAndNanLiesInNoBoundedDomain) {
  const Domain unit = Domain::range(0.0, 1.0);
  EXPECT_TRUE(unit.contains(0.0));
  EXPECT_TRUE(unit.contains(1.0));
  EXPECT_FALSE(unit.contains(1.0 + 1e-12));
  EXPECT_FALSE(unit.contains(std::nan("")));
  EXPECT_FALSE(Domain::positive.contains(std::nan("")));
  EXPECT_FALSE(Domain::non_negative.contains(std::nan("")));
}

TEST(Domain, DescribesItselfAsTheReadersSay) {
  EXPECT_EQ(Domain::positive.describe(), "positive");
  EXPECT_EQ(Domain::non_negative.describe(), "non-negative");
  EXPECT_EQ(Domain::range(0, 1).describe(), "from 0 to 1");
  EXPECT_EQ(Domain::positive.requirement(), "must be positive");
  EXPECT_EQ(Domain::non_negative.requirement(), "must not be negative");
  EXPECT_EQ(Domain::range(0, 0.5).requirement(), "must be from 0 to 0.5");
  EXPECT_NE(Domain::range(0, 1), Domain::range(0, 2));
  EXPECT_EQ(Domain::positive, Domain::positive);
}

TEST(Domain, APlausibleRangeNarrowsWhatReadersAcceptButNotTheDomain) {
  const Domain mass = Domain::positive.plausible(500, 5000);
  EXPECT_TRUE(mass.contains(1e9));
  EXPECT_FALSE(mass.is_plausible(1e9));
  EXPECT_FALSE(mass.is_plausible(499.0));
  EXPECT_TRUE(mass.is_plausible(5000.0));
  EXPECT_FALSE(mass.is_plausible(std::nan("")));
  EXPECT_EQ(mass.requirement(1e9, dim::mass), "must be from 500 to 5000 kg");
  EXPECT_EQ(mass.requirement(-1.0, dim::mass), "must be positive");  // outside the domain itself
  EXPECT_EQ(Domain::any.plausible(-0.3, 0.3).describe_plausible(dim::none), "from -0.3 to 0.3");
  EXPECT_NE(mass, Domain::positive);
}

TEST(SiUnit, NamesEveryDimensionOfTheModelInNewtons) {
  EXPECT_EQ(si_unit(dim::stiffness), "N/m");
  EXPECT_EQ(si_unit(dim::damping), "N*s/m");
  EXPECT_EQ(si_unit(dim::rotational_damping), "N*m*s");
  EXPECT_EQ(si_unit(dim::moment), "N*m");
  EXPECT_EQ(si_unit(dim::moment_length), "N*m^2");
  EXPECT_EQ(si_unit(dim::inertia), "kg*m^2");
  EXPECT_EQ(si_unit(dim::speed), "m/s");
  EXPECT_EQ(si_unit(dim::angular_rate), "1/s");
  EXPECT_EQ(si_unit(dim::none), "");
}

}  // namespace
}  // namespace truckopt
