// Curving numbers measured as the run integrates (objectives/curving.cpp, run_curving): the
// output interval decides what is written, not what is measured.
#include "curving.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/thesis_cars.hpp"

namespace truckopt {
namespace {

CurvingRun run_baseline(double output_interval) {
  testing::ThesisCase c = testing::baseline_case();
  c.simulation.output_interval = output_interval;
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  return run_curving(car, car.centred_equilibrium(ws), c.simulation);
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-30); }

TEST(CurvingRun, PeaksAndWearWorkDoNotDependOnTheOutputInterval) {
  const CurvingRun fine = run_baseline(1e-3);
  // An interval that neither divides the run nor resolves its transients (about 0.7 s).
  const CurvingRun coarse = run_baseline(0.7);
  ASSERT_EQ(fine.simulation.status, RunStatus::ok) << fine.simulation.message;
  ASSERT_EQ(coarse.simulation.status, RunStatus::ok) << coarse.simulation.message;
  ASSERT_LT(coarse.simulation.samples.size(), 12u);
  for (int i = 0; i < kWheelsetCount; ++i) {
    SCOPED_TRACE("wheelset " + std::to_string(i + 1));
    const WheelsetCurving &f = fine.curving.wheelsets[i], &c = coarse.curving.wheelsets[i];
    EXPECT_LT(relative(c.peak_flange_force, f.peak_flange_force), 0.01);
    EXPECT_LT(relative(c.peak_angle_of_attack, f.peak_angle_of_attack), 0.01);
    EXPECT_LT(relative(c.peak_l_over_v, f.peak_l_over_v), 0.01);
    EXPECT_LT(relative(c.wear_work, f.wear_work), 0.01);
    EXPECT_LT(relative(c.sustained_l_over_v, f.sustained_l_over_v), 0.01);
  }
  // The samples alone, 0.7 s apart, would miss the flange-force peak of the entry.
  const CurvingSummary from_samples = summarize_curving(coarse.simulation.samples, 0.5, testing::baseline_vehicle().static_wheel_load(kGravity));
  EXPECT_LT(from_samples.peak_flange_force, fine.curving.peak_flange_force);
}

// Nadal's criterion on tangent track: the centred car never reaches a flange.
TEST(CurvingRun, NadalExceedanceIsZeroOnTangentTrack) {
  testing::ThesisCase c = testing::baseline_case();
  c.track.curvature = 0.0;
  c.track.superelevation = 0.0;
  c.simulation.duration = 2.0;
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  const CurvingRun r = run_curving(car, car.centred_equilibrium(ws), c.simulation);
  ASSERT_EQ(r.simulation.status, RunStatus::ok) << r.simulation.message;
  for (const WheelsetCurving& w : r.curving.wheelsets) {
    EXPECT_EQ(w.nadal.time_above, 0.0);
    EXPECT_FALSE(w.nadal.exceeded_window());
    EXPECT_FALSE(w.nadal.exceeded_distance());
  }
}

}  // namespace
}  // namespace truckopt

namespace truckopt {
namespace {

// An optimiser's evaluation observes at the integrator's steps only (no output grid): its
// peaks and wear work equal a 1 ms grid's within the 0.1 %, on the baseline and
// the radial truck, each on the 2.5 degree entry and on a 5 degree curve.
TEST(CurvingRun, StepObservationsGiveTheFineGridsMetricsWithinATenthOfAPercent) {
  for (testing::ThesisCase c : {testing::baseline_case(), testing::radial_case()})
    for (double degrees : {2.5, 5.0}) {
      SCOPED_TRACE(std::to_string(degrees) + " degrees");
      c.track.curvature = curvature_from_degree_of_curve(degrees * testing::kDegree);
      const FreightCar car = c.make_car();
      Workspace ws = car.make_workspace();
      SimulationOptions grid = c.simulation, steps = c.simulation;
      grid.output_interval = 1e-3;
      steps.output_grid = false;
      const CurvingRun fine = run_curving(car, car.centred_equilibrium(ws), grid);
      const CurvingRun fast = run_curving(car, car.centred_equilibrium(ws), steps);
      ASSERT_EQ(fast.simulation.status, RunStatus::ok) << fast.simulation.message;
      EXPECT_EQ(fast.simulation.samples.size(), 2u);  // the first and the last: no histories kept
      EXPECT_LT(relative(fast.curving.total_wear_work, fine.curving.total_wear_work), 1e-3);
      EXPECT_LT(relative(fast.curving.peak_flange_force, fine.curving.peak_flange_force), 1e-3);
      for (int i = 0; i < kWheelsetCount; ++i) {
        const WheelsetCurving &f = fine.curving.wheelsets[i], &s = fast.curving.wheelsets[i];
        EXPECT_LT(relative(s.peak_flange_force, f.peak_flange_force), 1e-3) << "wheelset " << i + 1;
        EXPECT_LT(relative(s.wear_work, f.wear_work), 1e-3) << "wheelset " << i + 1;
        EXPECT_LT(relative(s.peak_angle_of_attack, f.peak_angle_of_attack), 1e-3) << "wheelset " << i + 1;
        // A minimum over 50 ms windows: a dip between two steps is seen by the grid only.
        EXPECT_LT(relative(s.sustained_l_over_v, f.sustained_l_over_v), 5e-3) << "wheelset " << i + 1;
      }
    }
}

}  // namespace
}  // namespace truckopt
