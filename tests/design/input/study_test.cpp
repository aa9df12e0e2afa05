// Tests of design/input/study.cpp: design variables (and calibration parameters, read the
// same way) have their bounds checked against the parameter's physical domain.
#include "input/study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "input/catalog.hpp"
#include "support/cases.hpp"

namespace truckopt {
namespace {

// The ConfigError message of reading design variable `yaml` on the baseline car ("" if none).
std::string refusal(const std::string& yaml) {
  const VehicleParams base = testing::catalog_case("baseline").vehicle;
  Section v(parse_yaml(yaml, "study.yaml"), "design[0]", "study.yaml");
  try {
    read_design_variable(v, base, "linear");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyDesignVariable, ABoundOutsideThePhysicalDomainIsRefusedWithFileLineKeyAndValue) {
  EXPECT_EQ(refusal("path: vehicle.carbody.mass\nlower: -1000 kg\nupper: 1e5 kg\n"),
            "study.yaml:2:8: key 'design[0].lower': outside the physical domain of vehicle.carbody.mass "
            "(positive), got '-1000 kg'");
  EXPECT_EQ(refusal("path: vehicle.carbody.mass\nlower: 1000 kg\nupper: 0 kg\n"),
            "study.yaml:3:8: key 'design[0].upper': outside the physical domain of vehicle.carbody.mass "
            "(positive), got '0 kg'");
  EXPECT_EQ(refusal("path: vehicle.interaxle.shear_stiffness\nlower: -1 N/m\nupper: 1e8 N/m\n"),
            "study.yaml:2:8: key 'design[0].lower': outside the physical domain of "
            "vehicle.interaxle.shear_stiffness (non-negative), got '-1 N/m'");
}

TEST(StudyDesignVariable, ABoundOnTheDomainsEdgeIsAccepted) {
  // Zero is a physical shear stiffness (a conventional truck has none).
  EXPECT_EQ(refusal("path: vehicle.interaxle.shear_stiffness\nlower: 0 N/m\nupper: 1e8 N/m\n"), "");
  const VehicleParams base = testing::catalog_case("baseline").vehicle;
  Section v(parse_yaml("path: vehicle.carbody.mass\nlower: 1e4 kg\nupper: 1e5 kg\n", "study.yaml"), "design[0]",
            "study.yaml");
  const DesignVariable dv = read_design_variable(v, base, "linear");
  EXPECT_EQ(dv.parameter, find_vehicle_parameter("vehicle.carbody.mass"));
  EXPECT_EQ(dv.baseline, base.carbody_mass);
}

// A scenario's set may give a key the base case omits, in any unit of its dimension.
TEST(StudyScenario, SetsASuperelevationTheBaseCaseOmitsAsACantHeight) {
  Section sc(parse_yaml("name: canted\nset: {track.superelevation: \"3 in\"}\n", "study.yaml"), "scenarios[0]",
             "study.yaml");
  std::vector<std::string> sets;
  const CurveEntryCase c = read_scenario_case(sc, parse_yaml(catalog_yaml("baseline"), "baseline"), "baseline",
                                              "study.yaml", sets);
  EXPECT_EQ(c.curve.superelevation, std::asin(3 * 0.0254 / 1.524));
  EXPECT_EQ(sets, std::vector<std::string>{"track.superelevation=3 in"});
}

}  // namespace
}  // namespace truckopt
