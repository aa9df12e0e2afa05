// Tests of model/rigid_contact.cpp: rigid contact of the analytic new wheel on the new
// rail head (profiles.hpp defaults), checked against the closed form of a 1:20 cone on a
// crowned rail head.
//
// Set-up: the tape line is placed where the rail crown has the slope of the cone,
//   y_tape = gauge face + head width / 2 - R_crown sin(atan(taper)),
// so that the centred wheelset touches exactly at the tape line (the cone line z = -r0 +
// taper (y - y_tape) is tangent to the crown arc there), and the flank is placed for a
// flangeway clearance of 3/8 in at 5/8 in below the top of rail.
//
// Note on the flange: a rigid wheelset's lateral shift peaks (a fold) when the flange
// contact angle reaches ~atan(2a/r) ~ 72 deg, before the 75 deg flank is reached, so the
// table ends in the throat (FlangeContactStopsAtTheRollFold derives and checks this).
#include "contact/rigid_contact.hpp"

#include "contact/profile.hpp"
#include "contact/profiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace truckopt {
namespace {

constexpr double kInch = 0.0254;
constexpr double kPi = 3.14159265358979323846;
constexpr double kProfileSpacing = 1e-5;  // m: the contact point snaps to rail samples, so
                                          // radii are good to taper * spacing = 5e-7 m

class RigidContact : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rail_shape_ = NewRailShape{};
    wheel_shape_ = NewWheelShape{};
    wheel_shape_.tape_line_position = rail_shape_.gauge_face_position +
                                      rail_shape_.head_width / 2 -
                                      rail_shape_.crown_radius * std::sin(std::atan(wheel_shape_.taper));
    wheel_shape_.flank_position =
        flank_position_for_clearance(wheel_shape_, rail_shape_, 0.375 * kInch, 0.625 * kInch);
    wheel_.emplace(wheel_shape_);
    rail_.emplace(rail_shape_);
  }
  // One contact solution, the roll sought near `roll_guess`; fails the test if none.
  static RigidContactPoint solve(double shift, double roll_guess = 0.0) {
    const std::optional<RigidContactPoint> p =
        solve_rigid_contact_at(*wheel_, *rail_, shift, roll_guess);
    EXPECT_TRUE(p.has_value()) << "no contact solution at shift " << shift;
    return p.value_or(RigidContactPoint{});
  }
  static double r_top() { return wheel_shape_.tape_line_radius + wheel_shape_.flange_height; }
  static NewWheelShape wheel_shape_;
  static NewRailShape rail_shape_;
  static std::optional<NewWheelProfile> wheel_;
  static std::optional<NewRailProfile> rail_;
};
NewWheelShape RigidContact::wheel_shape_;
NewRailShape RigidContact::rail_shape_;
std::optional<NewWheelProfile> RigidContact::wheel_;
std::optional<NewRailProfile> RigidContact::rail_;

TEST_F(RigidContact, CentredWheelsetTouchesAtTheTapeLine) {
  // Tangency at the tape line: r = r0 = 0.4572 m; contact angle = cone slope atan(0.05) =
  // 0.0499584 rad on both wheels; roll 0 by symmetry.
  const RigidContactPoint p = solve(0.0);
  const double r0 = wheel_shape_.tape_line_radius;
  const double delta0 = std::atan(wheel_shape_.taper);
  EXPECT_NEAR(p.left.rolling_radius, r0, 1e-6);
  EXPECT_NEAR(p.right.rolling_radius, r0, 1e-6);
  EXPECT_NEAR(p.left.contact_angle, delta0, 1e-4);
  EXPECT_NEAR(p.right.contact_angle, delta0, 1e-4);
  EXPECT_NEAR(p.roll, 0.0, 1e-12);
  // The contact points are the tape lines, at +-y_tape on the wheelset (radius error
  // 1e-6 m = taper * 2e-5 m of position).
  EXPECT_NEAR(p.y_w_left, wheel_shape_.tape_line_position, 2e-5);
  EXPECT_NEAR(p.y_w_right, -wheel_shape_.tape_line_position, 2e-5);
}

TEST_F(RigidContact, MirroredShiftsGiveMirroredContacts) {
  // Shifts on the tread (<= 5.5 mm) and in the throat (6.5, 8 mm), all before the fold
  // that ends the physical branch near 8.09 mm (see FlangeContactStopsAtTheRollFold).
  for (double y : {0.5e-3, 2e-3, 5e-3, 6.5e-3, 8e-3}) {
    SCOPED_TRACE("shift = " + std::to_string(y));
    const RigidContactPoint a = solve(y);
    const RigidContactPoint b = solve(-y);
    EXPECT_NEAR(b.left.rolling_radius, a.right.rolling_radius, 1e-9);
    EXPECT_NEAR(b.right.rolling_radius, a.left.rolling_radius, 1e-9);
    EXPECT_NEAR(b.left.contact_angle, a.right.contact_angle, 1e-7);
    EXPECT_NEAR(b.right.contact_angle, a.left.contact_angle, 1e-7);
    EXPECT_NEAR(b.roll, -a.roll, 1e-10);
    EXPECT_NEAR(b.y_w_left, -a.y_w_right, 1e-7);
    EXPECT_NEAR(b.y_w_right, -a.y_w_left, 1e-7);
  }
}

TEST_F(RigidContact, RollAndLeftRadiusGrowWithShiftTowardTheLeft) {
  // Moving left puts the left wheel on a larger radius and the right on a smaller one;
  // the left end of the axle rises: roll (positive left side up) increases. Up to 8 mm,
  // through the jump from tread to throat contact, following the branch with the
  // previous roll as the guess.
  RigidContactPoint previous = solve(0.0);
  for (int i = 1; i <= 32; ++i) {
    const double y = 0.25e-3 * i;
    SCOPED_TRACE("shift = " + std::to_string(y));
    const RigidContactPoint p = solve(y, previous.roll);
    EXPECT_GT(p.roll, previous.roll);
    EXPECT_GT(p.left.rolling_radius, previous.left.rolling_radius);
    EXPECT_LT(p.right.rolling_radius, previous.right.rolling_radius);
    EXPECT_GE(p.left.contact_angle, previous.left.contact_angle - 1e-9);
    previous = p;
  }
}

TEST_F(RigidContact, SmallShiftsFollowTheConeOnCrownClosedForm) {
  // Cone of slope lambda on a crown of radius Rc, small angles. Rolling the wheelset by phi
  // (i) swings each wheel's contact sideways by r0 phi (the wheel point at depth r0 below the
  // axle) and (ii) tilts the cone, moving the tangency on the crown by Rc phi; the contact
  // slides across the wheel by s + (r0 + Rc) phi, so
  //   r_L - r_R = 2 lambda (s + (r0 + Rc) phi).
  // Both contacts stay in touch when (y_wL + y_wR) phi - (r_L - r_R) = z_L - z_R
  //   = -2 lambda Rc phi (the crown height at the moved tangency), so
  //   phi = (r_L - r_R) / (2 (T + lambda Rc)),  T = tape-line position,
  // and eliminating phi:
  //   r_L - r_R = 2 lambda s / (1 - lambda (r0 + Rc) / (T + lambda Rc))  (= 1.0494 * 2 lambda s).
  // The rolling-radius difference is thus ~5 % above the bare cone's 2 lambda s (a 5 %
  // band around 2 lambda s fails at s = 1 mm: 1.052). Sampling: contacts snap to the
  // rail samples (1e-5 m), +-lambda * 0.5e-5 per wheel, so 2 lambda spacing bounds the
  // error in r_L - r_R; second-order terms in lambda and phi add < 0.5 %.
  const double lambda = wheel_shape_.taper, r0 = wheel_shape_.tape_line_radius;
  const double Rc = rail_shape_.crown_radius, T = wheel_shape_.tape_line_position;
  const double gain = 1.0 / (1.0 - lambda * (r0 + Rc) / (T + lambda * Rc));
  EXPECT_NEAR(gain, 1.0494, 1e-4);  // the hand value quoted above
  for (double y : {0.5e-3, 1e-3, 2e-3, 3e-3, 5e-3}) {
    SCOPED_TRACE("shift = " + std::to_string(y));
    const RigidContactPoint p = solve(y);
    const double dr = p.left.rolling_radius - p.right.rolling_radius;
    const double dr_closed = 2 * lambda * y * gain;
    EXPECT_NEAR(dr, dr_closed, 0.005 * dr_closed + 2 * lambda * kProfileSpacing);
    EXPECT_NEAR(p.roll, dr / (2 * (T + lambda * Rc)), 0.005 * p.roll + 1e-9);
    // Still on the cone: both contact angles are the taper angle.
    EXPECT_NEAR(p.left.contact_angle, std::atan(lambda), 1e-4);
    EXPECT_NEAR(p.right.contact_angle, std::atan(lambda), 1e-4);
  }
}

TEST_F(RigidContact, FlangeContactStopsAtTheRollFold) {
  // With the left wheel in flange/throat contact, the axle's lateral shift s and its roll
  // phi move together along ds/dphi = (a_L + a_R - r_L tan d_L - r_R tan d_R) /
  // (tan d_L + tan d_R), from the two vertical-gap constraints (a = lateral position of a
  // contact on the wheelset; rolling swings the flange r dphi into the rail while the lift
  // a dphi opens it by a dphi / tan d). s therefore peaks (a fold) when
  //   tan d_L = (a_L + a_R - r_R tan d_R) / r_L  (~ 2a / r ~ 3.1, i.e. ~72 deg),
  // which is below the 75 deg flank (tan 75 = 3.73): the rigid table cannot reach the flank.
  // Walk out in 0.25 mm steps, then bisect the last interval for the end of the branch.
  double lo = 0.0, roll_lo = 0.0, roll_prev = 0.0;
  RigidContactPoint last = solve(0.0);
  for (int i = 1; i <= 80; ++i) {
    const double y = 0.25e-3 * i;
    const std::optional<RigidContactPoint> p =
        solve_rigid_contact_at(*wheel_, *rail_, y, 2 * roll_lo - roll_prev, 2e-3);
    if (!p) break;
    roll_prev = roll_lo;
    roll_lo = p->roll;
    lo = y;
    last = *p;
  }
  ASSERT_LT(lo, 0.375 * kInch);  // the branch ends inside the flangeway clearance
  double hi = lo + 0.25e-3;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    const std::optional<RigidContactPoint> p =
        solve_rigid_contact_at(*wheel_, *rail_, mid, roll_lo, 2e-3);
    if (p) {
      lo = mid;
      roll_lo = p->roll;
      last = *p;
    } else {
      hi = mid;
    }
  }
  const double a_l = last.y_w_left, a_r = -last.y_w_right;
  const double fold = std::atan((a_l + a_r - last.right.rolling_radius *
                                                 std::tan(last.right.contact_angle)) /
                                last.left.rolling_radius);
  // Near a fold d_L rises like sqrt(s_fold - s); 30 bisections leave it within ~2 deg.
  EXPECT_NEAR(last.left.contact_angle, fold, 2.0 * kPi / 180.0);
  EXPECT_LT(fold, wheel_shape_.flange_angle);
  EXPECT_GT(last.left.contact_angle, 60.0 * kPi / 180.0);  // deep in the throat
  // Still below the flange top.
  EXPECT_LT(last.left.rolling_radius, r_top());
}

TEST_F(RigidContact, TableIsValidSpansZeroAndClimbsIntoTheThroat) {
  RigidContactOptions opt;
  opt.step = 2.5e-4;  // coarser than the default to keep the test fast
  const ContactTableData d = solve_rigid_contact(*wheel_, *rail_, opt).data;
  std::string why;
  ASSERT_TRUE(d.IsValid(&why)) << why;
  EXPECT_LT(d.y.front(), 0.0);
  EXPECT_GT(d.y.back(), 0.0);
  EXPECT_NEAR(d.y.front(), -d.y.back(), 1e-12);
  EXPECT_LE(d.y.back(), opt.max_shift + 1e-12);
  // Symmetric wheelset: row i and row n-1-i are mirror images.
  const std::size_t n = d.y.size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(d.r_left[i], d.r_right[n - 1 - i]);
    EXPECT_DOUBLE_EQ(d.delta_left[i], d.delta_right[n - 1 - i]);
    EXPECT_DOUBLE_EQ(d.roll[i], -d.roll[n - 1 - i]);
  }
  // The left contact leaves the 2.9 deg tread for the throat and climbs it, but stays
  // below the fold angle (~72 deg, see above) and hence below the 75 deg flank.
  const double max_delta = *std::max_element(d.delta_left.begin(), d.delta_left.end());
  EXPECT_GT(max_delta, 45.0 * kPi / 180.0);
  EXPECT_LT(max_delta, 72.5 * kPi / 180.0);
  // The table stops before the contact reaches the flange top (r0 + 1 in - margin).
  for (double r : d.r_left) EXPECT_LE(r, r_top() - opt.flange_top_margin + 1e-12);
  // It is accepted by ContactTable, and flange onset lies inside the flangeway clearance:
  // at a shift of 3/8 in the flank would already stand at the gauge face 5/8 in down, and
  // the tread tests above show cone contact up to 5 mm.
  const ContactTable table(d);
  EXPECT_GT(table.flange_onset_left(), 5e-3);
  EXPECT_LT(table.flange_onset_left(), 0.375 * kInch);
  EXPECT_NEAR(table.flange_onset_right(), -table.flange_onset_left(), 1e-12);
  EXPECT_NEAR(table.nominal_rolling_radius(), wheel_shape_.tape_line_radius, 1e-6);
  // The table ends where the physical branch does (at the roll fold, see
  // FlangeContactStopsAtTheRollFold), past the flange onset and inside the clearance.
  EXPECT_GT(d.y.back(), table.flange_onset_left());
  EXPECT_LT(d.y.back(), 0.375 * kInch);
}

TEST_F(RigidContact, BadTableOptionsThrow) {
  RigidContactOptions opt;
  opt.step = 0.0;
  EXPECT_THROW(solve_rigid_contact(*wheel_, *rail_, opt), std::invalid_argument);
  opt.step = 1e-3;
  opt.max_shift = 5e-4;
  EXPECT_THROW(solve_rigid_contact(*wheel_, *rail_, opt), std::invalid_argument);
}

// The analytic wheel as a spline through its points, with y and R scaled by `scale` (1000:
// a profile in millimetres read as metres) and shifted sideways by `dy` (m).
Profile sampled_wheel(const NewWheelProfile& w, double scale, double dy) {
  return Profile::sample([&](double y) { return scale * w.height((y - dy) / scale); },
                         scale * w.y_min() + dy, scale * w.y_max() + dy, scale * 1e-3, "sampled wheel");
}

template <class Rail>
void expect_geometry_error(const Profile& wheel, const Rail& rail, const std::string& what) {
  try {
    solve_rigid_contact(wheel, rail, RigidContactOptions{});
    FAIL() << "a table, where '" << what << "' was expected";
  } catch (const ContactGeometryError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST_F(RigidContact, AWheelInMillimetresReadAsMetresIsAGeometryErrorNotACrash) {
  expect_geometry_error(sampled_wheel(*wheel_, 1000.0, 0.0), *rail_, "length unit");
}

TEST_F(RigidContact, AWheelThatNeverMeetsTheRailIsAGeometryErrorNotACrash) {
  // Right size, placed half a metre outboard: no contact at the centred position.
  const Profile wheel = sampled_wheel(*wheel_, 1.0, 0.5);
  EXPECT_FALSE(solve_rigid_contact_at(wheel, *rail_, 0.0).has_value());
  expect_geometry_error(wheel, *rail_, "touches neither rail");
}

TEST_F(RigidContact, OptionsThatAskForEndlessWorkAreRefused) {
  const auto refused = [&](RigidContactOptions opt) {
    std::string why;
    EXPECT_FALSE(opt.IsValid(&why));
    EXPECT_THROW(solve_rigid_contact(*wheel_, *rail_, opt), ContactGeometryError) << why;
  };
  RigidContactOptions opt;
  opt.roll_window = std::nan("");  // the bracket widened for ever
  refused(opt);
  opt = {};
  opt.step = 1e-12;  // 2.5e10 rows: the row count overflowed an int
  refused(opt);
  opt = {};
  opt.max_shift = std::numeric_limits<double>::infinity();
  refused(opt);
  opt = {};
  opt.scan_step = 0.0;
  refused(opt);
  EXPECT_TRUE(RigidContactOptions{}.IsValid(nullptr));
  // A NaN window, with a guess far from the root, ends the search instead of widening the
  // bracket without end.
  EXPECT_FALSE(solve_rigid_contact_at(*wheel_, *rail_, 0.0, 0.1, std::nan("")).has_value());
}

}  // namespace
}  // namespace truckopt
