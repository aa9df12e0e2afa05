// Design variables and spaces (problems/design_space.cpp), with parameters found by their
// case-file paths (model/vehicle_parameters.cpp).
#include "design_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/parameters.hpp"
#include "support/thesis_cars.hpp"
#include "vehicle_parameters.hpp"

namespace truckopt {
namespace {

DesignVariable shear(double baseline = 1e7) {
  return {"k_S", "vehicle.interaxle.shear_stiffness", 1e5, 1e9, true, baseline,
          &testing::parameter_at("vehicle.interaxle.shear_stiffness")};
}

TEST(DesignVariable, LogScalingSpreadsDecadesEvenly) {
  const DesignVariable v = shear();
  EXPECT_NEAR(v.from_unit(0.5), 1e7, 1e-3);   // geometric mean of 1e5 and 1e9
  EXPECT_NEAR(v.from_unit(0.25), 1e6, 1e-4);
  EXPECT_NEAR(v.to_unit(v.from_unit(0.37)), 0.37, 1e-12);
  EXPECT_DOUBLE_EQ(v.from_unit(1.0000001), 1e9);  // clamped: solvers step out by round-off
}

TEST(DesignSpace, AppliesEachVariableToItsParameter) {
  const testing::ThesisCase c = testing::baseline_case();
  DesignVariable kpx{"k_PX", "vehicle.primary.longitudinal_stiffness", 1e6, 1e9, false, 5e8,
                     &testing::parameter_at("vehicle.primary.longitudinal_stiffness")};
  const DesignSpace space({shear(), kpx});
  const VehicleParams p = space.apply(c.vehicle, {0.5, 1.0});
  EXPECT_NEAR(p.interaxle_shear_stiffness, 1e7, 1e-3);
  EXPECT_DOUBLE_EQ(p.primary_longitudinal.stiffness, 1e9);
  EXPECT_DOUBLE_EQ(p.carbody_mass, c.vehicle.carbody_mass);  // the rest untouched
  const std::vector<double> b = space.baseline_unit();
  EXPECT_NEAR(space.values(b)[1], 5e8, 1e-3);
}

TEST(DesignSpace, RejectsBadVariablesAndPaths) {
  // An unknown path names no parameter (the case schema turns that into a ConfigError:
  // tests/design/input/case_schema_test.cpp).
  EXPECT_EQ(find_vehicle_parameter("vehicle.interaxle.stiffness"), nullptr);
  DesignVariable bad = shear();
  bad.lower = -1;
  EXPECT_THROW(DesignSpace({bad}), std::invalid_argument);  // log scale needs lower > 0
  EXPECT_THROW(DesignSpace({shear(1e10)}), std::invalid_argument);  // baseline out of bounds
}

}  // namespace
}  // namespace truckopt
