// Tests of design/output/history_stream.cpp: the histories formatted and written while the
// run goes on are the texts timeseries_csv and patches_csv give after it, whatever the
// run's length and however far the side thread falls behind.
#include "output/history_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "curving.hpp"
#include "output/report.hpp"
#include "support/cases.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;

// The baseline (with `overrides`) streamed into dir/run; the result, and whether either
// file was under its name before the run's end was announced.
struct StreamedRun {
  SimulationResult result;
  bool in_place_early = false;
};

StreamedRun streamed(const testing::TempFolder& dir, const std::vector<std::string>& overrides) {
  const CurveEntryCase c = testing::catalog_case("baseline", overrides);
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  StreamedHistories histories(RunDirectory((dir / "run").string(), "test"));
  CurvingRun run =
      run_curving(car, car.centred_equilibrium(ws), c.simulation, [&](const Observation& o) { histories.add(o); });
  StreamedRun out{std::move(run.simulation),
                  fs::exists(dir / "run" / "timeseries.csv") || fs::exists(dir / "run" / "patches.csv")};
  histories.write(out.result);
  histories.written();
  return out;
}

void expect_files_of(const testing::TempFolder& dir, const SimulationResult& r) {
  EXPECT_EQ(testing::read_text(dir / "run" / "timeseries.csv"), timeseries_csv(r));
  EXPECT_EQ(testing::read_text(dir / "run" / "patches.csv"), patches_csv(r));
  EXPECT_FALSE(fs::exists(dir / "run" / "timeseries.csv.part"));
  EXPECT_FALSE(fs::exists(dir / "run" / "patches.csv.part"));
}

TEST(StreamedHistories, AreTheRunsFilesWrittenAsItGoes) {
  // 601 samples, 1.7 MB: appended to the files in pieces of a quarter megabyte.
  const testing::TempFolder dir;
  const StreamedRun run = streamed(dir, {});
  ASSERT_EQ(run.result.status, RunStatus::ok);
  EXPECT_FALSE(run.in_place_early);
  expect_files_of(dir, run.result);
  // Two-point flange contact: more patch rows than wheel rows.
  const std::string patches = testing::read_text(dir / "run" / "patches.csv");
  EXPECT_GT(std::count(patches.begin(), patches.end(), '\n'), static_cast<long>(run.result.samples.size() * 8));
}

TEST(StreamedHistories, AShortRunsToo) {
  // 38 samples (10 ms apart, and the end): not a whole number of the stream's batches.
  const testing::TempFolder dir;
  const StreamedRun run = streamed(dir, {"run.duration=0.365"});
  ASSERT_EQ(run.result.samples.size(), 38u);
  expect_files_of(dir, run.result);
}

// Samples handed over faster than they are formatted: the run's thread waits for room in
// the ring (256 samples), and every sample is written once, in order.
TEST(StreamedHistories, ARingOfSamplesWaitsForTheSideThread) {
  SimulationResult r;
  {
    const testing::TempFolder scratch;
    const Observation base = streamed(scratch, {"run.duration=0.02"}).result.samples.back();
    for (int n = 0; n < 1000; ++n) {
      r.samples.push_back(base);
      r.samples.back().time = 1e-3 * n;
    }
  }
  const testing::TempFolder dir;
  StreamedHistories histories(RunDirectory((dir / "run").string(), "test"));
  for (const Observation& o : r.samples) histories.add(o);
  histories.write(r);
  histories.written();
  expect_files_of(dir, r);
}

// A result whose samples were not the ones handed over is written from its samples.
TEST(StreamedHistories, AnotherResultIsWrittenFromItsSamples) {
  const testing::TempFolder scratch;
  const SimulationResult r = streamed(scratch, {"run.duration=0.05"}).result;
  const testing::TempFolder dir;
  StreamedHistories histories(RunDirectory((dir / "run").string(), "test"));
  histories.add(r.samples.front());
  histories.write(r);
  histories.written();
  expect_files_of(dir, r);
}

// A file the side thread cannot put in place fails written(), naming it, and leaves
// nothing of either history behind.
TEST(StreamedHistories, AFileThatCannotBeWrittenFailsWrittenNamingIt) {
  const testing::TempFolder dir;
  const RunDirectory folder((dir / "run").string(), "test");
  fs::create_directory(dir / "run" / "timeseries.csv");  // a folder where the file goes
  StreamedHistories histories(folder);
  SimulationResult r;
  r.samples.resize(20);
  for (const Observation& o : r.samples) histories.add(o);
  histories.write(r);
  try {
    histories.written();
    FAIL() << "the histories were written over a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("timeseries.csv: cannot put in place"), std::string::npos) << e.what();
  }
  for (const char* name : {"patches.csv", "timeseries.csv.part", "patches.csv.part"})
    EXPECT_FALSE(fs::exists(dir / "run" / name)) << name;
}

TEST(StreamedHistories, ARunThatNeverEndsLeavesNoThreadAndNoFileBehind) {
  const testing::TempFolder dir;
  {
    StreamedHistories histories(RunDirectory((dir / "run").string(), "test"));
    Observation o;
    for (int n = 0; n < 40; ++n) histories.add(o);
  }  // the destructor stops and joins the side thread: a hang or a crash fails the test
  for (const char* name : {"timeseries.csv", "patches.csv", "timeseries.csv.part", "patches.csv.part"})
    EXPECT_FALSE(fs::exists(dir / "run" / name)) << name;
}

}  // namespace
}  // namespace truckopt
