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

}  // namespace
}  // namespace truckopt
