// Tests of model/contact/elastic_geometry.cpp: the gap minima (contact patches) of a wheel
// on its own rail, against a cone on a circular crown in closed form, the scan of all
// minima, and, with very stiff steel, the rigid contact table of the same profiles.
#include "support/cone_on_crown.hpp"
#include "contact/elastic_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "contact/elastic_wheelset.hpp"
#include "contact/profiles.hpp"
#include "contact/rigid_contact.hpp"
#include "support/thesis_cars.hpp"
#include "track.hpp"

namespace truckopt {
namespace {

using testing::kDegree;
using testing::kInch;

const ElasticConstants kSteel{2.1e11, 0.28};

ElasticContactOptions options(const ElasticConstants& steel = kSteel) {
  ElasticContactOptions o;
  o.steel = steel;
  return o;
}

// The new freight wheel on new rail of design/catalog/baseline.yaml, set up as
// design/input/contact_source.cpp (new_freight_pair) sets it up from the case values.
struct Pair {
  NewWheelShape wheel;
  NewRailShape rail;
};
Pair baseline_pair() {
  Pair p;
  p.rail.gauge_face_position = 0.5 * 56.5 * kInch;  // track_gauge "56.5 in"
  p.rail.head_width = 2.9375 * kInch;
  p.rail.crown_radius = 10.0 * kInch;
  p.rail.corner_radius = 0.5 * kInch;
  p.wheel.tape_line_radius = 18.0 * kInch;
  p.wheel.taper = 0.05;
  p.wheel.flange_angle = 75.0 * kDegree;
  p.wheel.flange_height = 1.0 * kInch;
  p.wheel.throat_radius = 0.75 * kInch;
  p.wheel.tape_line_position = p.rail.gauge_face_position + 0.5 * p.rail.head_width -
                               p.rail.crown_radius * std::sin(std::atan(p.wheel.taper));
  p.wheel.flank_position = flank_position_for_clearance(p.wheel, p.rail, 0.375 * kInch, 0.625 * kInch);
  return p;
}

const WheelRailSide& baseline_side() {
  static const WheelRailSide side = [] {
    const Pair p = baseline_pair();
    return WheelRailSide(NewWheelProfile(p.wheel), NewRailProfile(p.rail), options());
  }();
  return side;
}

using test_curves::Cone;
using test_curves::Crown;

TEST(ElasticGeometry, AConeOnACircularCrownTouchesWhereTheCrownsSlopeIsTheTaper) {
  const Cone w;
  const Crown r;
  const WheelRailSide side(w, r, options());
  WheelPatches out;
  ASSERT_EQ(side.find(0.0, 0.0, out), PatchSearch::ok);
  ASSERT_EQ(out.count, 1);
  const PatchGeometry& p = out.patch[0];
  const double delta = std::atan(w.taper);
  // Rail slope = taper: y - yc = -Rr sin(delta).
  const double y = r.yc - r.Rr * std::sin(delta);
  EXPECT_NEAR(p.rail_y, y, 1e-9);
  EXPECT_NEAR(p.wheel_y, y, 1e-9);  // centred, level: the same lateral position
  EXPECT_NEAR(p.angle, delta, 1e-9);
  EXPECT_NEAR(p.wheel_angle, delta, 1e-9);
  EXPECT_NEAR(p.rolling_radius, w.height(y), 1e-12);
  EXPECT_NEAR(p.gap, -w.height(y) - r.height(y), 1e-12);
  EXPECT_NEAR(p.lateral, y, 1e-12);
  // Relative curvatures: rolling cos(delta)/R (the cone's normal section), lateral 1/Rr
  // (the cone is straight across).
  const HertzShape h = hertz_shape(std::cos(delta) / w.height(y), 1.0 / r.Rr, kSteel);
  EXPECT_NEAR(p.hertz.rolling_axis, h.rolling_axis, 1e-6 * h.rolling_axis);
  EXPECT_NEAR(p.hertz.lateral_axis, h.lateral_axis, 1e-6 * h.lateral_axis);
  EXPECT_NEAR(p.hertz.compliance, h.compliance, 1e-6 * h.compliance);
  EXPECT_NEAR(p.hertz_stiffness, h.stiffness_constant(), 1e-6 * h.stiffness_constant());
  // Kalker's coefficients at the patch's own a/b.
  const KalkerCoefficients k = kalker_coefficients(h.rolling_axis / h.lateral_axis, 0.28);
  EXPECT_NEAR(p.kalker.c22, k.c22, 1e-6 * k.c22);
  // The gap's roll derivative: d/dphi of y_w sin(phi) - R cos(phi) - z(y_w cos + R sin)
  // at phi = 0 is y_w - z'(y) R.
  EXPECT_NEAR(p.gap_roll, y - w.taper * w.height(y), 1e-9);
}

TEST(ElasticGeometry, AShiftedConeStillTouchesWhereTheSlopesMatch) {
  // Shifting the wheelset moves the rail contact point nowhere (it is fixed by the slope)
  // and the wheel point by minus the shift.
  const Cone w;
  const Crown r;
  const WheelRailSide side(w, r, options());
  const double y = r.yc - r.Rr * std::sin(std::atan(w.taper));
  for (double shift : {-5e-3, -1e-3, 2e-3, 6e-3}) {
    WheelPatches out;
    ASSERT_EQ(side.find(shift, 0.0, out), PatchSearch::ok) << shift;
    ASSERT_EQ(out.count, 1) << shift;
    EXPECT_NEAR(out.patch[0].rail_y, y, 1e-9) << shift;
    EXPECT_NEAR(out.patch[0].wheel_y, y - shift, 1e-9) << shift;
  }
}

// The flange-most patch of a wheel (smallest y_w: the flange lies inboard) with a contact
// angle beyond 0.2 rad, or null.
const PatchGeometry* flange_patch(const WheelPatches& w) {
  for (int k = 0; k < w.count; ++k)
    if (w.patch[k].angle > 0.2) return &w.patch[k];
  return nullptr;
}
const PatchGeometry* tread_patch(const WheelPatches& w) {
  for (int k = w.count - 1; k >= 0; --k)
    if (w.patch[k].angle < 0.1) return &w.patch[k];
  return nullptr;
}

// A side read back from its bytes finds the same patches, whether it uses the table where
// it lies (the bytes kept) or copies it (bytes with nothing to keep them, gone at once).
TEST(ElasticGeometry, ASideReadFromItsBytesFindsTheSamePatches) {
  const WheelRailSide& built = baseline_side();
  const std::string bytes = built.to_bytes();
  const auto kept = WheelRailSide::from_bytes(SharedBytes::copy_of(bytes));
  std::shared_ptr<const WheelRailSide> copied;
  {
    std::string transient = bytes;
    copied = WheelRailSide::from_bytes(SharedBytes{transient, nullptr});
    transient.assign(transient.size(), '\0');
  }
  ASSERT_TRUE(kept && copied);
  for (double shift : {-8e-3, 0.0, 4e-3, 9e-3}) {
    WheelPatches a, b, c;
    ASSERT_EQ(built.find(shift, 2e-3, a), PatchSearch::ok) << shift;
    ASSERT_EQ(kept->find(shift, 2e-3, b), PatchSearch::ok) << shift;
    ASSERT_EQ(copied->find(shift, 2e-3, c), PatchSearch::ok) << shift;
    ASSERT_EQ(a.count, b.count);
    ASSERT_EQ(a.count, c.count);
    for (int k = 0; k < a.count; ++k) {
      EXPECT_EQ(a.patch[k].wheel_y, b.patch[k].wheel_y) << shift;
      EXPECT_EQ(a.patch[k].wheel_y, c.patch[k].wheel_y) << shift;
      EXPECT_EQ(a.patch[k].gap, c.patch[k].gap) << shift;
    }
  }
}

TEST(ElasticGeometry, TheBuiltInPairHasTwoPointContactFoundContinuously) {
  const WheelRailSide& side = baseline_side();
  const double dY = 1e-5;  // 0.01 mm
  double two_point_at = NAN, first_flange = NAN, max_jump = 0.0, max_residual = 0.0;
  bool had_flange = false;
  PatchGeometry last{};
  for (int i = 0; i <= 1200; ++i) {
    const double Y = dY * i;
    WheelPatches out;
    ASSERT_EQ(side.find(Y, 0.0, out), PatchSearch::ok) << Y;
    const PatchGeometry* f = flange_patch(out);
    const PatchGeometry* t = tread_patch(out);
    if (had_flange) {
      // Once within the gap window, the flange patch stays found...
      ASSERT_NE(f, nullptr) << "flange patch lost at shift " << Y;
      // ...and its gap is continuous: d gap / dY = -tan(angle) at fixed roll (the
      // envelope of the gap function), so what is left after that share is second order.
      const double jump = f->gap - last.gap;
      const double residual = jump + 0.5 * (std::tan(f->angle) + std::tan(last.angle)) * dY;
      max_jump = std::max(max_jump, std::abs(jump));
      max_residual = std::max(max_residual, std::abs(residual));
      EXPECT_LT(std::abs(residual), 1e-6) << "shift " << Y << " jump " << jump;
      EXPECT_LT(std::abs(jump), 1e-5 + std::tan(75.0 * kDegree) * dY) << Y;
    }
    if (f) {
      if (!had_flange) first_flange = Y;
      had_flange = true;
      last = *f;
    }
    if (f && t && std::isnan(two_point_at) && std::abs(f->gap - t->gap) < 1e-4) two_point_at = Y;
    if (!std::isnan(two_point_at) && Y > two_point_at + 1e-3) break;
  }
  std::printf("built-in pair, zero roll: flange patch followed from %.2f mm, tread and flange gaps "
              "within 0.1 mm at %.2f mm; largest gap step %.3g m, after its slope share %.3g m\n",
              1e3 * first_flange, 1e3 * two_point_at, max_jump, max_residual);
  ASSERT_FALSE(std::isnan(two_point_at)) << "no two-point contact up to 12 mm";
  EXPECT_GT(two_point_at, 0.0);
  EXPECT_LT(first_flange, two_point_at);
}

TEST(ElasticGeometry, FindAgreesWithTheFullScan) {
  const WheelRailSide& side = baseline_side();
  const double window = side.options().gap_window;
  int compared = 0, missed = 0;
  // Shifts to 8 mm: beyond, a roll of 10 mrad against the shift puts the flange's
  // contact at the wheel's end (no interior minimum), a state no run reaches.
  for (int i = -16; i <= 16; ++i) {
    const double Y = 0.5e-3 * i;
    for (double roll : {-0.01, -0.005, 0.0, 0.005, 0.01}) {
      WheelPatches out;
      const PatchSearch found_any = side.find(Y, roll, out);
      EXPECT_EQ(found_any, PatchSearch::ok) << "find() gives off_profile at shift " << Y << " roll " << roll;
      if (found_any != PatchSearch::ok) ++missed;
      const std::vector<PatchGeometry> all = side.scan(Y, roll);
      ASSERT_FALSE(all.empty());
      double lowest = all[0].gap;
      for (const PatchGeometry& p : all) lowest = std::min(lowest, p.gap);
      // Every patch found is a minimum of the scan, with the same geometry.
      for (int k = 0; k < out.count; ++k) {
        const PatchGeometry& p = out.patch[k];
        const auto near = std::find_if(all.begin(), all.end(), [&](const PatchGeometry& q) {
          return std::abs(q.wheel_y - p.wheel_y) < 1e-7;
        });
        if (near == all.end()) {
          // A minimum narrower than the scan's sampling: it must still be a local minimum of
          // the gap on the resampled profiles.
          const auto gap_at = [&](double yw) {
            const double c = std::cos(roll), s = std::sin(roll);
            const CurvePoint w = side.wheel().at(yw);
            return (yw * s - w.z * c) - side.rail().at(Y + yw * c + w.z * s).z;
          };
          EXPECT_LT(gap_at(p.wheel_y), gap_at(p.wheel_y - 1e-5)) << "at y_w " << p.wheel_y;
          EXPECT_LT(gap_at(p.wheel_y), gap_at(p.wheel_y + 1e-5)) << "at y_w " << p.wheel_y;
          ++compared;
          continue;
        }
        EXPECT_NEAR(near->gap, p.gap, 1e-9);
        ++compared;
      }
      // Every minimum of the scan clearly within the gap window is found.
      for (const PatchGeometry& q : all) {
        if (q.gap > lowest + window - 0.5e-3) continue;
        bool found = false;
        for (int k = 0; k < out.count; ++k) found = found || std::abs(out.patch[k].wheel_y - q.wheel_y) < 1e-7;
        if (!found) {
          ++missed;
          std::printf("missed: shift %+.1f mm roll %+.3f: scan minimum at y_w %.2f mm, %.3f mm above the "
                      "lowest\n", 1e3 * Y, roll, 1e3 * q.wheel_y, 1e3 * (q.gap - lowest));
        }
        EXPECT_TRUE(found) << "scan minimum at y_w " << q.wheel_y << " (gap " << q.gap - lowest
                           << " above the lowest) not found, shift " << Y << " roll " << roll;
      }
    }
  }
  std::printf("find vs scan: %d patches compared, %d scan minima missed\n", compared, missed);
  EXPECT_GT(compared, 150);
}

// Each patch's rates of motion (used to carry the seed table's minima to the query's shift
// and roll) are the difference quotients of the minimum's position, on tread and flange.
TEST(ElasticGeometry, APatchMovesWithShiftAndRollAtItsStatedRates) {
  const WheelRailSide& side = baseline_side();
  for (double Y : {0.0, 3e-3, 7.5e-3}) {
    WheelPatches at, up, down;
    const double roll = 1e-3, h = 1e-6;
    ASSERT_EQ(side.find(Y, roll, at), PatchSearch::ok);
    for (int k = 0; k < at.count; ++k) {
      const PatchGeometry& p = at.patch[k];
      auto nearest = [&](const WheelPatches& w) {
        double best = 1.0;
        for (int j = 0; j < w.count; ++j)
          if (std::abs(w.patch[j].wheel_y - p.wheel_y) < std::abs(best - p.wheel_y)) best = w.patch[j].wheel_y;
        return best;
      };
      ASSERT_EQ(side.find(Y, roll + h, up), PatchSearch::ok);
      ASSERT_EQ(side.find(Y, roll - h, down), PatchSearch::ok);
      const double per_roll = (nearest(up) - nearest(down)) / (2.0 * h);
      EXPECT_NEAR(p.per_roll, per_roll, 1e-3 * std::abs(per_roll) + 1e-4) << Y;
      ASSERT_EQ(side.find(Y + h, roll, up), PatchSearch::ok);
      ASSERT_EQ(side.find(Y - h, roll, down), PatchSearch::ok);
      const double per_shift = (nearest(up) - nearest(down)) / (2.0 * h);
      EXPECT_NEAR(p.per_shift, per_shift, 1e-3 * std::abs(per_shift) + 1e-4) << Y;
    }
  }
}

TEST(ElasticGeometry, StiffSteelGivesTheRigidContactTable) {
  const Pair pair = baseline_pair();
  const NewWheelProfile wheel(pair.wheel);
  const NewRailProfile rail(pair.rail);
  const WheelRailSide stiff(wheel, rail, options({2.1e15, 0.28}));  // 1e4 times steel
  RigidContactOptions ro;
  ro.step = 5e-5;
  ro.max_shift = 0.01;
  const RigidContactTable table = solve_rigid_contact(wheel, rail, ro);
  const int centre = static_cast<int>(table.data.y.size() / 2);
  ASSERT_NEAR(table.data.y[centre], 0.0, 1e-15);
  const double load = testing::baseline_vehicle().static_wheel_load(kGravity);
  for (int mm = -5; mm <= 5; ++mm) {  // the tread: flange contact begins near 5.6 mm
    const int i = centre + 20 * mm;  // rows 0.05 mm apart
    const double Y = table.data.y[i];
    ASSERT_NEAR(Y, 1e-3 * mm, 1e-12);
    ElasticWheelsetGeometry g;
    // Started from the rigid roll, as model/wheelset_contact.cpp starts it.
    ASSERT_EQ(elastic_reference(stiff, Y, Y, load, table.data.roll[i], g), PatchSearch::ok) << Y;
    const double roll = table.data.roll[i];
    const double slope = (table.data.roll[i + 1] - table.data.roll[i - 1]) / (2.0 * ro.step);
    EXPECT_NEAR(g.roll, roll, std::max(1e-6, 1e-3 * std::abs(roll))) << "shift " << Y;
    EXPECT_NEAR(g.roll_slope, slope, std::max(1e-6, 1e-3 * std::abs(slope))) << "shift " << Y;
    // The loaded (lowest) patch of each wheel is the table's contact.
    for (int w = 0; w < 2; ++w) {
      const WheelPatches& P = w == 0 ? g.left : g.right;
      ASSERT_GT(P.count, 0);
      const PatchGeometry* lowest = &P.patch[0];
      for (int k = 1; k < P.count; ++k)
        if (P.patch[k].gap < lowest->gap) lowest = &P.patch[k];
      const double r = w == 0 ? table.data.r_left[i] : table.data.r_right[i];
      const double d = w == 0 ? table.data.delta_left[i] : table.data.delta_right[i];
      EXPECT_NEAR(lowest->rolling_radius, r, 1e-6) << "shift " << Y << (w ? " right" : " left");
      EXPECT_NEAR(lowest->wheel_angle, d, 1e-4) << "shift " << Y << (w ? " right" : " left");
    }
    if (mm == 5)
      std::printf("stiff elastic vs rigid at 5 mm: roll %.6g / %.6g rad, slope %.6g / %.6g rad/m\n", g.roll,
                  roll, g.roll_slope, slope);
  }
}

TEST(ElasticGeometry, OutsideItsTableTheWheelHasLeftTheRail) {
  const WheelRailSide& side = baseline_side();
  WheelPatches out;
  EXPECT_EQ(side.find(side.max_shift() + 1e-3, 0.0, out), PatchSearch::off_profile);
  EXPECT_EQ(out.count, 0);
  EXPECT_THROW(WheelRailSide(Cone{}, Crown{}, ElasticContactOptions{}), std::invalid_argument);  // no steel
}

}  // namespace
}  // namespace truckopt
