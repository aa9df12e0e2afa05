// truckopt study (design/cli/sweep_command.cpp): a grid run end to end against simulate, the
// list form, and bad studies refused with file, line and key and no folder left behind.
#include "support/files.hpp"
#include "cli/sweep_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/simulate_command.hpp"

namespace truckopt {
namespace {

using testing::read_json;
using testing::read_text;

namespace fs = std::filesystem;

fs::path write_study(const testing::TempFolder& dir, const std::string& name, const std::string& yaml) {
  const fs::path p = dir / name;
  std::ofstream(p) << yaml;
  return p;
}

const char* kGrid = R"(name: small grid
base: baseline
set:
  run.duration: "2 s"
  run.output_interval: "10 ms"
grid:
  track.spiral_length: ["50 ft", "150 ft"]
  run.speed: ["40 ft/s", "50 ft/s"]
keep: [ws1_lateral]
plots:
  - {x: track.spiral_length, y: [ws1_peak_lateral_m]}
  - {history: ws1_lateral}
threads: 2
)";

TEST(SweepCommand, GridRunsEveryCombinationAsSimulateWould) {
  const testing::TempFolder dir;
  const fs::path out = dir / "grid";
  StudyArgs a;
  a.study = write_study(dir, "grid.yaml", kGrid).string();
  a.out = out.string();
  a.no_figures = true;
  ASSERT_EQ(run_sweep(a), 0);
  const std::string points = read_text(out / "points.csv");
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 1 + 4);
  EXPECT_EQ(points.find("point,track.spiral_length,track.spiral_length (number),run.speed,"), 0u);
  const nlohmann::json s = read_json(out / "summary.json");
  ASSERT_EQ(s["points"].size(), 4u);
  // The last key varies fastest: point 4 is 150 ft at 50 ft/s.
  EXPECT_EQ(s["points"][3]["settings"]["track.spiral_length"], "150 ft");
  EXPECT_EQ(s["points"][3]["settings"]["run.speed"], "50 ft/s");
  // The same point through `truckopt simulate` gives the same wear work.
  SimulateArgs sim;
  sim.overrides = {"run.duration=2 s", "run.output_interval=10 ms", "track.spiral_length=150 ft",
                   "run.speed=50 ft/s"};
  sim.out = (out.parent_path() / "simulate").string();
  sim.no_figures = true;
  ASSERT_EQ(run_simulate(sim), 0);
  const double wear = read_json(fs::path(sim.out) / "summary.json")["total_wear_work_J"].get<double>();
  EXPECT_DOUBLE_EQ(s["points"][3]["metrics"]["total_wear_work_J"].get<double>(), wear);
  // Time histories: time and one column per point, to the end of the runs.
  const std::string h = read_text(out / "history-ws1_lateral.csv");
  EXPECT_EQ(std::count(h.begin(), h.begin() + static_cast<long>(h.find('\n')), ','), 4);
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), 1 + 201);
  EXPECT_TRUE(fs::exists(out / "point-4.yaml"));
}

// A swept key the base case omits, in both units of a superelevation.
TEST(SweepCommand, SweepsASuperelevationTheBaseCaseOmits) {
  const testing::TempFolder dir;
  StudyArgs a;
  a.study = write_study(dir, "cant.yaml", R"(name: cant
base: baseline
set: {run.duration: "0.5 s"}
grid:
  track.superelevation: ["3 in", "2 deg"]
)").string();
  a.out = (dir / "cant").string();
  a.no_figures = true;
  ASSERT_EQ(run_sweep(a), 0);
  EXPECT_NE(read_text(dir / "cant" / "point-1.yaml").find("superelevation: 0.0500208568"), std::string::npos);
  EXPECT_NE(read_text(dir / "cant" / "point-2.yaml").find("superelevation: 0.0349065850"), std::string::npos);
}

TEST(SweepCommand, ListZipsItsValues) {
  const testing::TempFolder dir;
  const fs::path out = dir / "list";
  StudyArgs a;
  a.study = write_study(dir, "list.yaml", R"(name: two cases
set: {run.duration: "1 s", run.output_interval: "10 ms"}
list:
  base: [baseline, radial]
  run.speed: ["40 ft/s", "45 ft/s"]
)").string();
  a.out = out.string();
  a.no_figures = true;
  ASSERT_EQ(run_sweep(a), 0);
  const nlohmann::json s = read_json(out / "summary.json");
  ASSERT_EQ(s["points"].size(), 2u);
  EXPECT_EQ(s["points"][1]["label"], "base=radial; speed=45 ft/s");
}

struct BadStudy {
  const char* name;  // the test's name: what is wrong
  const char* yaml;
  const char* message;  // expected in the error
};

class SweepCommandRefuses : public ::testing::TestWithParam<BadStudy> {};

TEST_P(SweepCommandRefuses, WithFileLineAndKey) {
  const testing::TempFolder dir;
  const fs::path out = dir / "bad";
  StudyArgs a;
  a.study = write_study(dir, "bad.yaml", GetParam().yaml).string();
  a.out = out.string();
  a.no_figures = true;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run_sweep(a), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find(GetParam().message), std::string::npos) << err;
  EXPECT_NE(err.find("bad.yaml"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Studies, SweepCommandRefuses,
    ::testing::Values(
        BadStudy{"unknown_top_level_key", "name: x\nlist: {run.speed: [\"40 ft/s\"]}\nthread: 2\n", "key 'thread': unknown key"},
        BadStudy{"list_of_unequal_lengths", "name: x\nlist: {run.speed: [\"40 ft/s\", \"45 ft/s\"], track.spiral_length: [\"0 ft\"]}\n",
                 "expected 2 values"},
        BadStudy{"unknown_metric", "name: x\ngrid: {run.speed: [\"40 ft/s\"]}\nplots: [{x: run.speed, y: [wear]}]\n",
                 "unknown metric"},
        BadStudy{"unknown_channel", "name: x\ngrid: {run.speed: [\"40 ft/s\"]}\nkeep: [ws9_lateral]\n", "unknown channel"},
        BadStudy{"swept_value_not_a_number", "name: x\ngrid: {run.speed: [\"fast ft/s\"]}\n", "speed=fast ft/s"},
        BadStudy{"unknown_swept_key", "name: x\ngrid: {run.sped: [\"40 ft/s\"]}\n", "unknown key"},
        BadStudy{"range_count_below_two", "name: x\ngrid: {track.spiral_length: {from: 0, to: 300, count: 1, unit: ft}}\n",
                 "expected a whole number from 2 to 1000"},
        BadStudy{"no_sweep", "name: x\n", "expected one of 'grid' or 'list'"}),
    [](const ::testing::TestParamInfo<BadStudy>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace truckopt
