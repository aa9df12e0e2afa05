// Natural-spline profile curve (model/contact/profile.cpp).
#include "contact/profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace truckopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Expects `f` to throw ProfileError naming `point` and containing `text`.
template <class F>
void expect_profile_error(F f, std::size_t point, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no ProfileError thrown";
  } catch (const ProfileError& e) {
    EXPECT_EQ(e.point(), point) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(ProfileSpline, ReproducesAStraightLineExactlyOnUnevenSpacing) {
  const std::vector<double> y = {-0.05, -0.031, -0.002, 0.0, 0.0007, 0.019, 0.04};
  std::vector<double> z;
  for (double v : y) z.push_back(0.003 - 0.025 * v);  // a 1:40 cone
  const Profile p(y, z, "cone");
  for (double v = -0.06; v <= 0.05; v += 0.00037) {  // includes the linear extension
    EXPECT_NEAR(p.height(v), 0.003 - 0.025 * v, 1e-15) << v;
    EXPECT_NEAR(p.slope(v), -0.025, 1e-12) << v;
    EXPECT_NEAR(p.curvature(v), 0.0, 1e-10) << v;
  }
}

// Circle arcs z = R - sqrt(R^2 - y^2) (wheel tread radius, rail crown) sampled every
// 0.1 mm. Away from the ends, where the natural end condition z'' = 0 is wrong, the spline
// error is O(h^4 z'''') and far below 1e-10 m.
void expect_matches_circle(double radius, double half_width) {
  const auto circle = [radius](double y) { return radius - std::sqrt(radius * radius - y * y); };
  const Profile p = Profile::sample(circle, -half_width, half_width, 1e-4, "arc");
  const double margin = 2e-3;  // 20 intervals: the end error decays by ~0.27 per interval
  for (double y = -half_width + margin; y <= half_width - margin; y += 0.7e-5) {
    const double root = std::sqrt(radius * radius - y * y);
    EXPECT_NEAR(p.height(y), circle(y), 1e-10) << y;
    EXPECT_NEAR(p.slope(y), y / root, 1e-7) << y;
    const double curvature = radius * radius / (root * root * root);
    EXPECT_NEAR(p.curvature(y), curvature, 1e-3 * curvature) << y;
  }
}

TEST(ProfileSpline, MatchesATreadSizedCircleAwayFromTheEnds) { expect_matches_circle(0.46, 0.06); }
TEST(ProfileSpline, MatchesAGaugeCornerSizedCircleAwayFromTheEnds) {
  expect_matches_circle(0.013, 0.008);
}

TEST(ProfileSpline, PassesThroughThePointsAndExtendsLinearly) {
  const Profile p({0.0, 0.01, 0.025, 0.03, 0.05}, {0.0, 0.002, -0.001, 0.004, 0.0}, "zig");
  for (std::size_t i = 0; i < p.y().size(); ++i) EXPECT_NEAR(p.height(p.y()[i]), p.z()[i], 1e-17);
  EXPECT_DOUBLE_EQ(p.curvature(0.0), 0.0);  // natural end conditions
  EXPECT_DOUBLE_EQ(p.curvature(0.05), 0.0);
  const double s0 = p.slope(0.0), s1 = p.slope(0.05);
  EXPECT_NEAR(p.height(-0.02), -0.02 * s0, 1e-15);
  EXPECT_NEAR(p.height(0.08), 0.03 * s1, 1e-15);
  EXPECT_DOUBLE_EQ(p.slope(-1.0), s0);
  EXPECT_DOUBLE_EQ(p.slope(1.0), s1);
  EXPECT_EQ(p.curvature(-1.0), 0.0);
  // The slope is continuous where the data end (C1; C2 since z'' = 0 there).
  EXPECT_NEAR(p.slope(0.05 - 1e-9), s1, 1e-6);
  EXPECT_EQ(p.y_min(), 0.0);
  EXPECT_EQ(p.y_max(), 0.05);
  EXPECT_EQ(p.name(), "zig");
}

Profile sample_bump() {
  return Profile::sample([](double y) { return 0.002 * std::cos(40.0 * y) + 0.01 * y; }, -0.04,
                         0.03, 1e-3, "bump");
}

TEST(ProfileTransforms, MirroredTwiceIsTheOriginalAndMirrorsTheCurve) {
  const Profile p = sample_bump();
  const Profile m = p.mirrored();
  EXPECT_EQ(m.y_min(), -p.y_max());
  EXPECT_EQ(m.mirrored().y(), p.y());
  EXPECT_EQ(m.mirrored().z(), p.z());
  for (double y = -0.05; y <= 0.04; y += 0.00113) {
    EXPECT_NEAR(m.height(-y), p.height(y), 1e-15) << y;
    EXPECT_NEAR(m.slope(-y), -p.slope(y), 1e-12) << y;
    EXPECT_NEAR(m.curvature(-y), p.curvature(y), 1e-9) << y;
  }
}

TEST(ProfileTransforms, ShiftedMovesTheCurveAndShiftsBack) {
  const Profile p = sample_bump();
  const Profile s = p.shifted(0.7, -0.02);
  for (double y = -0.05; y <= 0.04; y += 0.00113) {
    EXPECT_NEAR(s.height(y + 0.7), p.height(y) - 0.02, 1e-13) << y;
    EXPECT_NEAR(s.slope(y + 0.7), p.slope(y), 1e-9) << y;
  }
  const Profile back = s.shifted(-0.7, 0.02);
  for (std::size_t i = 0; i < p.y().size(); ++i) {
    EXPECT_NEAR(back.y()[i], p.y()[i], 1e-15);
    EXPECT_NEAR(back.z()[i], p.z()[i], 1e-15);
  }
}

TEST(ProfileTransforms, RotatedRotatesThePointsAndRotatesBack) {
  const Profile p = sample_bump();
  const double a = 0.025;  // 1:40 cant
  const Profile r = p.rotated(a);
  for (std::size_t i = 0; i < p.y().size(); ++i) {
    EXPECT_NEAR(r.y()[i], std::cos(a) * p.y()[i] - std::sin(a) * p.z()[i], 1e-16);
    EXPECT_NEAR(r.z()[i], std::sin(a) * p.y()[i] + std::cos(a) * p.z()[i], 1e-16);
  }
  const Profile back = r.rotated(-a);
  for (std::size_t i = 0; i < p.y().size(); ++i) {
    EXPECT_NEAR(back.y()[i], p.y()[i], 1e-16);
    EXPECT_NEAR(back.z()[i], p.z()[i], 1e-16);
  }
  // A straight line rotated stays a straight line, with the rotated slope.
  const Profile line({0.0, 0.01, 0.02, 0.03}, {0.0, 0.0, 0.0, 0.0}, "flat");
  EXPECT_NEAR(line.rotated(a).slope(0.015), std::tan(a), 1e-14);
}

TEST(ProfileTransforms, RotatedHalfATurnReversesTheOrder) {
  const Profile p = Profile::sample([](double y) { return y * y; }, -0.02, 0.03, 1e-3, "cup");
  const Profile r = p.rotated(kPi);  // the cup upside down, y -> -y
  EXPECT_NEAR(r.y_min(), -0.03, 1e-15);
  EXPECT_NEAR(r.y_max(), 0.02, 1e-15);
  EXPECT_NEAR(r.height(0.01), -1e-4, 1e-9);
}

TEST(ProfileTransforms, RotatedPastAWallIsNoLongerAHeightFunction) {
  // A flange-like rise of 80 degrees: rotating by 15 degrees more makes it overhang.
  const double steep = std::tan(80.0 * kPi / 180.0);
  const Profile p({0.0, 0.01, 0.02, 0.021, 0.022}, {0.0, 0.0, 0.0, steep * 0.001, steep * 0.002},
                  "wall");
  expect_profile_error([&] { p.rotated(15.0 * kPi / 180.0); }, 4, "y must increase");
}

TEST(ProfileErrors, TooFewPoints) {
  expect_profile_error([] { Profile({0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}, "three"); }, 0,
                       "at least 4");
  expect_profile_error([] { Profile({}, {}, "none"); }, 0, "at least 4");
}

TEST(ProfileErrors, SizeMismatch) {
  expect_profile_error([] { Profile({0.0, 1.0, 2.0, 3.0}, {0.0, 0.0, 0.0}, "odd"); }, 0,
                       "3 z values");
}

TEST(ProfileErrors, NonFiniteCoordinateNamesThePoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_profile_error([&] { Profile({0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 0.0, nan, 0.0, 0.0}, "n"); },
                       3, "not finite");
  expect_profile_error([&] { Profile({0.0, 1.0, 2.0, 3.0, inf}, {0.0, 0.0, 0.0, 0.0, 0.0}, "i"); },
                       5, "not finite");
}

TEST(ProfileErrors, ASplineThatOverflowsNamesAPoint) {
  // Finite points 1e-300 m apart with heights 1 m apart: z'' overflowed to inf and every
  // height between the points was NaN.
  expect_profile_error([] { Profile({0.0, 1e-300, 2e-300, 3e-300}, {0.0, 1.0, 0.0, 1.0}, "tiny"); }, 2,
                       "overflows");
}

TEST(ProfileErrors, YGoingBackNamesTheFirstOffendingPoint) {
  // A zig-zag: point 4 goes back.
  expect_profile_error(
      [] { Profile({0.0, 1.0, 2.0, 1.5, 3.0, 2.5}, {0, 0, 0, 0, 0, 0}, "zig"); }, 4,
      "y must increase (the profile must be a height function: no overhang or self-crossing)");
  // A vertical wall: point 3 repeats y.
  expect_profile_error([] { Profile({0.0, 1.0, 1.0, 2.0}, {0, 0, 1, 1}, "wall"); }, 3,
                       "height function");
  // Wholly decreasing: point 2 is already wrong (reversing is the reader's decision).
  expect_profile_error([] { Profile({3.0, 2.0, 1.0, 0.0}, {0, 0, 0, 0}, "down"); }, 2,
                       "y must increase");
}

TEST(ProfileErrors, SampleRejectsABadRange) {
  const auto flat = [](double) { return 0.0; };
  EXPECT_THROW(Profile::sample(flat, 0.01, 0.0, 1e-3, "backwards"), ProfileError);
  EXPECT_THROW(Profile::sample(flat, 0.0, 0.01, 0.0, "zero step"), ProfileError);
  EXPECT_THROW(Profile::sample(flat, 0.0, 0.01, -1e-3, "negative step"), ProfileError);
  expect_profile_error(
      // 1/64 m in steps of 1/512 m: 9 points at y = i/512 exactly; points 4.. are NaN.
      [] { Profile::sample([](double y) { return y > 0.0055 ? std::nan("") : 0.0; }, 0.0,
                           1.0 / 64, 1.0 / 512, "hole"); },
      4, "not finite");
  // A coarse spacing still gives enough points for a cubic.
  EXPECT_EQ(Profile::sample(flat, 0.0, 0.01, 1.0, "coarse").y().size(), Profile::kMinPoints);
}

}  // namespace
}  // namespace truckopt
