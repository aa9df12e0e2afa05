// Tests of model/contact/elastic_wheelset.cpp on the built-in new freight pair: the
// reference (stage 1) is a function of the shifts alone, whatever roll starts its search
// (its patches were once taken at the search's roll, a jump of up to 0.15 mm of contact
// position where the search started elsewhere, which the stiff integrator paid for in
// steps), and the dynamic stage (stage 2) converges as Newton's method does with its exact
// Jacobian.
#include "contact/elastic_wheelset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/thesis_cars.hpp"

namespace truckopt {
namespace {

constexpr double kWheelLoad = 70e3;  // N, a loaded car's static wheel load

// The loaded patch farthest toward the flange (what decides a flanging wheel's forces).
const PatchGeometry& flange_most(const WheelPatches& w) {
  return *std::max_element(w.patch.begin(), w.patch.begin() + w.count,
                           [](const PatchGeometry& a, const PatchGeometry& b) { return a.angle < b.angle; });
}

TEST(ElasticReference, IsTheSameFromAnyRollGuessOnTreadAndFlange) {
  const auto side = testing::new_freight_wheel_elastic();
  double worst_roll = 0.0, worst_height = 0.0, worst_point = 0.0, worst_point_at_fold = 0.0;
  // To 8 mm: tread, two-point and flange contact up to 60 degrees. Beyond, on the 75 degree
  // flank, the static reference folds (several rolls carry the load: the flange climbs) and
  // which one a search finds depends on where it starts.
  for (int i = 0; i <= 32; ++i) {
    const double Y = 0.25e-3 * i;
    ElasticWheelsetGeometry level, near, far;
    ASSERT_EQ(elastic_reference(*side, Y, Y, kWheelLoad, 0.0, level), PatchSearch::ok) << Y;
    ASSERT_EQ(elastic_reference(*side, Y, Y, kWheelLoad, level.roll + 2e-4, near), PatchSearch::ok) << Y;
    ASSERT_EQ(elastic_reference(*side, Y, Y, kWheelLoad, level.roll - 1.5e-3, far), PatchSearch::ok) << Y;
    for (const ElasticWheelsetGeometry* g : {&near, &far}) {
      worst_roll = std::max(worst_roll, std::abs(g->roll - level.roll));
      worst_height = std::max(worst_height, std::abs(g->axle_height - level.axle_height));
      ASSERT_EQ(g->left.count, level.left.count) << Y;
      const double point = std::abs(flange_most(g->left).wheel_y - flange_most(level.left).wheel_y);
      double& worst = i < 32 ? worst_point : worst_point_at_fold;
      worst = std::max(worst, point);
    }
  }
  std::printf("reference from three roll guesses, 0-8 mm: roll within %.3g rad, axle height within %.3g m, "
              "flange-most contact point within %.3g m to 7.75 mm, %.3g m at 8 mm\n",
              worst_roll, worst_height, worst_point, worst_point_at_fold);
  // The rolls differ by what the last search leaves (below its kCarried / rate), and the
  // patches are carried along their minima to first order: the points agree to 2e-8 m to
  // 7.75 mm (1e-6 when they stayed where found, up to 1.5e-4 when taken at the search's
  // roll). At 8 mm, by the fold, the minimum is near its end and the last search's points
  // serve where they were found: 2e-6 m.
  EXPECT_LT(worst_roll, 1e-6);
  EXPECT_LT(worst_height, 1e-6);
  EXPECT_LT(worst_point, 1e-7);
  EXPECT_LT(worst_point_at_fold, 1e-5);
}

// A lead wheelset on its flange in a curve: yawed, sliding outward, the vehicle pushing it.
struct Flanging {
  ElasticWheelsetGeometry g;
  WheelsetMotion m;
  WheelsetLoads loads;
  ElasticWheelRailParams p;
  Flanging() {
    const auto side = testing::new_freight_wheel_elastic();
    const double Y = 7.5e-3;  // on the flange at 47 degrees
    EXPECT_EQ(elastic_reference(*side, Y, Y, kWheelLoad, 0.0, g), PatchSearch::ok);
    m.speed = 15.0;
    m.yaw = 6e-3;
    m.curvature = 1.0 / 200.0;
    m.lateral_rate = 0.01;
    loads.mass = 1118.0;
    loads.roll_inertia = 608.0;
    loads.vertical_load = 2.0 * kWheelLoad;
    loads.lateral_force = -25e3;
    loads.roll_slope = g.roll_slope;
    p.friction_coefficient = 0.5;
    p.nominal_rolling_radius = 0.4572;
    p.shear_modulus = 2.1e11 / (2.0 * 1.28);
    p.flange_tip = side->flange_tip();
    p.flange_tip_margin = 0.5e-3;
  }
};

TEST(ElasticWheelset, OnTheFlangeNewtonConvergesInAFewIterations) {
  const Flanging f;
  const WheelsetContact c = solve_elastic_wheelset(f.g, f.m, f.loads, f.p);
  ASSERT_TRUE(c.converged);
  std::printf("flanging wheelset: %d iterations, flange-side normal %.0f N\n", c.iterations, c.left.normal);
  // From the creep-free reference, quadratic convergence to 1e-11 takes a handful of steps
  // (the difference-quotient chord iteration it replaced took eleven or twelve).
  EXPECT_LE(c.iterations, 8);
  EXPECT_GT(c.left.normal, 0.0);
  EXPECT_GT(c.right.normal, 0.0);
}

// The solution's sensitivity to a load is the Jacobian's (implicit function theorem):
// d u / d F_lat = -J^-1 (0, 0, 1/m), so the lateral acceleration's difference quotient
// checks the Jacobian the solver reports.
TEST(ElasticWheelset, ItsJacobianGivesTheSolutionsSensitivityToTheLateralLoad) {
  Flanging f;
  const WheelsetContact c0 = solve_elastic_wheelset(f.g, f.m, f.loads, f.p);
  const double dF = 10.0;  // N
  f.loads.lateral_force += dF;
  const WheelsetContact c1 = solve_elastic_wheelset(f.g, f.m, f.loads, f.p);
  ASSERT_TRUE(c0.converged && c1.converged);
  const double quotient = (c1.lateral_accel - c0.lateral_accel) / dF;
  // Solve J x = -(0, 0, 1/m) by Cramer's rule.
  const double(&J)[3][3] = c0.jacobian;
  auto det = [](const double A[3][3]) {
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  };
  double A[3][3];
  std::copy(&J[0][0], &J[0][0] + 9, &A[0][0]);
  const double b[3] = {0.0, 0.0, -1.0 / f.loads.mass};
  for (int i = 0; i < 3; ++i) A[i][2] = b[i];
  const double predicted = det(A) / det(J);
  std::printf("d y_ddot / d F_lat: difference quotient %.6g, Jacobian %.6g (1/m = %.6g)\n", quotient, predicted,
              1.0 / f.loads.mass);
  EXPECT_NEAR(quotient, predicted, 1e-3 * std::abs(predicted));
}

// Loaded by a roll moment the patches cannot balance with both wheels down (one and a half
// times the vertical load over half the gauge), the flanging wheelset has no quasi-static
// position: the run ends on flange climb or wheel lift, not on a silently unconverged
// contact. (A lateral load alone cannot do it: the lateral acceleration takes it up.)
TEST(ElasticWheelset, NoEquilibriumWithALoadedFlankEndsTheRun) {
  Flanging f;
  const auto side = testing::new_freight_wheel_elastic();
  const double Y = 8.25e-3;  // on the 75 degree flank
  ASSERT_EQ(elastic_reference(*side, Y, Y, kWheelLoad, 0.0, f.g), PatchSearch::ok);
  f.loads.roll_slope = f.g.roll_slope;
  for (double sign : {+1.0, -1.0}) {
    f.loads.roll_moment = sign * 1.5 * f.loads.vertical_load * 0.75;  // N m
    const WheelsetContact c = solve_elastic_wheelset(f.g, f.m, f.loads, f.p);
    std::printf("roll moment %+.0f N m: converged %d, flange climb %d, wheel lift %d (left %.0f N, right %.0f N)\n",
                f.loads.roll_moment, c.converged, c.flange_climb, c.wheel_lift, c.left.normal, c.right.normal);
    EXPECT_FALSE(c.converged);
    EXPECT_TRUE(c.flange_climb || c.wheel_lift);
  }
  // Without it, it holds and nothing climbs.
  f.loads.roll_moment = 0.0;
  const WheelsetContact held = solve_elastic_wheelset(f.g, f.m, f.loads, f.p);
  EXPECT_TRUE(held.converged);
  EXPECT_FALSE(held.flange_climb);
  EXPECT_FALSE(held.wheel_lift);
}

}  // namespace
}  // namespace truckopt
