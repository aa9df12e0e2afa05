// Tests of model/contact/creep.cpp: Kalker's linear creep (thesis eqs. 2.1-2.3), load scaling
// (eq. 2.5), the cubic saturation law (eq. 2.8, SUBROUTINE FCREEP) and the wear number
// (the WORK of SUBROUTINE WHFORCE).
#include "contact/creep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace truckopt {
namespace {

// Round nominal coefficients; the values only need to be distinct.
CreepCoefficients nominal() {
  CreepCoefficients c;
  c.lateral = 8.0e6;       // f11, N
  c.lateral_spin = 1.0e4;  // f12, N m
  c.spin = 50.0;           // f22, N m^2
  c.longitudinal = 9.0e6;  // f33, N
  return c;
}

// x - x^2/3 + x^3/27 (for x < 3) or 1 (x >= 3): the saturated force over mu N.
double cubic_law(double x) { return x < 3.0 ? x - x * x / 3.0 + x * x * x / 27.0 : 1.0; }

TEST(CreepLoadScaling, UsesExponentsTwoThirdsOneFourThirdsTwoThirds) {
  // N/N0 = 8: 8^(2/3) = 4, 8^1 = 8, 8^(4/3) = 16.
  const CreepCoefficients c = scale_to_load(nominal(), 8.0 * 50e3, 50e3);
  EXPECT_NEAR(c.lateral, 4.0 * 8.0e6, 1e-6);
  EXPECT_NEAR(c.longitudinal, 4.0 * 9.0e6, 1e-6);
  EXPECT_NEAR(c.lateral_spin, 8.0 * 1.0e4, 1e-9);
  EXPECT_NEAR(c.spin, 16.0 * 50.0, 1e-10);
  // N/N0 = 1/8: 1/4, 1/8, 1/16.
  const CreepCoefficients d = scale_to_load(nominal(), 50e3 / 8.0, 50e3);
  EXPECT_NEAR(d.lateral, 8.0e6 / 4.0, 1e-7);
  EXPECT_NEAR(d.longitudinal, 9.0e6 / 4.0, 1e-7);
  EXPECT_NEAR(d.lateral_spin, 1.0e4 / 8.0, 1e-10);
  EXPECT_NEAR(d.spin, 50.0 / 16.0, 1e-12);
}

TEST(CreepLoadScaling, IsIdentityAtNominalLoadAndZeroWithoutLoad) {
  const CreepCoefficients c = scale_to_load(nominal(), 50e3, 50e3);
  EXPECT_DOUBLE_EQ(c.lateral, 8.0e6);
  EXPECT_DOUBLE_EQ(c.longitudinal, 9.0e6);
  EXPECT_DOUBLE_EQ(c.lateral_spin, 1.0e4);
  EXPECT_DOUBLE_EQ(c.spin, 50.0);
  for (double n : {0.0, -100.0}) {  // a lifted wheel carries no creep
    const CreepCoefficients z = scale_to_load(nominal(), n, 50e3);
    EXPECT_EQ(z.lateral, 0.0);
    EXPECT_EQ(z.longitudinal, 0.0);
    EXPECT_EQ(z.lateral_spin, 0.0);
    EXPECT_EQ(z.spin, 0.0);
  }
}

TEST(KalkerLinear, FollowsTheSignsOfEquationsTwoOneToTwoThree) {
  // F_Y = -f11 xi_Y - f12 xi_SP, F_X = -f33 xi_X, M_Z = f12 xi_Y - f22 xi_SP.
  // xi = (2e-3, -1e-3, 0.5): F_X = -9e6 * 2e-3 = -18000;
  // F_Y = -8e6 * (-1e-3) - 1e4 * 0.5 = 8000 - 5000 = 3000;
  // M_Z = 1e4 * (-1e-3) - 50 * 0.5 = -10 - 25 = -35.
  Creepage xi;
  xi.longitudinal = 2e-3;
  xi.lateral = -1e-3;
  xi.spin = 0.5;
  const CreepForce f = kalker_linear(nominal(), xi);
  EXPECT_NEAR(f.longitudinal, -18000.0, 1e-9);
  EXPECT_NEAR(f.lateral, 3000.0, 1e-9);
  EXPECT_NEAR(f.spin_moment, -35.0, 1e-12);
}

TEST(KalkerLinear, EachCreepageActsThroughItsOwnCoefficients) {
  Creepage lat;
  lat.lateral = 1e-3;
  const CreepForce a = kalker_linear(nominal(), lat);
  EXPECT_EQ(a.longitudinal, 0.0);
  EXPECT_NEAR(a.lateral, -8000.0, 1e-9);   // -f11 xi_Y: opposes the slip
  EXPECT_NEAR(a.spin_moment, 10.0, 1e-12);  // +f12 xi_Y
  Creepage spin;
  spin.spin = 0.1;
  const CreepForce b = kalker_linear(nominal(), spin);
  EXPECT_EQ(b.longitudinal, 0.0);
  EXPECT_NEAR(b.lateral, -1000.0, 1e-9);   // -f12 xi_SP
  EXPECT_NEAR(b.spin_moment, -5.0, 1e-12);  // -f22 xi_SP
}

TEST(CreepSaturation, IsOneAtZeroForce) {
  EXPECT_DOUBLE_EQ(saturation_coefficient(0.0, 1000.0), 1.0);
  // Just above zero, x = 1e-6: 1 - x/3 + x^2/27.
  EXPECT_NEAR(saturation_coefficient(1e-3, 1000.0), 1.0 - 1e-6 / 3.0 + 1e-12 / 27.0, 1e-15);
}

TEST(CreepSaturation, FollowsTheCubicLawBelowThreeMuN) {
  // x = F/(mu N) = 1: eps = (mu N / F)(1 - 1/3 + 1/27) = 19/27.
  EXPECT_NEAR(saturation_coefficient(2000.0, 2000.0), 1.0 - 1.0 / 3.0 + 1.0 / 27.0, 1e-15);
  // x = 1.5: (1.5 - 0.75 + 0.125)/1.5 = 0.875/1.5 = 7/12.
  EXPECT_NEAR(saturation_coefficient(3000.0, 2000.0), 7.0 / 12.0, 1e-15);
}

TEST(CreepSaturation, IsMuNOverFAboveThreeMuN) {
  EXPECT_NEAR(saturation_coefficient(8000.0, 2000.0), 0.25, 1e-15);
  EXPECT_NEAR(saturation_coefficient(1e9, 2000.0), 2e-6, 1e-18);
}

TEST(CreepSaturation, IsZeroWithoutAdhesion) {
  EXPECT_EQ(saturation_coefficient(100.0, 0.0), 0.0);
  EXPECT_EQ(saturation_coefficient(100.0, -5.0), 0.0);
}

TEST(CreepSaturation, IsContinuousAtThreeMuN) {
  // Saturated magnitude F eps(F) -> mu N from both sides: cubic law at x = 3 is
  // 3 - 3 + 1 = 1; a jump would be a bug.
  const double mun = 2000.0, f3 = 3.0 * mun, d = 1e-9 * f3;
  const double below = (f3 - d) * saturation_coefficient(f3 - d, mun);
  const double above = (f3 + d) * saturation_coefficient(f3 + d, mun);
  EXPECT_NEAR(below, mun, 1e-9 * mun);
  EXPECT_NEAR(above, mun, 1e-12 * mun);
  EXPECT_NEAR(f3 * saturation_coefficient(f3, mun), mun, 1e-12 * mun);
}

TEST(CreepSaturation, HasZeroSlopeAtThreeMuNFromBothSides) {
  // d/dx (x - x^2/3 + x^3/27) = (1 - x/3)^2 = 0 at x = 3; above, F eps = mu N is flat.
  // In fact x - x^2/3 + x^3/27 = 1 - (1 - x/3)^3, so below 3 mu N the one-sided difference
  // over dx = 1e-3 is mu N (dx/3)^3 / (dx mu N) = dx^2 / 27 ~ 3.7e-8.
  const double mun = 2000.0, f3 = 3.0 * mun, df = 1e-3 * mun;
  auto g = [&](double f) { return f * saturation_coefficient(f, mun); };
  EXPECT_NEAR((g(f3) - g(f3 - df)) / df, 0.0, 1e-7);
  EXPECT_NEAR((g(f3 + df) - g(f3)) / df, 0.0, 1e-12);  // round-off of mu N only
  // Away from 3 mu N the slope is (1 - x/3)^2: at x = 1.5 it is 0.25.
  const double f15 = 1.5 * mun;
  EXPECT_NEAR((g(f15 + 1e-4) - g(f15 - 1e-4)) / 2e-4, 0.25, 1e-7);
}

TEST(CreepSaturation, MagnitudeNeverExceedsMuNAndIsMonotone) {
  const double mun = 1234.5;
  double previous = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double f = 10.0 * mun * i / 10000.0;
    const double g = f * saturation_coefficient(f, mun);
    EXPECT_LE(g, mun * (1.0 + 1e-15));
    EXPECT_GE(g, previous - 1e-12 * mun);
    EXPECT_LE(g, f + 1e-12);  // saturation only ever reduces the linear force
    previous = g;
  }
}

TEST(SaturatedCreep, ScalesAllThreeComponentsByTheSameFactor) {
  // Linear forces at N = N0 (no load scaling): xi = (1e-3, 1e-3, 0.02):
  // F_X = -9000, F_Y = -8000 - 200 = -8200, M_Z = 10 - 1 = 9; |F| = hypot(9000, 8200).
  // mu N = 0.3 * 50e3 = 15000 -> x = |F| / 15000 = 0.81177..., eps by the cubic law.
  Creepage xi;
  xi.longitudinal = 1e-3;
  xi.lateral = 1e-3;
  xi.spin = 0.02;
  const CreepForce f = saturated_creep(nominal(), 50e3, 0.3, 50e3, xi);
  const double fl = std::hypot(9000.0, 8200.0);
  const double x = fl / 15000.0;
  const double eps = cubic_law(x) / x;
  EXPECT_NEAR(f.longitudinal, -9000.0 * eps, 1e-8);
  EXPECT_NEAR(f.lateral, -8200.0 * eps, 1e-8);
  EXPECT_NEAR(f.spin_moment, 9.0 * eps, 1e-12);
  EXPECT_NEAR(std::hypot(f.longitudinal, f.lateral), 15000.0 * cubic_law(x), 1e-8);
}

TEST(SaturatedCreep, UsesTheLoadScaledCoefficientsAndTheLoadedAdhesionLimit) {
  // N = N0/8: f11 -> 8e6/4 = 2e6; xi_Y = 1e-3 -> F_Y lin = -2000; mu N = 0.3*6250 = 1875;
  // x = 2000/1875 = 1.0667; saturated |F_Y| = 1875 * cubic_law(x).
  Creepage xi;
  xi.lateral = 1e-3;
  const CreepForce f = saturated_creep(nominal(), 50e3, 0.3, 50e3 / 8.0, xi);
  const double x = 2000.0 / 1875.0;
  EXPECT_NEAR(f.lateral, -1875.0 * cubic_law(x), 1e-9);
  EXPECT_EQ(f.longitudinal, 0.0);
  // M_Z = f12 (N/N0) xi_Y eps = 1e4/8 * 1e-3 * eps.
  EXPECT_NEAR(f.spin_moment, 1.25 * cubic_law(x) / x, 1e-12);
}

TEST(SaturatedCreep, ResultantIsMuNWhenFullySliding) {
  Creepage xi;
  xi.longitudinal = 0.03;
  xi.lateral = -0.04;
  const CreepForce f = saturated_creep(nominal(), 50e3, 0.25, 40e3, xi);
  EXPECT_NEAR(std::hypot(f.longitudinal, f.lateral), 0.25 * 40e3, 1e-8);
  // The direction of the linear force is kept: F_X = -9e6 * 0.03 = -270000,
  // F_Y = -8e6 * (-0.04) = +320000, so F_X / F_Y = -0.27 / 0.32 = -0.84375.
  EXPECT_NEAR(f.longitudinal / f.lateral, -0.84375, 1e-12);
}

TEST(SaturatedCreep, VanishesOnALiftedWheel) {
  Creepage xi;
  xi.longitudinal = 1e-3;
  xi.lateral = 1e-3;
  xi.spin = 0.1;
  const CreepForce f = saturated_creep(nominal(), 50e3, 0.3, 0.0, xi);
  EXPECT_EQ(f.longitudinal, 0.0);
  EXPECT_EQ(f.lateral, 0.0);
  EXPECT_EQ(f.spin_moment, 0.0);
}

TEST(WearNumber, SumsAbsoluteProductsOfForceAndCreepage) {
  // |(-100)(0.01)| + |(200)(-0.02)| + |(-3)(0.5)| = 1 + 4 + 1.5 = 6.5.
  CreepForce f;
  f.longitudinal = -100.0;
  f.lateral = 200.0;
  f.spin_moment = -3.0;
  Creepage xi;
  xi.longitudinal = 0.01;
  xi.lateral = -0.02;
  xi.spin = 0.5;
  EXPECT_NEAR(wear_number(f, xi), 6.5, 1e-14);
}

TEST(WearNumber, IsNonNegativeForRandomForcesAndCreepages) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    CreepForce f{1e4 * u(rng), 1e4 * u(rng), 10 * u(rng)};
    Creepage xi{1e-2 * u(rng), 1e-2 * u(rng), u(rng)};
    const double w = wear_number(f, xi);
    EXPECT_GE(w, 0.0);
    EXPECT_NEAR(w,
                std::abs(f.longitudinal) * std::abs(xi.longitudinal) +
                    std::abs(f.lateral) * std::abs(xi.lateral) +
                    std::abs(f.spin_moment) * std::abs(xi.spin),
                1e-9);
  }
}

// The slope the elastic contact's exact Jacobian uses is the law's derivative, on both
// branches and across x = 3 (where the law is continuous with its slope).
TEST(CreepSaturation, TheSlopeOfTheRatioLawIsItsDerivative) {
  for (double x : {0.01, 0.5, 1.5, 2.9, 2.999, 3.0, 3.5, 10.0}) {
    double slope = 0.0, unused = 0.0;
    const double h = 1e-6;
    const double value = saturation_of_ratio(x, slope);
    const double quotient = (saturation_of_ratio(x + h, unused) - saturation_of_ratio(x - h, unused)) / (2.0 * h);
    EXPECT_NEAR(slope, quotient, 1e-6) << x;
    EXPECT_EQ(value, saturation_coefficient(x * 1000.0, 1000.0)) << x;
  }
}

}  // namespace
}  // namespace truckopt
