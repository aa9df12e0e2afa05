// truckopt evaluate (design/cli/evaluate_command.cpp): an external optimiser's evaluation
// of a design is the study's own, to the last digit, and a bad design file is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "support/cli.hpp"
#include "support/files.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt {
namespace {

const char* kStudy = R"(name: evaluate round trip
base: radial
scenarios:
  - name: 2.5 degree curve
  - name: 5 degree curve at 35 ft/s
    set: {track.degree_of_curve: "5 deg", run.speed: "35 ft/s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_PY, path: vehicle.primary.lateral_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
objective: {metric: wear_work}
critical_speed: {target: "35 m/s"}
solver: {algorithm: bobyqa, max_evaluations: 8}
threads: 2
)";

TEST(EvaluateCommand, ItsAnswerForADesignIsTheOptimisersRecordOfIt) {
  const testing::TempFolder dir;
  std::ofstream(dir / "study.yaml") << kStudy;
  const std::string study = (dir / "study.yaml").string();
  ASSERT_EQ(testing::run_cli("optimize " + study + " --no-figures --out " + (dir / "opt").string(), dir).exit_code, 0);
  const nlohmann::json best = testing::read_json(dir / "opt" / "summary.json");
  std::ofstream(dir / "params.json") << best["best_design"].dump();  // 17 digits: the values exactly
  const testing::CliResult r = testing::run_cli(
      "evaluate " + study + " --params " + (dir / "params.json").string() + " --out " + (dir / "answer.json").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = testing::read_json(dir / "answer.json");
  EXPECT_EQ(a["fitness"][0].get<double>(), best["best_objective"].get<double>());
  ASSERT_EQ(a["scenarios"].size(), best["best_scenarios"].size());
  for (std::size_t i = 0; i < a["scenarios"].size(); ++i) {
    EXPECT_EQ(a["scenarios"][i]["peak_flange_force_N"], best["best_scenarios"][i]["peak_flange_force_N"]);
    EXPECT_EQ(a["scenarios"][i]["total_wear_work_J"], best["best_scenarios"][i]["total_wear_work_J"]);
  }
  EXPECT_EQ(a["critical_speed"]["speed_m_s"], best["best_critical_speed"]["speed_m_s"]);
  EXPECT_EQ(a["critical_speed_margin"], best["best_margins"]["critical_speed"]["g"]);
}

TEST(EvaluateCommand, AVariableByUnitIsReadAndAnUnknownOrOutOfBoundsOneRefused) {
  const testing::TempFolder dir;
  std::ofstream(dir / "study.yaml") << kStudy;
  const std::string study = (dir / "study.yaml").string();
  const auto run = [&](const std::string& params) {
    std::ofstream(dir / "p.json") << params;
    return testing::run_cli("evaluate " + study + " --params " + (dir / "p.json").string() + " --out " +
                                (dir / "a.json").string(), dir);
  };
  EXPECT_EQ(run(R"({"k_S": "2e6 lbf/ft"})").exit_code, 0);
  EXPECT_NEAR(testing::read_json(dir / "a.json")["design"]["k_S"].get<double>(), 2e6 * 4.4482216152605 / 0.3048, 1e-3);
  const testing::CliResult typo = run(R"({"k_SS": 1e6})");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("key 'k_SS': not a design variable of the study (did you mean 'k_S'?)"), std::string::npos) << typo.err;
  const testing::CliResult outside = run(R"({"k_PY": "1e9 lbf/ft"})");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.err.find("outside the study's bounds"), std::string::npos) << outside.err;
}

}  // namespace
}  // namespace truckopt
#endif
