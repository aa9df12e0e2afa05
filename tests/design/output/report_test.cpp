// The files of a simulate run (design/output/report.cpp): patches.csv, one row per sample,
// wheelset, wheel and loaded contact patch, against the observations it is written from.
#include "output/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "support/cases.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

SimulationResult baseline_run(const std::vector<std::string>& overrides = {}) {
  const CurveEntryCase c = testing::catalog_case("baseline", overrides);
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  SimulationResult r = run_curving(car, car.centred_equilibrium(ws), c.simulation).simulation;
  EXPECT_EQ(r.status, RunStatus::ok) << r.message;
  return r;
}

struct PatchRow {
  std::string time, wheel;
  int wheelset, patch;
  double normal;
};

std::vector<PatchRow> read_patch_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("time_s,wheelset,wheel,patch,normal_N,contact_angle_rad,", 0), 0u) << line;
  std::vector<PatchRow> rows;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    PatchRow r;
    std::string cell;
    std::getline(f, r.time, ',');
    std::getline(f, cell, ',');
    r.wheelset = std::stoi(cell);
    std::getline(f, r.wheel, ',');
    std::getline(f, cell, ',');
    r.patch = std::stoi(cell);
    std::getline(f, cell, ',');
    r.normal = std::stod(cell);
    rows.push_back(r);
  }
  return rows;
}

TEST(PatchesCsv, TheElasticBaselineHasTwoPointFlangeContactAndThePatchesSumToEachWheelsLoad) {
  const SimulationResult r = baseline_run();
  // In memory: the observation's patches carry the wheel's normal force.
  for (const Observation& o : r.samples)
    for (const WheelsetObservation& w : o.wheelset)
      for (const WheelObservation* wheel : {&w.left, &w.right}) {
        double sum = 0.0;
        for (int k = 0; k < wheel->patch_count; ++k) sum += wheel->patches[k].normal;
        ASSERT_NEAR(sum, wheel->normal_force, 1e-9 * wheel->normal_force) << "t = " << o.time;
      }
  // In the file: rows of loaded patches only, in sample order, summing to the same loads.
  const std::vector<PatchRow> rows = read_patch_rows(patches_csv(r));
  std::size_t at = 0;
  int two_point_samples = 0;
  for (const Observation& o : r.samples) {
    const std::string time = fmt::format("{:.6f}", o.time);
    for (int i = 0; i < kWheelsetCount; ++i)
      for (const char* name : {"left", "right"}) {
        const WheelObservation& w = std::string(name) == "left" ? o.wheelset[i].left : o.wheelset[i].right;
        double sum = 0.0;
        int patches = 0;
        for (; at < rows.size() && rows[at].time == time && rows[at].wheelset == i + 1 && rows[at].wheel == name; ++at) {
          EXPECT_GT(rows[at].normal, 0.0) << time;
          sum += rows[at].normal;
          ++patches;
        }
        EXPECT_NEAR(sum, w.normal_force, 1e-9 * w.normal_force) << time << " wheelset " << i + 1 << " " << name;
        if (i == 0 && std::string(name) == "left" && patches >= 2) ++two_point_samples;
      }
  }
  EXPECT_EQ(at, rows.size()) << "rows not matched to a sample, wheelset and wheel";
  // The lead wheelset's left (outer) wheel touches on tread and flange at once while it
  // flanges in the 2.5 deg curve.
  EXPECT_GT(two_point_samples, 0);
}

TEST(PatchesCsv, TheRigidTableGivesOnePatchPerWheel) {
  const SimulationResult r = baseline_run({"contact.model=rigid-table"});
  ASSERT_FALSE(r.samples.empty());
  for (const Observation& o : r.samples)
    for (const WheelsetObservation& w : o.wheelset)
      for (const WheelObservation* wheel : {&w.left, &w.right}) {
        ASSERT_EQ(wheel->patch_count, 1) << "t = " << o.time;
        EXPECT_EQ(wheel->patches[0].normal, wheel->normal_force);
        EXPECT_EQ(wheel->patches[0].approach, 0.0);
      }
  const std::vector<PatchRow> rows = read_patch_rows(patches_csv(r));
  EXPECT_EQ(rows.size(), r.samples.size() * 2 * kWheelsetCount);
}

// One CSV line's fields.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

// The figures draw from datablocks of their own channels in plots.gp, which hold
// timeseries.csv's very digits (the figures' look is unchanged) and redraw without it.
TEST(Figures, EachIsDrawnFromADatablockOfTimeseriesDigits) {
  const CurveEntryCase c = testing::catalog_case("baseline");
  const SimulationResult r = baseline_run();
  const testing::TempFolder folder;
  const RunDirectory dir((folder / "run").string(), "simulate");
  ASSERT_TRUE(write_figures(dir, c, r));  // gnuplot is a dependency; no timeseries.csv here
  for (const char* png : {"lateral_excursion.png", "angle_of_attack.png", "flange_force.png", "l_over_v.png",
                          "wear_number.png", "track_response.png"})
    EXPECT_GT(std::filesystem::file_size(folder / "run" / png), 1000u) << png;

  std::ifstream script(folder / "run" / "plots.gp");
  std::string line;
  while (std::getline(script, line) && line != "$flange_force << EOD") {
  }
  ASSERT_EQ(line, "$flange_force << EOD");
  std::istringstream csv(timeseries_csv(r));
  std::getline(csv, line);
  const std::vector<std::string> header = fields(line);
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::size_t rows = 0;
  for (std::string block_line; std::getline(script, block_line) && block_line != "EOD"; ++rows) {
    ASSERT_TRUE(std::getline(csv, line));
    const std::vector<std::string> block = fields(block_line), row = fields(line);
    ASSERT_EQ(block.size(), 1u + 2 * kWheelsetCount) << block_line;
    EXPECT_EQ(block[0], row[column("distance_m")]);
    for (int k = 1; k <= kWheelsetCount; ++k) {  // in the order the curves first ask for them
      EXPECT_EQ(block[2 * k - 1], row[column(fmt::format("ws{}_flange_force_left_N", k))]);
      EXPECT_EQ(block[2 * k], row[column(fmt::format("ws{}_flange_force_right_N", k))]);
    }
  }
  EXPECT_EQ(rows, r.samples.size());
}

}  // namespace
}  // namespace truckopt
