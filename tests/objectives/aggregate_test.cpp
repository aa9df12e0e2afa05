// Aggregates over a scenario set (objectives/aggregate.cpp).
#include "aggregate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace truckopt {
namespace {

TEST(Aggregate, WeightedSumAndWorstCase) {
  EXPECT_DOUBLE_EQ(weighted_sum({1.0, 2.0, 4.0}, {0.5, 0.25, 0.25}), 0.5 + 0.5 + 1.0);
  EXPECT_DOUBLE_EQ(worst_case({1.0, 4.0, 2.0}), 4.0);
  EXPECT_THROW(weighted_sum({1.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST(Aggregate, KsMaxBoundsTheMaximumAndTendsToIt) {
  const std::vector<double> g{1.0, 0.9, 0.2, 0.95};
  for (double rho : {5.0, 50.0, 500.0}) {
    const double ks = ks_max(g, rho);
    EXPECT_GE(ks, 1.0);
    EXPECT_LE(ks, 1.0 + std::log(4.0) / rho);
  }
  // Equal values: exactly max + ln(n)/rho.
  EXPECT_NEAR(ks_max({2.0, 2.0}, 10.0), 2.0 + std::log(2.0) / 10.0, 1e-15);
}

TEST(Aggregate, WeightedPercentileTakesTheMiddleOfEachWeight) {
  // Equal weights: Hazen positions 1/6, 1/2, 5/6 for three values.
  const std::vector<double> v{3.0, 1.0, 2.0}, w{1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(weighted_percentile(v, w, 50), 2.0);
  EXPECT_DOUBLE_EQ(weighted_percentile(v, w, 100.0 / 3.0), 1.5);  // halfway from 1/6 to 1/2
  EXPECT_DOUBLE_EQ(weighted_percentile(v, w, 90), 3.0);           // beyond the last middle
  EXPECT_DOUBLE_EQ(weighted_percentile(v, w, 0), 1.0);
  // A weight of three on the largest: its middle at 7/10, the others' at 1/10 and 3/10.
  EXPECT_DOUBLE_EQ(weighted_percentile({1.0, 2.0, 4.0}, {1.0, 1.0, 3.0}, 30), 2.0);
  EXPECT_DOUBLE_EQ(weighted_percentile({1.0, 2.0, 4.0}, {1.0, 1.0, 3.0}, 20), 1.5);
  EXPECT_NEAR(weighted_percentile({1.0, 2.0, 4.0}, {1.0, 1.0, 3.0}, 50), 3.0, 1e-12);
  // A zero weight takes no part; no weight at all, or a percent outside 0..100, is refused.
  EXPECT_DOUBLE_EQ(weighted_percentile({1.0, 100.0}, {1.0, 0.0}, 99), 1.0);
  EXPECT_THROW(weighted_percentile({1.0}, {0.0}, 50), std::invalid_argument);
  EXPECT_THROW(weighted_percentile({1.0}, {1.0}, 101), std::invalid_argument);
}

}  // namespace
}  // namespace truckopt
