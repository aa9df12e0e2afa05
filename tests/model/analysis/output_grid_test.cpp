// The output grid of a run (model/analysis/simulation.cpp): uniform from t = 0, and its last
// sample is the end of the run whatever the interval.
#include "analysis/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/thesis_cars.hpp"

namespace truckopt {
namespace {

SimulationResult run_baseline(double duration, double output_interval) {
  testing::ThesisCase c = testing::baseline_case();
  c.simulation.duration = duration;
  c.simulation.output_interval = output_interval;
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  return simulate(car, car.centred_equilibrium(ws), c.simulation);
}

TEST(OutputGrid, EndsAtTheEndOfTheRunWhenTheIntervalDoesNotDivideIt) {
  const SimulationResult r = run_baseline(2.0, 0.07);  // 28 intervals of 70 ms, then 40 ms
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  ASSERT_EQ(r.samples.size(), 30u);
  EXPECT_NEAR(r.samples[28].time, 1.96, 1e-12);
  EXPECT_DOUBLE_EQ(r.samples.back().time, 2.0);
  EXPECT_EQ(r.samples.back().wheelset[0].lateral, r.samples.back().wheelset[0].lateral);
  EXPECT_GT(r.samples.back().distance, r.samples[28].distance);
}

TEST(OutputGrid, AnIntervalLongerThanTheRunGivesItsStartAndItsEnd) {
  const SimulationResult r = run_baseline(2.0, 5.0);
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_EQ(r.samples.front().time, 0.0);
  EXPECT_DOUBLE_EQ(r.samples.back().time, 2.0);
}

TEST(OutputGrid, AnIntervalThatDividesTheRunAddsNoExtraSample) {
  const SimulationResult r = run_baseline(2.0, 0.05);
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  ASSERT_EQ(r.samples.size(), 41u);
  EXPECT_NEAR(r.samples.back().time, 2.0, 1e-12);
}

}  // namespace
}  // namespace truckopt
