// Placing profiles on the track (model/contact/placement.cpp), on synthetic outlines whose
// placement follows by hand.
#include "contact/placement.hpp"

#include "contact/contact_geometry_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace truckopt {
namespace {

// A rail outline going round the head as rail files do: up the gauge face (a vertical
// line at y = -0.036), over a circular crown of radius 0.3 m whose top is z = 0 at y = 0,
// and down the field face; the gauge face is on the -y side.
ProfilePoints rail_outline() {
  ProfilePoints p;
  p.name = "synthetic rail";
  const double half = 0.036, rho = 0.3;
  const double z_edge = -rho + std::sqrt(rho * rho - half * half);
  for (int i = 0; i <= 20; ++i) {  // gauge face, bottom to top
    p.y.push_back(-half);
    p.z.push_back(-0.04 + (z_edge + 0.04) * i / 20.0 - (i == 20 ? 1e-9 : 0.0));
  }
  for (int i = 1; i < 400; ++i) {  // crown
    const double y = -half + 2 * half * i / 400.0;
    p.y.push_back(y);
    p.z.push_back(-rho + std::sqrt(rho * rho - y * y));
  }
  for (int i = 0; i <= 20; ++i) {  // field face, top to bottom
    p.y.push_back(half);
    p.z.push_back(z_edge - (-0.04 - z_edge) * -i / 20.0);
  }
  return p;
}

TEST(PlaceRail, PutsTheGaugePointAtHalfTheGaugeAndTheTopAtZero) {
  WheelsetPlacement pl = WheelsetPlacement::manchester_benchmark();
  pl.rail_cant = 0.0;
  const Profile r = place_rail(rail_outline(), GaugeSide::negative_y, pl);
  // Without cant the top stays the crown's top; the crown drops 14 mm at
  // |y| = sqrt(0.3^2 - 0.286^2) = 0.0906 m > 0.036, so the 14 mm gauge point is on the
  // vertical face at y = -0.036, which must land at 0.7175.
  EXPECT_NEAR(r.height(0.7175 + 0.036), 0.0, 1e-9);
  EXPECT_NEAR(r.y_min(), 0.7175, 1e-9);
  // Mirrored outline with the gauge side declared positive: the same placed rail.
  ProfilePoints m = rail_outline();
  for (double& y : m.y) y = -y;
  const Profile rm = place_rail(m, GaugeSide::positive_y, pl);
  EXPECT_NEAR(rm.height(0.75), r.height(0.75), 1e-9);
}

TEST(PlaceRail, CantTiltsTheTopTowardTheTrackCentre) {
  WheelsetPlacement pl = WheelsetPlacement::manchester_benchmark();  // 1:40
  const Profile r = place_rail(rail_outline(), GaugeSide::negative_y, pl);
  // Turned counter-clockwise by 1/40 rad, the crown's highest point moves toward +y (the
  // field side) by rho * sin(cant) = 0.3 * 0.025 = 7.5 mm from the crown centre, and the
  // surface there is level; on the gauge side of it the surface falls toward the centre.
  double y_top = r.y_min(), z_top = -1;
  for (double y = r.y_min(); y < r.y_max(); y += 1e-5)
    if (r.height(y) > z_top) { z_top = r.height(y); y_top = y; }
  const double centre = 0.7175 + 0.036;  // approximately: the face moved a little with the cant
  EXPECT_NEAR(y_top - centre, 0.3 * std::sin(std::atan(1.0 / 40)), 1.5e-3);
  EXPECT_NEAR(z_top, 0.0, 1e-8);  // the spline may rise a few nm between points
  EXPECT_GT(r.slope(y_top - 0.01), 0.0);
}

// A wheel outline in file coordinates (z up, so the flange is the lowest part): a 1:20 cone
// whose radius falls toward the field side (+y), z = 0.05 y, from the field side to the
// flange root at y = -0.035; a 70 deg flank down to the flange tip 28 mm deep at
// y = -0.045 (so z = 0.05 * -0.035 - tan70 * 0.01 = -0.02922 there: the tip is set at
// -0.028 by starting the flank lower); then the back of the flange rising to the flange
// back at y = -0.07.
ProfilePoints wheel_outline() {
  ProfilePoints p;
  p.name = "synthetic wheel";
  const double y_root = -0.035, y_tip = -0.045, z_root = 0.05 * y_root, z_tip = -0.028;
  const double flank = (z_root - z_tip) / (y_root - y_tip);  // rises toward the tread
  for (int i = 0; i <= 300; ++i) {
    const double y = -0.07 + 0.13 * i / 300.0;
    double z;
    if (y >= y_root) z = 0.05 * y;
    else if (y >= y_tip) z = z_tip + flank * (y - y_tip);
    else z = z_tip + 0.5 * (y_tip - y);  // back of the flange, rising to the back face
    p.y.push_back(y);
    p.z.push_back(z);
  }
  return p;
}

TEST(PlaceWheel, PutsTheTapeCircleAtItsDistanceFromTheFlangeBackWithTheNominalRadius) {
  const WheelsetPlacement pl = WheelsetPlacement::manchester_benchmark();
  const ProfilePoints w = wheel_outline();
  const Profile R = place_wheel(w, pl);
  // Flange back at y = -0.07 -> y_w = 0.68; tape circle 70 mm toward the tread: file y = 0,
  // y_w = 0.75, radius 0.46. The cone makes R fall outward by 1:20.
  EXPECT_NEAR(R.height(0.75), 0.46, 1e-9);
  EXPECT_NEAR(R.slope(0.77), -0.05, 1e-9);
  // The flange tip (the lowest point, about 28 mm below the tape circle's z = 0) is the
  // largest radius, and nothing of the flange's back is kept.
  const double z_low = *std::min_element(w.z.begin(), w.z.end());
  double r_max = 0;
  for (double y = R.y_min(); y < R.y_max(); y += 1e-5) r_max = std::max(r_max, R.height(y));
  EXPECT_NEAR(r_max, 0.46 - z_low, 2e-5);  // the spline overshoots the V of the tip a little
  EXPECT_NEAR(R.height(R.y_min()), 0.46 - z_low, 1e-9);
  EXPECT_LT(R.y_min(), 0.72);
}

TEST(PlaceWheel, IsIndependentOfTheFileOrientation) {
  const WheelsetPlacement pl = WheelsetPlacement::manchester_benchmark();
  ProfilePoints m = wheel_outline();
  for (double& y : m.y) y = -y;  // the same wheel, flange toward +y in its file
  const Profile a = place_wheel(wheel_outline(), pl), b = place_wheel(m, pl);
  for (double y : {0.70, 0.75, 0.80}) EXPECT_NEAR(a.height(y), b.height(y), 1e-12);
}

TEST(Placement, RejectsImpossibleValues) {
  WheelsetPlacement pl = WheelsetPlacement::north_american_freight();
  pl.back_to_back = pl.track_gauge + 0.1;
  EXPECT_THROW(place_wheel(wheel_outline(), pl), std::invalid_argument);
  std::string why;
  EXPECT_FALSE(pl.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

TEST(Placement, RejectsNonFiniteDimensions) {
  // An infinite gauge passed every comparison and placed the rail at infinity.
  for (double WheelsetPlacement::*field :
       {&WheelsetPlacement::track_gauge, &WheelsetPlacement::gauge_depth, &WheelsetPlacement::tape_circle_distance,
        &WheelsetPlacement::nominal_rolling_radius}) {
    WheelsetPlacement pl = WheelsetPlacement::north_american_freight();
    pl.*field = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(pl.IsValid(nullptr));
    EXPECT_THROW(place_rail(rail_outline(), GaugeSide::negative_y, pl), ContactGeometryError);
  }
}

}  // namespace
}  // namespace truckopt
