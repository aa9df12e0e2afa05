// The stiff integrator on problems with known solutions (model/integrators/bdf.cpp).
#include "integrators/bdf.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace truckopt {
namespace {

// x1' = -1000 (x1 - cos t) - sin t, x2' = -x2: x1 = cos t (after a fast transient), x2 = e^-t.
struct Stiff {
  static bool rhs(double t, const double* x, double* dx, void*) {
    dx[0] = -1000.0 * (x[0] - std::cos(t)) - std::sin(t);
    dx[1] = -x[1];
    return true;
  }
  static bool roots(double, const double* x, double* g, void*) {
    g[0] = x[1] - 0.5;
    return true;
  }
};

BdfOptions options() {
  BdfOptions o;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = {1e-9, 1e-9};
  o.max_step = 0.1;
  return o;
}

TEST(Bdf, SolvesAStiffSystemWithStepsFarAboveTheExplicitLimit) {
  Bdf bdf(2, options());
  bdf.set_rhs(&Stiff::rhs, nullptr);
  const double x0[2] = {1.0, 1.0};
  ASSERT_TRUE(bdf.start(0.0, x0));
  while (bdf.t() < 5.0) ASSERT_NE(bdf.step(5.0), Bdf::Outcome::failed) << bdf.message();
  EXPECT_DOUBLE_EQ(bdf.t(), 5.0);
  EXPECT_NEAR(bdf.x()[0], std::cos(5.0), 1e-5);
  EXPECT_NEAR(bdf.x()[1], std::exp(-5.0), 1e-5);
  IntegratorStats s;
  bdf.add_stats(s);
  // RK4 would need h < 2.8e-3 s: at least 1,800 steps.
  EXPECT_LT(s.accepted_steps, 1000);
  EXPECT_GT(s.largest_step, 2.8e-3);
  // Dense output between the last two steps.
  double x[2];
  const double tm = 0.5 * (bdf.t_old() + bdf.t());
  bdf.dense(tm, x);
  EXPECT_NEAR(x[1], std::exp(-tm), 1e-5);
}

TEST(Bdf, StopsAtARootAndRestartsThere) {
  Bdf bdf(2, options());
  bdf.set_rhs(&Stiff::rhs, nullptr);
  bdf.set_roots(1, &Stiff::roots);
  const double x0[2] = {1.0, 1.0};
  ASSERT_TRUE(bdf.start(0.0, x0));
  Bdf::Outcome o = Bdf::Outcome::step;
  while (o == Bdf::Outcome::step) o = bdf.step(5.0);
  ASSERT_EQ(o, Bdf::Outcome::root);
  EXPECT_NEAR(bdf.t(), std::log(2.0), 1e-5);  // as exact as the solution (rtol 1e-6)
  EXPECT_EQ(bdf.roots_found()[0], -1);  // x2 - 0.5 falling through zero
  ASSERT_TRUE(bdf.start(bdf.t(), bdf.x()));
  while (bdf.t() < 1.0) ASSERT_NE(bdf.step(1.0), Bdf::Outcome::failed);
  EXPECT_NEAR(bdf.x()[1], std::exp(-1.0), 1e-5);
}

TEST(Bdf, ReportsFailureWhenTheRightHandSideAlwaysFails) {
  Bdf bdf(2, options());
  bdf.set_rhs([](double, const double*, double*, void*) { return false; }, nullptr);
  const double x0[2] = {1.0, 1.0};
  bdf.start(0.0, x0);
  EXPECT_EQ(bdf.step(1.0), Bdf::Outcome::failed);
  EXPECT_STRNE(bdf.message(), "");
}

}  // namespace
}  // namespace truckopt
