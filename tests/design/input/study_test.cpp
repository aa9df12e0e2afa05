// Tests of design/input/study.cpp: design variables (and calibration parameters, read the
// same way) have their bounds checked against the parameter's physical domain.
#include "input/study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "input/catalog.hpp"
#include "support/cases.hpp"
#include "support/files.hpp"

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

// The ConfigError message of reading the optimisation study `yaml` ("" if it reads).
std::string study_refusal(const std::string& yaml) {
  const testing::TempFolder dir;
  const std::string path = (dir / "study.yaml").string();
  std::ofstream(path) << yaml;
  try {
    read_study(path, {}, StudyKind::optimize);
  } catch (const ConfigError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "";
}

const std::string kDesign =
    "design:\n  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: \"1e5 lbf/ft\", upper: \"1e7 lbf/ft\"}\n";

// A scenario of weight 0 was run and then ignored; a negative one rewarded wear.
TEST(StudyScenario, AZeroOrNegativeWeightIsRefused) {
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - {name: a, weight: 0}\n" + kDesign),
            ":3:23: key 'scenarios[0].weight': must be positive, got '0'");
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - {name: a, weight: -2}\n" + kDesign),
            ":3:23: key 'scenarios[0].weight': must be positive, got '-2'");
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - {name: a, weight: 2}\n" + kDesign), "");
}

// Two scenarios or design variables of one name shared their rows in the results.
TEST(StudyScenario, DuplicateScenarioOrDesignNamesAreRefused) {
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - {name: a}\n  - {name: a, set: {run.speed: 40 ft/s}}\n" +
                          kDesign),
            ":4:12: key 'scenarios[1].name': scenario 'a' is given twice (each must be unique: they name results), "
            "got 'a'");
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - {name: a}\n" + kDesign +
                          "  - {name: k_S, path: vehicle.interaxle.bending_stiffness, lower: 0, upper: 1e7}\n"),
            ":6:12: key 'design[1].name': design variable 'k_S' is given twice (each must be unique: they name "
            "results), got 'k_S'");
}

// A scenario's set error points at the study's set entry, not at the base case.
TEST(StudyScenario, ASetErrorPointsAtTheStudysLine) {
  EXPECT_EQ(study_refusal("base: radial\nscenarios:\n  - name: a\n    set:\n      run.speed: fast\n" + kDesign),
            ":5:18: key 'scenarios[0].set.run.speed': expected a number, got 'fast' (expected a speed (m/s, ft/s, "
            "mph, kph))");
}

// A percentile aggregate names its percent (no default: 50 and 95 answer different
// questions), from 0 to 100.
TEST(StudyObjective, APercentileAggregateNeedsItsPercent) {
  const std::string head = "base: radial\nscenarios:\n  - {name: a}\n  - {name: b, set: {run.speed: 40 ft/s}}\n" + kDesign;
  EXPECT_EQ(study_refusal(head + "objective: {aggregate: percentile, percentile: 90}\n"), "");
  EXPECT_EQ(study_refusal(head + "objective: {aggregate: percentile}\n"),
            ":7:12: key 'objective.percentile': missing");
  EXPECT_EQ(study_refusal(head + "objective: {aggregate: percentile, percentile: 150}\n"),
            ":7:48: key 'objective.percentile': must be from 0 to 100, got '150'");
  EXPECT_EQ(study_refusal(head + "objective: {aggregate: median}\n"),
            ":7:24: key 'objective.aggregate': expected weighted_sum, mean, worst_case, percentile or ks, got 'median'");
}

// The plausible ranges are generous: every committed study and every case under results/
// (resolved configurations, sweep points, designs found) still reads.
TEST(CommittedInputs, EveryStudyAndCaseUnderResultsStillReads) {
  EXPECT_NO_THROW(read_study("results/radial-truck/study.yaml", {}, StudyKind::optimize));
  EXPECT_NO_THROW(read_study("results/pareto/study.yaml", {}, StudyKind::pareto));
  EXPECT_NO_THROW(read_study("tests/data/pareto_small.yaml", {}, StudyKind::pareto));
  ContactTableCache tables;
  int cases = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator("results")) {
    if (e.path().extension() != ".yaml") continue;
    const YAML::Node doc = load_yaml_file(e.path().string());
    if (!doc.IsMap() || !doc["vehicle"]) continue;  // a study, not a case
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(read_case(doc, e.path().string(), &tables));
    ++cases;
  }
  EXPECT_GT(cases, 40);
}

}  // namespace
}  // namespace truckopt
