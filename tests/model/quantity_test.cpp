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

}  // namespace
}  // namespace truckopt
