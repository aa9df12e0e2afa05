// The steppers that simulate() drives (model/integrators/stepper.hpp, bdf_stepper.hpp), on
// x' = -x (x = e^-t) and the harmonic oscillator, whose solutions are known.
#include "integrators/stepper.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "integrators/bdf_stepper.hpp"

namespace truckopt {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Matrix<double, 2, 1>;

// The loop of simulate(): steps to t_end and records where each step ended.
template <class State>
typename Stepper<State>::Outcome run(Stepper<State>& s, const State& x0, double t_end,
                                     IntegratorStats& stats, std::vector<double>* ends = nullptr) {
  using Outcome = typename Stepper<State>::Outcome;
  Outcome o = s.start(0.0, x0, stats);
  while (o == Outcome::ok && !s.reached(t_end)) {
    o = s.step(t_end, stats);
    if (o == Outcome::ok && ends) ends->push_back(s.t());
  }
  return o;
}

TEST(Rk4Stepper, EndsOnItsGridAndInterpolatesBetweenSteps) {
  auto rhs = [](double, const Vec1& x, Vec1& dx) { dx = -x; return true; };
  auto step = [](const Vec1&) { return 0.1; };
  Rk4Stepper<Vec1, decltype(rhs), decltype(step)> s(rhs, step, 0.1);
  IntegratorStats stats;
  std::vector<double> ends;
  ASSERT_EQ(run<Vec1>(s, Vec1(1.0), 1.0, stats, &ends), Stepper<Vec1>::Outcome::ok);
  ASSERT_EQ(ends.size(), 10u);
  EXPECT_EQ(ends[6], 7 * 0.1);  // n grid_step, not a sum of steps
  EXPECT_EQ(s.t(), 1.0);
  EXPECT_NEAR(s.x()[0], std::exp(-1.0), 1e-6);
  EXPECT_NEAR(s.dense(0.95)[0], std::exp(-0.95), 1e-5);
  EXPECT_EQ(stats.rhs_evaluations, 1 + 10 * 4);
}

TEST(Rk4Stepper, TakesTheStepItsRuleChoosesForTheState) {
  auto rhs = [](double, const Vec1& x, Vec1& dx) { dx = -x; return true; };
  auto step = [](const Vec1& x) { return x[0] > 0.5 ? 0.05 : 0.2; };  // finer while large
  Rk4Stepper<Vec1, decltype(rhs), decltype(step)> s(rhs, step, 0.0);
  IntegratorStats stats;
  std::vector<double> ends;
  ASSERT_EQ(run<Vec1>(s, Vec1(1.0), 1.0, stats, &ends), Stepper<Vec1>::Outcome::ok);
  // e^-t passes 0.5 at t = ln 2 = 0.69: 14 steps of 0.05 to 0.7, then 0.2, 0.1 (cut).
  ASSERT_EQ(ends.size(), 16u);
  EXPECT_NEAR(ends[13], 0.7, 1e-12);
  EXPECT_NEAR(s.t(), 1.0, 1e-12);
  EXPECT_NEAR(s.x()[0], std::exp(-1.0), 1e-5);
}

TEST(Rk4Stepper, StopsAtTheStartOfAStepWhoseStateTheRightHandSideRefuses) {
  auto rhs = [](double, const Vec1& x, Vec1& dx) { dx = -x; return x[0] > 0.6; };
  auto step = [](const Vec1&) { return 0.1; };
  Rk4Stepper<Vec1, decltype(rhs), decltype(step)> s(rhs, step, 0.1);
  IntegratorStats stats;
  EXPECT_EQ(run<Vec1>(s, Vec1(1.0), 1.0, stats), Stepper<Vec1>::Outcome::rhs_failed);
  // From t = 0.5 (x = 0.607) the first stage, x - h x / 2 = 0.576, is refused.
  EXPECT_GT(s.x()[0], 0.6);  // the last state it accepted
  EXPECT_NEAR(s.t(), 0.5, 1e-12);
}

TEST(DormandPrinceStepper, FollowsTheOscillatorOverAPeriod) {
  auto rhs = [](double, const Vec2& x, Vec2& dx) { dx << x[1], -x[0]; return true; };
  AdaptiveOptions o;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerance = 1e-12;
  DormandPrinceStepper<Vec2, decltype(rhs)> s(rhs, o);
  IntegratorStats stats;
  const double T = 2.0 * M_PI;
  ASSERT_EQ(run<Vec2>(s, Vec2(1.0, 0.0), T, stats), Stepper<Vec2>::Outcome::ok);
  EXPECT_EQ(s.t(), T);
  EXPECT_NEAR(s.x()[0], 1.0, 1e-7);
  EXPECT_NEAR(s.x()[1], 0.0, 1e-7);
  EXPECT_NEAR(s.dense(0.5 * (s.t_old() + s.t()))[0], std::cos(0.5 * (s.t_old() + s.t())), 1e-7);
}

TEST(BdfStepper, EndsAStepAtEachStopAndRestartsAfterARoot) {
  auto rhs = [](double, const Vec1& x, Vec1& dx) { dx = -x; return true; };
  auto events = [](double, const Vec1& x, double* out) { out[0] = x[0] - 0.5; return true; };
  BdfOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = {1e-10};
  o.max_step = 0.1;
  BdfStepper<Vec1, decltype(rhs), decltype(events)> s(o, rhs, events, 1, {0.3, 1.0});
  IntegratorStats stats;
  std::vector<double> ends;
  ASSERT_EQ(run<Vec1>(s, Vec1(1.0), 1.0, stats, &ends), Stepper<Vec1>::Outcome::ok);
  s.finish(stats);
  auto ended_at = [&](double t, double tol) {
    for (double e : ends)
      if (std::abs(e - t) <= tol) return true;
    return false;
  };
  EXPECT_TRUE(ended_at(0.3, 0.0));               // the stop time exactly
  EXPECT_TRUE(ended_at(std::log(2.0), 1e-6));    // the root of x - 1/2
  EXPECT_EQ(stats.restarts, 1);
  EXPECT_EQ(s.t(), 1.0);
  EXPECT_NEAR(s.x()[0], std::exp(-1.0), 1e-6);
  EXPECT_GT(stats.rhs_evaluations, 0);
}

}  // namespace
}  // namespace truckopt
