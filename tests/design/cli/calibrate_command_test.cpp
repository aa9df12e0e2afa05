// truckopt synth and calibrate (design/cli/synth_command.cpp, design/cli/calibrate_command.cpp)
// end to end on a short run: the files, calibrated.yaml carrying the fitted value, and a
// bad trace refused with exit code 2.
#include "cli/calibrate_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "input/case_reader.hpp"
#include "input/case_schema.hpp"
#include "cli/synth_command.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;

const char* kStudy = R"(name: short calibration
base: coulomb
parameters:
  - {name: T_CP0, path: vehicle.secondary.centreplate_breakout, lower: "150 lbf*ft", upper: "2400 lbf*ft", start: "909 lbf*ft"}
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "2 s"}
    trace: synth/traces.csv
fit: {loss: cauchy, loss_scale: 3, max_iterations: 4}
)";

TEST(CalibrateCommand, SynthThenCalibrateWritesTheFitAndTheCalibratedCase) {
  const testing::TempFolder dir;
  SynthArgs s;
  s.file = "design/catalog/coulomb.yaml";
  s.overrides = {"run.integrator=rk4", "run.duration=2 s"};
  s.channels = {"truck1_yaw", "ws1_aoa"};
  s.out = (dir / "synth").string();
  ASSERT_EQ(run_synth(s), 0);
  std::ofstream(dir / "study.yaml") << kStudy;

  CalibrateArgs a;
  a.study = (dir / "study.yaml").string();
  a.out = (dir / "run").string();
  a.no_figures = true;
  ASSERT_EQ(run_calibrate(a), 0);
  std::ifstream in(dir / "run" / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["parameters"].size(), 1u);
  const double fitted = j["parameters"][0]["fitted"].get<double>();
  EXPECT_LE(j["final_cost"].get<double>(), j["initial_cost"].get<double>());
  EXPECT_TRUE(fs::exists(dir / "run" / "ceres_report.txt"));
  EXPECT_TRUE(fs::exists(dir / "run" / "fit-1.csv"));
  // calibrated.yaml is a case with the fitted value in it.
  const CurveEntryCase c = read_case(load_yaml_file((dir / "run" / "calibrated.yaml").string()), "calibrated.yaml");
  VehicleParams car = c.vehicle;
  EXPECT_NEAR(vehicle_parameter("vehicle.secondary.centreplate_breakout").get(car), fitted, 1e-9 * fitted);

  // A trace with an unknown channel: exit code 2.
  std::ofstream(dir / "synth" / "traces.csv") << "time [s],ws1_angle [rad]\n0,0\n";
  a.out = (dir / "bad").string();
  EXPECT_EQ(run_calibrate(a), 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));

  SynthArgs unknown = s;
  unknown.channels = {"ws9_aoa"};
  EXPECT_EQ(run_synth(unknown), 2);
}

TEST(SynthCommand, AFractionalOrOverflowingSeedIsRefusedInOneLineBeforeAnyFolder) {
  const testing::TempFolder dir;
  SynthArgs s;
  s.channels = {"ws1_aoa"};
  s.out = (dir / "synth").string();
  for (const char* seed : {"2.5", "-1", "99999999999999999999"}) {
    s.seed = seed;
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(run_synth(s), 2) << seed;
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              std::string("truckopt: --seed '") + seed + "': expected a whole number from 0 to 4294967295\n");
    EXPECT_FALSE(fs::exists(dir / "synth"));
  }
}

TEST(CalibrateCommand, AFractionalIterationBudgetIsRefusedNamingTheKey) {
  const testing::TempFolder dir;
  std::string study = kStudy;
  study.replace(study.find("max_iterations: 4"), 17, "max_iterations: 2.5");
  std::ofstream(dir / "study.yaml") << study;
  fs::create_directories(dir / "synth");
  {
    std::ofstream t(dir / "synth" / "traces.csv");
    t << "time [s],ws1_aoa [rad]\n";
    for (int i = 0; i < 100; ++i) t << 0.01 * i << "," << 0.001 * (i % 7) << "\n";
  }
  CalibrateArgs a;
  a.study = (dir / "study.yaml").string();
  a.out = (dir / "run").string();
  a.no_figures = true;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate(a), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("key 'fit.max_iterations': expected a whole number from 1 to 100000, got '2.5'"),
            std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

// A trace longer than its scenario's run was compared with the run's last sample, silently.
TEST(CalibrateCommand, ATraceBeyondTheRunIsRefusedNamingItsTimesAndTheDuration) {
  const testing::TempFolder dir;
  StudyArgs a;
  a.study = "tests/data/bad/calibrate-trace-beyond-run.yaml";
  a.out = (dir / "out").string();
  a.no_figures = true;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_calibrate(a), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("times up to 2 s, beyond the run's duration of 1 s (run.duration)"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace truckopt
