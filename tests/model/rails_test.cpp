// The rail models and the damped rail's equation (model/rails.cpp); the quasi-static solve
// is checked on the whole car in freight_car_test.cpp (FreightCarRails).
#include "rails.hpp"

#include <gtest/gtest.h>

namespace truckopt {
namespace {

TEST(RailModel, FollowsFromTheRailStiffnessAndDamping) {
  VehicleParams p;
  p.rail_lateral_stiffness = 0.0;
  p.rail_lateral_damping = 0.0;
  EXPECT_EQ(rail_model(p), RailModel::rigid);
  p.rail_lateral_stiffness = 2e7;
  EXPECT_EQ(rail_model(p), RailModel::quasi_static);
  p.rail_lateral_damping = 2e5;
  EXPECT_EQ(rail_model(p), RailModel::damped);
}

TEST(DampedRailRate, VanishesWhereTheRailBalancesTheWheelAndRelaxesWithItsTimeConstant) {
  VehicleParams p;
  p.rail_lateral_stiffness = 2e7;  // N/m
  p.rail_lateral_damping = 2e5;    // N s/m: a 10 ms time constant
  const double force = -4e4;       // N on the wheel (outward push: the rail goes +)
  const double balance = -force / p.rail_lateral_stiffness;  // 2 mm
  EXPECT_DOUBLE_EQ(damped_rail_rate(p, balance, force), 0.0);
  // 1 mm short of the balance the rail moves toward it at 1 mm / 10 ms.
  EXPECT_NEAR(damped_rail_rate(p, balance - 1e-3, force), 0.1, 1e-12);
}

}  // namespace
}  // namespace truckopt
