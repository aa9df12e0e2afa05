// Tests of model/integrators/integrators.hpp: classical RK4, cubic Hermite interpolation and
// the Dormand-Prince 5(4) integrator with dense output and domain-failure handling.
#include "integrators/integrators.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace truckopt {
namespace {

using Scalar1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Vector2d;

// dx/dt = -x, x(0) = 1, with RK4 of fixed step h from 0 to T.
double rk4_decay(double h, double T) {
  auto rhs = [](double, const Scalar1& x, Scalar1& dx) {
    dx = -x;
    return true;
  };
  Scalar1 x;
  x << 1.0;
  IntegratorStats stats;
  const int n = static_cast<int>(std::lround(T / h));
  for (int i = 0; i < n; ++i) {
    Scalar1 k1;
    rhs(i * h, x, k1);
    EXPECT_EQ(rk4_step(rhs, i * h, x, k1, h, stats), StepResult::ok);
  }
  EXPECT_EQ(stats.accepted_steps, n);
  EXPECT_EQ(stats.rhs_evaluations, 3L * n);  // k2, k3, k4 (k1 is the caller's)
  return x(0);
}

TEST(Rk4Step, MatchesTheStabilityPolynomialOnLinearDecay) {
  // For dx/dt = -x one RK4 step multiplies x by R(-h) = 1 - h + h^2/2 - h^3/6 + h^4/24, so
  // after n steps x = R(-h)^n exactly (h = 0.1: R = 0.9048375).
  const double h = 0.1;
  const double R = 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24;
  EXPECT_NEAR(rk4_decay(h, 1.0), std::pow(R, 10), 1e-15);
}

TEST(Rk4Step, GlobalErrorScalesAsHToTheFourth) {
  // Halving h divides a fourth-order method's global error by 2^4 = 16.
  const double exact = std::exp(-1.0);
  const double e1 = std::abs(rk4_decay(0.1, 1.0) - exact);
  const double e2 = std::abs(rk4_decay(0.05, 1.0) - exact);
  const double e3 = std::abs(rk4_decay(0.025, 1.0) - exact);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
  EXPECT_GT(e2 / e3, 12.0);
  EXPECT_LT(e2 / e3, 20.0);
  // Leading term: R(-h) - e^-h = h^5/120 - h^6/720 + ..., a relative error per step of
  // e^h (h^5/120)(1 - h/6) ~ 1.087 h^5/120 at h = 0.1, so a global error
  // ~ T h^4/120 e^-1 * 1.087: 3.07e-7 * 1.087. A 15 % band holds it and rejects h^3 or h^5.
  EXPECT_NEAR(e1, 1e-4 / 120.0 * exact, 0.15 * 1e-4 / 120.0 * exact);
}

TEST(Rk4Step, ReportsARightHandSideFailure) {
  // The rhs refuses x > 1.05; the k4 stage at x + h k3 ~ 1 + 0.1 is refused.
  auto rhs = [](double, const Scalar1& x, Scalar1& dx) {
    dx << 1.0;
    return x(0) <= 1.05;
  };
  Scalar1 x, k1;
  x << 1.0;
  k1 << 1.0;
  IntegratorStats stats;
  EXPECT_EQ(rk4_step(rhs, 0.0, x, k1, 0.1, stats), StepResult::rhs_failed);
  EXPECT_EQ(stats.accepted_steps, 0);
}

TEST(HermiteInterpolate, IsExactForCubicPolynomials) {
  // p(t) = 2 - t + 3 t^2 - 0.7 t^3 on [0.5, 1.7], p'(t) = -1 + 6 t - 2.1 t^2.
  auto p = [](double t) { return 2 - t + 3 * t * t - 0.7 * t * t * t; };
  auto dp = [](double t) { return -1 + 6 * t - 2.1 * t * t; };
  const double t0 = 0.5, t1 = 1.7, h = t1 - t0;
  for (double theta : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0}) {
    const double t = t0 + theta * h;
    EXPECT_NEAR(hermite_interpolate(p(t0), dp(t0), p(t1), dp(t1), h, theta), p(t), 1e-13);
    // Vector states, one cubic per component (the second is -2 p + t^3 - 4).
    auto q = [&](double s) { return -2 * p(s) + s * s * s - 4; };
    auto dq = [&](double s) { return -2 * dp(s) + 3 * s * s; };
    const Vec2 x0(p(t0), q(t0)), f0(dp(t0), dq(t0)), x1(p(t1), q(t1)), f1(dp(t1), dq(t1));
    const Vec2 v = hermite_interpolate(x0, f0, x1, f1, h, theta);
    EXPECT_NEAR(v(0), p(t), 1e-13);
    EXPECT_NEAR(v(1), q(t), 1e-13);
  }
}

TEST(HermiteInterpolate, IsNotExactForAQuartic) {
  // Sanity check that the previous test could fail: t^4 on [0, 1] at theta = 1/2 gives
  // (1/2)(0 + 1) + (1/8)(0 - 4) = 0.5 - 0.5 = 0 instead of 1/16.
  EXPECT_NEAR(hermite_interpolate(0.0, 0.0, 1.0, 4.0, 1.0, 0.5), 0.0, 1e-15);
}

// Harmonic oscillator x' = v, v' = -x from (1, 0): x = cos t, v = -sin t.
struct Oscillator {
  long calls = 0;
  bool operator()(double, const Vec2& x, Vec2& dx) {
    ++calls;
    dx << x(1), -x(0);
    return true;
  }
};

struct OscillatorRun {
  double final_error = 0.0;
  double max_dense_error = 0.0;
  long steps = 0;
};

OscillatorRun run_oscillator(double rtol) {
  AdaptiveOptions opt;
  opt.relative_tolerance = rtol;
  opt.absolute_tolerance = rtol * 1e-3;
  opt.initial_step = 1e-3;
  opt.max_step = 1.0;
  EXPECT_TRUE(opt.IsValid(nullptr));
  DormandPrince<Vec2> dp(opt);
  Oscillator rhs;
  IntegratorStats stats;
  EXPECT_TRUE(dp.start(rhs, 0.0, Vec2(1.0, 0.0), stats));
  OscillatorRun run;
  Vec2 previous = dp.x();
  while (dp.t() < 10.0) {
    const StepResult r = dp.step(rhs, 10.0, stats);
    EXPECT_EQ(r, StepResult::ok);
    if (r != StepResult::ok) break;
    // Dense output reproduces the step's end points exactly.
    EXPECT_NEAR((dp.dense(dp.t_old()) - previous).norm(), 0.0, 1e-15);
    EXPECT_NEAR((dp.dense(dp.t()) - dp.x()).norm(), 0.0, 1e-15);
    for (double theta : {0.2, 0.4, 0.5, 0.6, 0.8}) {
      const double t = dp.t_old() + theta * (dp.t() - dp.t_old());
      const Vec2 x = dp.dense(t);
      run.max_dense_error =
          std::max(run.max_dense_error, std::hypot(x(0) - std::cos(t), x(1) + std::sin(t)));
    }
    previous = dp.x();
  }
  EXPECT_NEAR(dp.t(), 10.0, 1e-12);
  run.final_error = std::hypot(dp.x()(0) - std::cos(10.0), dp.x()(1) + std::sin(10.0));
  run.steps = stats.accepted_steps;
  EXPECT_EQ(rhs.calls, stats.rhs_evaluations);
  return run;
}

TEST(DormandPrince, ReachesTheExactOscillatorSolutionWithinTheTolerance) {
  // The controller keeps the local error per step near rtol * |x| (|x| <= 1); over
  // t = 10 (1.6 periods) the global error stays within a small multiple of rtol (the
  // error of a harmonic oscillator grows at most linearly; the PI controller aims at 0.9^5
  // of the tolerance per step, and errors of successive steps partly cancel in phase).
  // The bound 10 rtol leaves margin for tens of steps adding up; the ratio between the two runs shows that
  // the error follows the tolerance (a 1000-fold smaller rtol must cut it > 100-fold:
  // for a 5th-order pair the global error goes as rtol^(4/5) or faster, 1000^0.8 = 250).
  const OscillatorRun loose = run_oscillator(1e-6);
  const OscillatorRun tight = run_oscillator(1e-9);
  EXPECT_LT(loose.final_error, 10 * 1e-6);
  EXPECT_LT(tight.final_error, 10 * 1e-9);
  EXPECT_GT(loose.final_error / tight.final_error, 100.0);
  // And the tight run needed more steps: h ~ rtol^(1/5), 1000^(1/5) ~ 4 times more.
  EXPECT_GT(tight.steps, 3 * loose.steps);
}

TEST(DormandPrince, DenseOutputMatchesTheExactSolutionBetweenSteps) {
  // Hairer's continuous extension is 4th order: inside a step its error is of the order of
  // the step's local error, on top of the global error already accumulated.
  const OscillatorRun loose = run_oscillator(1e-6);
  const OscillatorRun tight = run_oscillator(1e-9);
  EXPECT_LT(loose.max_dense_error, 10 * 1e-6);
  EXPECT_LT(tight.max_dense_error, 10 * 1e-9);
}

TEST(DormandPrince, ShrinksItsStepWhenTrialStatesLeaveTheDomain) {
  // dx/dt = -x from x = 1: the solution e^-t stays positive, but a 2 s trial step puts
  // the fourth stage at x = 1 + 2 (44/45 (-1) - 56/15 (-0.6) + 32/9 (-0.58)) ~ -0.6 < 0,
  // where the rhs refuses to evaluate. The integrator must retry shorter and still arrive.
  AdaptiveOptions opt;
  opt.initial_step = 2.0;
  opt.max_step = 2.0;
  DormandPrince<Scalar1> dp(opt);
  long refused = 0;
  auto rhs = [&](double, const Scalar1& x, Scalar1& dx) {
    dx = -x;
    if (x(0) < 0.0) {
      ++refused;
      return false;
    }
    return true;
  };
  IntegratorStats stats;
  Scalar1 x0;
  x0 << 1.0;
  ASSERT_TRUE(dp.start(rhs, 0.0, x0, stats));
  while (dp.t() < 5.0) ASSERT_EQ(dp.step(rhs, 5.0, stats), StepResult::ok);
  EXPECT_GT(refused, 0);
  EXPECT_GT(stats.rejected_steps, 0);
  EXPECT_GE(stats.rejected_steps, refused);
  EXPECT_NEAR(dp.x()(0), std::exp(-5.0), 10 * 1e-6);  // rtol 1e-6 on |x| <= 1
}

TEST(DormandPrince, ReportsRhsFailedWhenTheSolutionItselfLeavesTheDomain) {
  // dx/dt = 1 from x = 0 with the rhs refusing x > 0.5: the true solution crosses the bound
  // at t = 0.5. Steps shrink by 4 at every refusal until they fall below min_step, then the
  // integrator reports rhs_failed, having stopped just short of t = 0.5.
  AdaptiveOptions opt;
  opt.min_step = 1e-9;
  opt.max_step = 0.1;
  DormandPrince<Scalar1> dp(opt);
  auto rhs = [](double, const Scalar1& x, Scalar1& dx) {
    dx << 1.0;
    return x(0) <= 0.5;
  };
  IntegratorStats stats;
  Scalar1 x0;
  x0 << 0.0;
  ASSERT_TRUE(dp.start(rhs, 0.0, x0, stats));
  StepResult r = StepResult::ok;
  for (int i = 0; i < 100000 && r == StepResult::ok && dp.t() < 1.0; ++i)
    r = dp.step(rhs, 1.0, stats);
  EXPECT_EQ(r, StepResult::rhs_failed);
  EXPECT_GT(stats.rejected_steps, 0);
  EXPECT_LE(dp.t(), 0.5);
  EXPECT_GT(dp.t(), 0.5 - 1e-6);
  EXPECT_NEAR(dp.x()(0), dp.t(), 1e-12);  // exact for a constant slope
}

TEST(AdaptiveOptions, RejectsInconsistentSteps) {
  AdaptiveOptions a;
  EXPECT_TRUE(a.IsValid(nullptr));
  AdaptiveOptions b;
  b.initial_step = 1.0;  // above max_step = 0.01
  std::string why;
  EXPECT_FALSE(b.IsValid(&why));
  EXPECT_FALSE(why.empty());
  AdaptiveOptions c;
  c.relative_tolerance = 0.0;
  EXPECT_FALSE(c.IsValid(nullptr));
}

}  // namespace
}  // namespace truckopt
