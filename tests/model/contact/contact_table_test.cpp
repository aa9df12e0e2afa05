// Tests of model/contact/contact_table.cpp: validation of the raw columns, monotone cubic Hermite
// interpolation of the table, and detection of flange contact.
//
// The tables are built by hand: a conical wheel (r_left = r0 + lambda y,
// r_right = r0 - lambda y, constant contact angles, roll linear in y) on a uniform grid.
// Monotone (Fritsch-Carlson) Hermite splines reproduce linear data exactly: every secant
// slope equals the line's slope, the harmonic mean of equal slopes is that slope, and the
// cubic Hermite basis with exact end values and slopes of a line is the line.
#include "contact/contact_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace truckopt {
namespace {

constexpr double kR0 = 0.4572;      // m, 36 in wheel
constexpr double kLambda = 0.05;    // 1:20 taper
constexpr double kDelta = 0.05;     // rad, contact angle on the tread
constexpr double kRollSlope = 0.0667;  // rad/m, ~ 2 lambda / (2a) for a = 0.75 m
constexpr double kH = 0.0005;       // m, grid step
constexpr int kRows = 41;           // y from -0.01 to +0.01 m

double grid_y(int i) { return -0.01 + kH * i; }

ContactTableData conical_table() {
  ContactTableData d;
  for (int i = 0; i < kRows; ++i) {
    const double y = grid_y(i);
    d.y.push_back(y);
    d.r_left.push_back(kR0 + kLambda * y);
    d.r_right.push_back(kR0 - kLambda * y);
    d.delta_left.push_back(kDelta);
    d.delta_right.push_back(kDelta);
    d.roll.push_back(kRollSlope * y);
  }
  d.source = "hand-built cone";
  return d;
}

TEST(ContactTableInterpolation, ReproducesLinearDataExactlyBetweenGridPoints) {
  const ContactTable table(conical_table());
  for (double y : {-0.01, -0.00987, -0.0042, -0.00025, 0.0, 1.3e-5, 0.00333, 0.0071, 0.01}) {
    SCOPED_TRACE("y = " + std::to_string(y));
    ContactGeometry g;
    ASSERT_TRUE(table.evaluate(y, g));
    EXPECT_NEAR(g.left.rolling_radius, kR0 + kLambda * y, 1e-15);
    EXPECT_NEAR(g.right.rolling_radius, kR0 - kLambda * y, 1e-15);
    EXPECT_NEAR(g.left.contact_angle, kDelta, 1e-16);
    EXPECT_NEAR(g.right.contact_angle, kDelta, 1e-16);
    EXPECT_NEAR(g.roll, kRollSlope * y, 1e-17);
    EXPECT_NEAR(g.roll_slope, kRollSlope, 1e-12);
    // Second derivative of a line: the roll values are ~1e-4 rad, so round-off in the
    // (v_i - v_i+1 + h m) terms over h^2 = 2.5e-7 stays below ~1e-12.
    EXPECT_NEAR(g.roll_curvature, 0.0, 1e-9);
  }
}

TEST(ContactTableInterpolation, NominalValuesAreThoseAtTheCentre) {
  const ContactTable table(conical_table());
  EXPECT_NEAR(table.nominal_rolling_radius(), kR0, 1e-15);
  EXPECT_NEAR(table.nominal_contact_angle(), kDelta, 1e-16);
  EXPECT_DOUBLE_EQ(table.y_min(), -0.01);
  EXPECT_NEAR(table.y_max(), 0.01, 1e-15);
}

TEST(ContactTableInterpolation, EachWheelUsesItsOwnExcursion) {
  // Left at y_L = 0.002, right at y_R = -0.003: r_L = r0 + 1e-4, r_R = r0 + 1.5e-4,
  // roll = mean of the two = k (0.002 - 0.003)/2.
  const ContactTable table(conical_table());
  ContactGeometry g;
  ASSERT_TRUE(table.evaluate(0.002, -0.003, g));
  EXPECT_NEAR(g.left.rolling_radius, kR0 + 1e-4, 1e-15);
  EXPECT_NEAR(g.right.rolling_radius, kR0 + 1.5e-4, 1e-15);
  EXPECT_NEAR(g.roll, kRollSlope * (-0.0005), 1e-17);
  EXPECT_NEAR(g.roll_slope, kRollSlope, 1e-12);
}

TEST(ContactTableInterpolation, ReturnsFalseOutsideTheTableAndLeavesTheOutputAlone) {
  const ContactTable table(conical_table());
  ContactGeometry g;
  g.roll = 123.0;
  g.left.rolling_radius = -7.0;
  for (double y : {0.01 + 1e-9, -0.01 - 1e-9, 0.5, -1.0,
                   std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(table.evaluate(y, g)) << "y = " << y;
    EXPECT_EQ(g.roll, 123.0);
    EXPECT_EQ(g.left.rolling_radius, -7.0);
  }
  // Two-excursion form: one wheel off the table is enough to fail.
  EXPECT_FALSE(table.evaluate(0.0, 0.02, g));
  EXPECT_FALSE(table.evaluate(-0.02, 0.0, g));
  EXPECT_EQ(g.roll, 123.0);
}

ContactTableData flanging_table() {
  // Contact angle steps from the tread (0.05 rad) to a flank (1.2 rad = 69 deg) at
  // y = +4 mm on the left wheel (row 28) and at y = -4 mm on the right wheel (row 12).
  ContactTableData d = conical_table();
  for (int i = 0; i < kRows; ++i) {
    if (i >= 28) d.delta_left[i] = 1.2;
    if (i <= 12) d.delta_right[i] = 1.2;
  }
  return d;
}

TEST(ContactTableFlange, OnsetIsTheFirstRowAboveTheFlangeAngle) {
  const ContactTable table(flanging_table());
  EXPECT_DOUBLE_EQ(table.flange_onset_left(), grid_y(28));
  EXPECT_DOUBLE_EQ(table.flange_onset_right(), grid_y(12));
  EXPECT_NEAR(table.flange_onset_left(), 0.004, 1e-15);
  EXPECT_NEAR(table.flange_onset_right(), -0.004, 1e-15);
  ContactGeometry g;
  ASSERT_TRUE(table.evaluate(0.006, g));
  EXPECT_TRUE(table.on_flange(g.left));
  EXPECT_FALSE(table.on_flange(g.right));
  ASSERT_TRUE(table.evaluate(0.0, g));
  EXPECT_FALSE(table.on_flange(g.left));
  EXPECT_FALSE(table.on_flange(g.right));
}

TEST(ContactTableFlange, NoOnsetWhenTheAngleStaysBelowTheThreshold) {
  const ContactTable cone(conical_table());
  EXPECT_EQ(cone.flange_onset_left(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(cone.flange_onset_right(), -std::numeric_limits<double>::infinity());
  // A threshold above the 1.2 rad flank also finds none.
  const ContactTable high(flanging_table(), 1.3);
  EXPECT_EQ(high.flange_onset_left(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(high.flange_onset_right(), -std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(high.flange_angle(), 1.3);
}

TEST(ContactTableFlange, InterpolationDoesNotOvershootAStep) {
  // Monotone Hermite slopes: between rows 27 and 28 the angle stays within [0.05, 1.2],
  // and it is constant on either side of the step cell.
  const ContactTable table(flanging_table());
  double previous = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double y = 0.0 + 0.008 * k / 400.0;
    ContactGeometry g;
    ASSERT_TRUE(table.evaluate(y, g));
    EXPECT_GE(g.left.contact_angle, kDelta - 1e-15);
    EXPECT_LE(g.left.contact_angle, 1.2 + 1e-15);
    EXPECT_GE(g.left.contact_angle, previous - 1e-15);  // monotone data, monotone result
    previous = g.left.contact_angle;
    if (y < grid_y(27) - 1e-12) {
      EXPECT_NEAR(g.left.contact_angle, kDelta, 1e-15);
    }
    if (y > grid_y(28) + 1e-12) {
      EXPECT_NEAR(g.left.contact_angle, 1.2, 1e-15);
    }
  }
}

TEST(ContactTableValidation, AcceptsTheConicalTable) {
  std::string why;
  EXPECT_TRUE(conical_table().IsValid(&why)) << why;
}

void expect_rejected(const ContactTableData& d, const char* what) {
  SCOPED_TRACE(what);
  std::string why;
  EXPECT_FALSE(d.IsValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(ContactTable{d}, std::invalid_argument);
}

TEST(ContactTableValidation, RejectsANonUniformGrid) {
  ContactTableData d = conical_table();
  d.y[5] += 0.01 * kH;  // 1 % of a step, far above the 1e-6 h tolerance
  expect_rejected(d, "non-uniform");
}

TEST(ContactTableValidation, RejectsNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ContactTableData a = conical_table();
  a.r_left[7] = nan;
  expect_rejected(a, "NaN radius");
  ContactTableData b = conical_table();
  b.roll[30] = std::numeric_limits<double>::infinity();
  expect_rejected(b, "infinite roll");
  ContactTableData c = conical_table();
  c.delta_right[0] = nan;
  expect_rejected(c, "NaN angle in the first row");
}

TEST(ContactTableValidation, RejectsSlopesThatOverflowTheStep) {
  // Finite values 1e300 apart on a 1e-10 m step: the Hermite slopes were infinite and
  // every interpolated value NaN.
  ContactTableData d = conical_table();
  for (double& y : d.y) y *= 1e-8;
  d.roll[20] = 1e300;
  expect_rejected(d, "overflowing slope");
}

TEST(ContactTableValidation, RejectsNonFiniteExcursions) {
  // An interior NaN in y: the uniform-spacing test |y_i - (y_0 + h i)| > 1e-6 h is false
  // for NaN, so only an explicit finiteness check on y can catch it.
  ContactTableData a = conical_table();
  a.y[10] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(a, "NaN excursion");
  // An infinite last excursion makes h = inf; then |y_i - (y_0 + inf i)| > 1e-6 inf is
  // inf > inf (false) and y_0 + inf * 0 is NaN: the spacing test passes again, and the
  // table would map every y to row 0.
  ContactTableData b = conical_table();
  b.y.back() = std::numeric_limits<double>::infinity();
  expect_rejected(b, "infinite last excursion");
}

TEST(ContactTableValidation, RejectsNonPositiveRadius) {
  ContactTableData a = conical_table();
  a.r_right[3] = 0.0;
  expect_rejected(a, "zero radius");
  ContactTableData b = conical_table();
  b.r_left[40] = -0.4;
  expect_rejected(b, "negative radius");
}

TEST(ContactTableValidation, RejectsTooFewRowsAndRaggedColumns) {
  ContactTableData d;
  for (double y : {-0.001, 0.0, 0.001}) {
    d.y.push_back(y);
    d.r_left.push_back(kR0);
    d.r_right.push_back(kR0);
    d.delta_left.push_back(kDelta);
    d.delta_right.push_back(kDelta);
    d.roll.push_back(0.0);
  }
  expect_rejected(d, "three rows");
  ContactTableData e = conical_table();
  e.roll.pop_back();
  expect_rejected(e, "ragged");
}

TEST(ContactTableValidation, RejectsTablesNotSpanningTheCentreOrDecreasing) {
  ContactTableData a = conical_table();
  for (double& y : a.y) y += 0.02;  // 0.01 .. 0.03
  expect_rejected(a, "one-sided");
  ContactTableData b = conical_table();
  std::reverse(b.y.begin(), b.y.end());
  expect_rejected(b, "decreasing");
}

TEST(ContactTableInterpolation, QuadraticRollSlopeIsTwoCYWithinTheSplineError) {
  // roll = c y^2. Secants d_i = c (y_i + y_i+1); the Fritsch-Carlson node slope is the
  // harmonic mean 2 d_{i-1} d_i / (d_{i-1} + d_i) = 2 c y_i - c h^2 / (2 y_i) (and exactly 0
  // at y = 0, where the secants change sign). The Hermite slope inside a cell is the exact
  // 2 c y plus e_i H10'(t) + e_i+1 H11'(t) with e the node-slope errors, and
  // |H10'| + |H11'| <= 1 on [0, 1], so
  //   |roll_slope - 2 c y| <= max |e| <= c h^2 / (2 max(|y| - h, h))
  // (the cells next to y = 0 have e = 0 and c h / 2). The end cells use one-sided slopes
  // (error c h) and are excluded. Values: |roll - c y^2| <= h (|H10| + |H11|) max|e| with
  // |H10|, |H11| <= 4/27.
  const double c = 2.0;  // rad/m^2
  ContactTableData d = conical_table();
  for (int i = 0; i < kRows; ++i) d.roll[i] = c * d.y[i] * d.y[i];
  const ContactTable table(d);
  for (int k = 0; k <= 360; ++k) {
    const double y = -0.0095 + 0.019 * k / 360.0;  // interior cells only
    ContactGeometry g;
    ASSERT_TRUE(table.evaluate(y, g));
    const double bound = c * kH * kH / (2.0 * std::max(std::abs(y) - kH, kH));
    EXPECT_NEAR(g.roll_slope, 2.0 * c * y, bound + 1e-12) << "y = " << y;
    EXPECT_NEAR(g.roll, c * y * y, kH * 8.0 / 27.0 * bound + 1e-16) << "y = " << y;
  }
  // Far from the centre the relative slope error h^2/(4 y^2) is small: at y = 9 mm it is
  // below 0.1 %.
  ContactGeometry g;
  ASSERT_TRUE(table.evaluate(0.009, g));
  EXPECT_NEAR(g.roll_slope / (2.0 * c * 0.009), 1.0, 1e-3);
}

}  // namespace
}  // namespace truckopt
