// truckopt optimize (design/cli/optimize_command.cpp): a small study end to end, its best.yaml
// reproducing the optimiser's numbers, and --resume reusing the database.
#include "support/files.hpp"
#include "cli/optimize_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/simulate_command.hpp"
#include "output/run_lock.hpp"

namespace truckopt {
namespace {

using testing::read_json;
using testing::read_text;

const char* kStudy = R"(name: test study
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "2 s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e4 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_B, path: vehicle.interaxle.bending_stiffness, lower: "1e4 lbf*ft/rad", upper: "1e7 lbf*ft/rad", scale: log}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
)";

TEST(OptimizeCommand, BestYamlReproducesTheOptimisersNumbersAndResumeReuses) {
  const testing::TempFolder dir;
  const std::string study = (dir / "study.yaml").string();
  std::ofstream(study) << kStudy;
  OptimizeArgs a;
  a.study = study;
  a.out = (dir / "run").string();
  a.no_figures = true;
  ASSERT_EQ(run_optimize(a), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "history.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "before_after.csv"));
  const nlohmann::json s = read_json(dir / "run" / "summary.json");
  EXPECT_LE(s["best_objective"].get<double>(), s["baseline_objective"].get<double>());
  EXPECT_EQ(s["evaluations"]["computed"].get<int>(), 6);

  SimulateArgs sim;
  sim.file = (dir / "run" / "best.yaml").string();
  sim.out = (dir / "best").string();
  sim.no_figures = true;
  ASSERT_EQ(run_simulate(sim), 0);
  const nlohmann::json b = read_json(dir / "best" / "summary.json");
  EXPECT_EQ(b["total_wear_work_J"].get<double>(),
            s["best_scenarios"][0]["total_wear_work_J"].get<double>());
  EXPECT_EQ(b["peak_flange_force_N"].get<double>(),
            s["best_scenarios"][0]["peak_flange_force_N"].get<double>());

  a.resume = true;  // everything is in the database now
  ASSERT_EQ(run_optimize(a), 0);
  const nlohmann::json r = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(r["evaluations"]["computed"].get<int>(), 0);
  EXPECT_EQ(r["best_objective"].get<double>(), s["best_objective"].get<double>());
  EXPECT_EQ(r["best_scenarios"], s["best_scenarios"]);  // from the database's outcomes, no new runs
}

// `text` (kStudy cut to one evaluation) written as dir/study.yaml, run into dir/run.
OptimizeArgs one_evaluation_study(const testing::TempFolder& dir, const std::string& text) {
  std::ofstream(dir / "study.yaml") << text;
  OptimizeArgs a;
  a.study = (dir / "study.yaml").string();
  a.out = (dir / "run").string();
  a.no_figures = true;
  return a;
}

std::string one_evaluation_text() {
  std::string text = kStudy;
  text.replace(text.find("max_evaluations: 6"), 18, "max_evaluations: 1");
  return text;
}

TEST(OptimizeCommand, AResumeOfAChangedStudyIsRefusedInOneLineWithExitTwo) {
  const testing::TempFolder dir;
  std::string text = one_evaluation_text();
  OptimizeArgs a = one_evaluation_study(dir, text);
  ASSERT_EQ(run_optimize(a), 0);
  const std::string db = (dir / "run" / "evaluations.db").string();
  const std::string recorded = read_text(dir / "run" / "summary.json");

  a.resume = true;  // a changed objective, through --set
  a.overrides = {"objective.metric=peak_flange_force"};
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_optimize(a), 2);
  const std::string metric = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(metric, "truckopt: " + db +
                        " was written for another study: its objective differs ('metric: wear_work' then, "
                        "'metric: peak_flange_force' now); run again without --resume to start afresh\n");

  a.overrides.clear();  // a changed bound, in the study file
  text.replace(text.find("lower: \"1e4 lbf/ft\""), 19, "lower: \"2e4 lbf/ft\"");
  std::ofstream(a.study) << text;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_optimize(a), 2);
  const std::string bound = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(bound.find("was written for another study: its design space differs ('k_S "
                       "vehicle.interaxle.shear_stiffness 145939"),
            std::string::npos)
      << bound;
  EXPECT_EQ(std::count(bound.begin(), bound.end(), '\n'), 1) << bound;
  EXPECT_EQ(read_text(dir / "run" / "summary.json"), recorded);  // the run stopped before any result

  a.resume = false;  // starting afresh, as the message says, runs the changed study
  EXPECT_EQ(run_optimize(a), 0);
}

TEST(OptimizeCommand, AFolderInUseByAnotherRunIsRefusedWithExitTwo) {
  const testing::TempFolder dir;
  OptimizeArgs a = one_evaluation_study(dir, one_evaluation_text());
  a.resume = true;
  std::filesystem::create_directories(a.out);
  const RunFolderLock other(a.out);  // as another process's run would hold it
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_optimize(a), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "truckopt: " + a.out + " is in use by another truckopt run (pid " + std::to_string(::getpid()) + ")\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "run" / "evaluations.db"));
}

TEST(OptimizeCommand, AScenarioCanTakeItsContactFromAnotherCase) {
  if (!std::filesystem::exists("../shared/data/profiles/worn_high_mileage.prw"))
    GTEST_SKIP() << "no profiles at ../shared/data/profiles";
  const testing::TempFolder dir;
  std::string text = one_evaluation_text();
  text.replace(text.find("    set: {run.integrator"), 8, "    base: worn\n    set:");
  const OptimizeArgs a = one_evaluation_study(dir, text);
  ASSERT_EQ(run_optimize(a), 0);
  const nlohmann::json s = read_json(dir / "run" / "summary.json");
  EXPECT_EQ(s["best_scenarios"][0]["status"], "ok");
}

TEST(OptimizeCommand, UnknownParameterPathExitsWithCodeTwo) {
  const testing::TempFolder dir;
  const std::string study = (dir / "study.yaml").string();
  std::string text = kStudy;
  text.replace(text.find("vehicle.interaxle.shear_stiffness"), 33, "vehicle.interaxle.shear_stifness");
  std::ofstream(study) << text;
  OptimizeArgs a;
  a.study = study;
  a.out = (dir / "run").string();
  EXPECT_EQ(run_optimize(a), 2);
}

TEST(OptimizeCommand, UnknownStudyKeyIsRejectedWithItsLine) {
  const testing::TempFolder dir;
  const std::string study = (dir / "study.yaml").string();
  std::string text = kStudy;
  text.replace(text.find("solver:"), 7, "solvr:");
  std::ofstream(study) << text;
  OptimizeArgs a;
  a.study = study;
  a.out = (dir / "run").string();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_optimize(a), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("solvr"), '\n'));
  EXPECT_NE(err.find(study + ":" + std::to_string(line) + ":1: key 'solvr': unknown key"), std::string::npos) << err;
}

}  // namespace
}  // namespace truckopt
