// Tests of design/output/history_stream.cpp: the histories formatted while the run goes
// on are the texts timeseries_csv and patches_csv give after it, whatever the run's length
// and however far the side thread falls behind.
#include "output/history_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "curving.hpp"
#include "output/report.hpp"
#include "support/cases.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

struct StreamedRun {
  SimulationResult result;
  HistoriesCsv texts;
};

// `room`: the share of the run's samples the stream is made for.
StreamedRun streamed(const std::vector<std::string>& overrides, double room = 1.0) {
  const CurveEntryCase c = testing::catalog_case("baseline", overrides);
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  StreamedHistories histories(static_cast<std::size_t>(room * static_cast<double>(sample_capacity(c.simulation))));
  CurvingRun run =
      run_curving(car, car.centred_equilibrium(ws), c.simulation, [&](const Observation& o) { histories.add(o); });
  StreamedRun out{std::move(run.simulation), {}};
  out.texts = histories.finish(out.result);
  return out;
}

TEST(StreamedHistories, AreTheTextsWrittenAfterTheRun) {
  const StreamedRun run = streamed({});
  ASSERT_EQ(run.result.status, RunStatus::ok);
  EXPECT_EQ(run.texts.timeseries, timeseries_csv(run.result));
  EXPECT_EQ(run.texts.patches, patches_csv(run.result));
  // Two-point flange contact: more patch rows than wheel rows.
  EXPECT_GT(std::count(run.texts.patches.begin(), run.texts.patches.end(), '\n'),
            static_cast<long>(run.result.samples.size() * 8));
}

TEST(StreamedHistories, AShortRunsToo) {
  // 38 samples (10 ms apart, and the end): not a whole number of the stream's batches.
  const StreamedRun run = streamed({"run.duration=0.365"});
  ASSERT_EQ(run.result.samples.size(), 38u);
  EXPECT_EQ(run.texts.timeseries, timeseries_csv(run.result));
  EXPECT_EQ(run.texts.patches, patches_csv(run.result));
}

TEST(StreamedHistories, TextsOutgrowingTheirRoomGrow) {
  const StreamedRun run = streamed({"run.duration=0.5"}, 0.2);
  EXPECT_EQ(run.texts.timeseries, timeseries_csv(run.result));
  EXPECT_EQ(run.texts.patches, patches_csv(run.result));
}

// Samples handed over faster than they are formatted: the run's thread waits for room in
// the ring (128 samples), and every sample is written once, in order.
TEST(StreamedHistories, ARingOfSamplesWaitsForTheSideThread) {
  SimulationResult r;
  const Observation base = streamed({"run.duration=0.02"}).result.samples.back();
  for (int n = 0; n < 1000; ++n) {
    r.samples.push_back(base);
    r.samples.back().time = 1e-3 * n;
  }
  StreamedHistories histories(10);
  for (const Observation& o : r.samples) histories.add(o);
  const HistoriesCsv texts = histories.finish(r);
  EXPECT_EQ(texts.timeseries, timeseries_csv(r));
  EXPECT_EQ(texts.patches, patches_csv(r));
}

// Written to a run folder by the side thread: the same texts, as its two files.
TEST(StreamedHistories, AreWrittenToTheRunsFolderFromTheSideThread) {
  const CurveEntryCase c = testing::catalog_case("baseline", {"run.duration=0.3"});
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  StreamedHistories histories(sample_capacity(c.simulation));
  const CurvingRun run =
      run_curving(car, car.centred_equilibrium(ws), c.simulation, [&](const Observation& o) { histories.add(o); });
  const testing::TempFolder dir;
  {
    const RunDirectory folder((dir / "run").string(), "test");
    histories.write_to(folder, run.simulation);
  }  // the side thread holds a copy of the folder, and with it the folder's lock
  histories.written();
  EXPECT_EQ(testing::read_text(dir / "run" / "timeseries.csv"), timeseries_csv(run.simulation));
  EXPECT_EQ(testing::read_text(dir / "run" / "patches.csv"), patches_csv(run.simulation));
}

// A result whose samples were not the ones handed over is written from the result.
TEST(StreamedHistories, AnotherResultIsWrittenFromItsSamples) {
  const SimulationResult r = streamed({"run.duration=0.05"}).result;
  StreamedHistories histories(10);
  histories.add(r.samples.front());
  const testing::TempFolder dir;
  const RunDirectory folder((dir / "run").string(), "test");
  histories.write_to(folder, r);
  histories.written();
  EXPECT_EQ(testing::read_text(dir / "run" / "timeseries.csv"), timeseries_csv(r));
  EXPECT_EQ(testing::read_text(dir / "run" / "patches.csv"), patches_csv(r));
}

TEST(StreamedHistories, ARunThatNeverFinishesLeavesNoThreadBehind) {
  StreamedHistories histories(10);
  Observation o;
  histories.add(o);
}  // the destructor stops and joins the side thread: a hang or a crash fails the test

}  // namespace
}  // namespace truckopt
