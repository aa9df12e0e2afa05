// truckopt sensitivity (design/cli/sensitivity_command.cpp): a Morris screening of a small
// study writes its indices for every metric, and a resumed run computes nothing again.
#include <gtest/gtest.h>

#include <fstream>

#include "support/cli.hpp"
#include "support/files.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

TEST(SensitivityCommand, MorrisOfTwoVariablesOverTwoCurvesAndItsResume) {
  const testing::TempFolder dir;
  std::ofstream(dir / "study.yaml") << R"(name: sensitivity test
base: radial
scenarios:
  - name: 2.5 degree curve
  - name: 5 degree curve
    set: {track.degree_of_curve: "5 deg"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_PX, path: vehicle.primary.longitudinal_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
objective: {metric: wear_work}
critical_speed: {target: "35 m/s"}
sensitivity: {method: morris, trajectories: 4}
threads: 2
)";
  const std::string study = (dir / "study.yaml").string(), out = (dir / "run").string();
  const testing::CliResult r = testing::run_cli("sensitivity " + study + " --no-figures --out " + out, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = testing::read_json(dir / "run" / "summary.json");
  EXPECT_EQ(s["evaluations"]["designs"], 4 * 3);
  // Wear work and flange force of each curve, and the critical speed: five metrics, each
  // with mu* and sigma for both variables.
  ASSERT_EQ(s["metrics"].size(), 5u);
  EXPECT_EQ(s["metrics"][4]["metric"], "critical speed");
  for (const auto& m : s["metrics"]) {
    ASSERT_EQ(m["indices"].size(), 2u);
    for (const auto& i : m["indices"]) EXPECT_GE(i["mu_star"].get<double>(), 0.0);
  }
  const testing::CliResult again = testing::run_cli("sensitivity " + study + " --no-figures --resume --out " + out, dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(testing::read_json(dir / "run" / "summary.json")["evaluations"]["computed"], 0);
  EXPECT_EQ(testing::read_json(dir / "run" / "summary.json")["metrics"], s["metrics"]);
}

}  // namespace
}  // namespace truckopt
#endif
