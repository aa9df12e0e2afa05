// Rigid wheel/rail contact geometry of a wheelset on a pair of rails, tabulated against
// the wheelset's lateral shift: the geometric preprocessor that produces the contact
// table the simulation reads (thesis section 2.2.1; the tables of Heller and Law it used
// are lost).
//
// For a lateral shift y and roll phi, each wheel's surface is placed over its rail and the
// smallest vertical gap found; the roll is the one at which both gaps are equal, so that
// both wheels touch when the wheelset is lowered onto the rails. The contact point is
// where the gap is smallest: there the gap's slope vanishes, which is solved by Newton's
// method on the profiles' smooth interpolants, so analytic profiles give the exact
// geometry. Its rolling radius and the wheel profile's slope there (the contact angle in
// the wheelset frame) go into the table.
//
// Profiles are any curve type with height(y), slope(y), curvature(y) (d2z/dy2), y_min(),
// y_max(): the wheel as rolling radius R against the lateral position y_w on the
// wheelset (left wheel, y_w > 0), the rail as the height of its surface against the
// lateral position in the track frame (left rail, top of rail near z = 0). The right side
// is their mirror image.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/contact_geometry_error.hpp"
#include "contact/contact_table.hpp"

namespace truckopt {

struct RigidContactOptions {
  double max_shift = 0.0254;   // m, the table spans [-max_shift, max_shift] at most
  double step = 5e-5;          // m, table resolution
  double scan_step = 2.5e-4;   // m, spacing of the search for the smallest gap on a wheel
  double flange_top_margin = 0.5e-3;  // m; the table stops before contact comes within
                                      // this of the wheel's largest radius (flange climb);
                                      // negative for a wheel without a flange
  double roll_window = 2e-3;  // rad; a roll farther than this from the neighbouring
                              // shift's (ten times its usual step) marks the fold
  double two_point_tolerance = 1e-6;  // m; a second local gap minimum within this of the
                                      // smallest is reported as two-point contact
  double climb_angle = 0.7854;  // rad; once the flange contact angle has exceeded this (45
                                // deg) and falls back 1 deg below its maximum, the wheel is
                                // climbing over the rail: the table ends

  // Bounds on the work one table may take: rows on each side of the centre, and samples of
  // one scan of the wheel (a 0.15 m wheel at the default scan step takes 600; 4000 allow a
  // profile 1 m wide, well beyond any wheel).
  static constexpr double kMaxHalfRows = 1e4;
  static constexpr double kMaxScanPoints = 4000;

  // Finite values, 0 < step < max_shift, at most kMaxHalfRows rows each side, positive
  // scan_step and roll_window, non-negative two_point_tolerance.
  bool IsValid(std::string* why) const {
    auto fail = [&](const std::string& m) {
      if (why) *why = "rigid contact: " + m;
      return false;
    };
    for (double v : {max_shift, step, scan_step, flange_top_margin, roll_window, two_point_tolerance,
                     climb_angle})
      if (!std::isfinite(v)) return fail("an option is not a finite number");
    if (!(step > 0.0 && max_shift > step)) return fail("need 0 < table step < table half range");
    if (max_shift / step > kMaxHalfRows)
      return fail("the table half range over its step gives more than " +
                  std::to_string(static_cast<long>(kMaxHalfRows)) + " rows on each side");
    if (!(scan_step > 0.0 && roll_window > 0.0 && two_point_tolerance >= 0.0))
      return fail("scan_step and roll_window must be positive, two_point_tolerance not negative");
    return true;
  }
};

// One contact solution.
struct RigidContactPoint {
  double roll = 0.0;                       // rad
  double lift = 0.0;                       // m, axle height above the rail-top reference
  double y_w_left = 0.0, y_w_right = 0.0;  // contact positions on the wheelset, m
  double y_rail_left = 0.0, y_rail_right = 0.0;  // and on the rails (track frame), m
  WheelContact left, right;
  bool two_point_left = false, two_point_right = false;
};

// The table and what a user looks at beside it.
struct RigidContactTable {
  ContactTableData data;
  std::vector<RigidContactPoint> points;  // one per row of `data`
  // Shifts (midway between rows) where a wheel's contact point jumps on the wheel by more
  // than ten table steps (tread to flange, or two-point contact); runs of such rows count
  // once.
  std::vector<double> jumps;
  std::string end_reason;  // why the table stops where it does
};

namespace rigid_contact_detail {

// The vertical gap between the left wheel and rail for a wheelset at (shift, roll) with
// its axle at height zero, as a function of the position y_w on the wheel, and its first
// two derivatives. The wheel point (y_w, -R) goes to (shift + y_w c + R s, y_w s - R c).
struct Gap {
  double g, dg, d2g;
  bool on_rail;
};

template <class Wheel, class Rail>
Gap gap(const Wheel& wheel, const Rail& rail, double shift, double roll, double yw) {
  const double c = std::cos(roll), s = std::sin(roll);
  const double R = wheel.height(yw), R1 = wheel.slope(yw), R2 = wheel.curvature(yw);
  const double y = shift + yw * c + R * s;
  if (!(y >= rail.y_min() && y <= rail.y_max())) return {0, 0, 0, false};  // NaN too
  const double dy = c + R1 * s, d2y = R2 * s;
  const double zr1 = rail.slope(y);
  Gap out;
  out.on_rail = true;
  out.g = (yw * s - R * c) - rail.height(y);
  out.dg = (s - R1 * c) - zr1 * dy;
  out.d2g = -R2 * c - rail.curvature(y) * dy * dy - zr1 * d2y;
  return out;
}

struct Minimum {
  double gap = std::numeric_limits<double>::infinity();
  double y_w = 0.0;
  double second_gap = std::numeric_limits<double>::infinity();  // next local minimum
};

// Newton on dg = 0 inside [a, b], with bisection when a step leaves the bracket.
template <class Wheel, class Rail>
double refine(const Wheel& wheel, const Rail& rail, double shift, double roll, double a,
              double b, double x) {
  for (int it = 0; it < 60; ++it) {
    const Gap gx = gap(wheel, rail, shift, roll, x);
    if (!gx.on_rail) break;
    if (gx.dg > 0) b = x; else a = x;
    double next = (gx.d2g > 0) ? x - gx.dg / gx.d2g : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) < 1e-14) return next;
    x = next;
  }
  return x;
}

// Throws ContactGeometryError unless both profiles span a finite stretch of y and one scan
// of the wheel stays within RigidContactOptions::kMaxScanPoints samples.
template <class Wheel, class Rail>
void check_geometry(const Wheel& wheel, const Rail& rail, double scan_step) {
  const auto spans = [](double lo, double hi) { return std::isfinite(lo) && std::isfinite(hi) && hi > lo; };
  if (!spans(wheel.y_min(), wheel.y_max()) || !spans(rail.y_min(), rail.y_max()))
    throw ContactGeometryError("rigid contact: a profile does not span a finite lateral range");
  const double width = wheel.y_max() - wheel.y_min();
  if (!(width / scan_step <= RigidContactOptions::kMaxScanPoints)) {
    std::ostringstream m;
    m.precision(4);
    m << "rigid contact: the wheel profile is " << width << " m wide, more than the "
      << RigidContactOptions::kMaxScanPoints * scan_step
      << " m a contact search scans (a wheel is about 0.15 m: is its length unit right?)";
    throw ContactGeometryError(m.str());
  }
}

// Needs check_geometry(wheel, rail, scan_step) to have passed (it bounds the samples).
template <class Wheel, class Rail>
Minimum smallest_gap(const Wheel& wheel, const Rail& rail, double shift, double roll,
                     double scan_step) {
  const double lo = wheel.y_min(), hi = wheel.y_max();
  const double cells = std::min(std::ceil((hi - lo) / scan_step), RigidContactOptions::kMaxScanPoints);
  const int n = cells > 2.0 ? static_cast<int>(cells) : 2;
  const double h = (hi - lo) / n;
  // Local minima of the sampled gap, each refined.
  std::vector<double> g(n + 1);
  std::vector<bool> on(n + 1);
  for (int i = 0; i <= n; ++i) {
    const Gap gi = gap(wheel, rail, shift, roll, lo + h * i);
    g[i] = gi.g;
    on[i] = gi.on_rail;
  }
  Minimum m;
  for (int i = 0; i <= n; ++i) {
    if (!on[i]) continue;
    const bool left_ok = i == 0 || !on[i - 1] || g[i] <= g[i - 1];
    const bool right_ok = i == n || !on[i + 1] || g[i] < g[i + 1];
    if (!(left_ok && right_ok)) continue;
    const double a = lo + h * std::max(0, i - 1), b = lo + h * std::min(n, i + 1);
    const double y = refine(wheel, rail, shift, roll, a, b, lo + h * i);
    const Gap gy = gap(wheel, rail, shift, roll, y);
    const double value = gy.on_rail ? std::min(gy.g, g[i]) : g[i];
    const double where = (gy.on_rail && gy.g <= g[i]) ? y : lo + h * i;
    if (value < m.gap) {
      m.second_gap = m.gap;
      m.gap = value;
      m.y_w = where;
    } else if (value < m.second_gap) {
      m.second_gap = value;
    }
  }
  return m;
}

}  // namespace rigid_contact_detail

// The contact at one shift. The roll is sought within `roll_window` of `roll_guess` (the
// roll of a nearby solved shift), which follows the physical branch: far from it lie
// spurious roots where rolling swings the flange top sideways into the rail face. Returns
// nothing when no roll in the window lets both wheels touch: past the fold where the
// flange contact angle nears atan(2a/r), pushing the wheelset further over would need it
// to climb the rail; also when no roll gives a finite contact (the wheel never over the
// rail). Throws ContactGeometryError for geometry no search can handle (check_geometry).
template <class Wheel, class Rail>
std::optional<RigidContactPoint> solve_rigid_contact_at(const Wheel& wheel, const Rail& rail,
                                                        double shift, double roll_guess = 0.0,
                                                        double roll_window = 0.05,
                                                        const RigidContactOptions& opt = {}) {
  using namespace rigid_contact_detail;
  check_geometry(wheel, rail, opt.scan_step);
  // The right wheel's gap at (shift, roll) is the left wheel's at (-shift, -roll).
  auto imbalance = [&](double roll) {
    return smallest_gap(wheel, rail, shift, roll, opt.scan_step).gap -
           smallest_gap(wheel, rail, -shift, -roll, opt.scan_step).gap;
  };
  // Rolling left-side-up lifts the left wheel: near the solution the imbalance grows with
  // roll. Bracket the root next to the guess, widening the bracket step by step.
  double half = 2e-4, a = roll_guess - half, b = roll_guess + half;
  double fa = imbalance(a), fb = imbalance(b);
  while (!(fa <= 0.0 && fb >= 0.0)) {
    if (!(half < roll_window)) return std::nullopt;  // a NaN window too: no endless widening
    half = std::min(2.0 * half, roll_window);
    if (fa > 0.0) fa = imbalance(a = roll_guess - half);
    if (fb < 0.0) fb = imbalance(b = roll_guess + half);
  }
  // Illinois variant of regula falsi.
  double roll = fa == 0.0 ? a : b;
  int side = 0;
  for (int it = 0; it < 200 && fa != 0.0 && fb != 0.0; ++it) {
    roll = (a * fb - b * fa) / (fb - fa);
    const double fr = imbalance(roll);
    if (std::abs(fr) < 1e-15 || b - a < 1e-15) break;
    if (fr * fb > 0.0) {
      b = roll; fb = fr;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = roll; fa = fr;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  const Minimum gl = smallest_gap(wheel, rail, shift, roll, opt.scan_step);
  const Minimum gr = smallest_gap(wheel, rail, -shift, -roll, opt.scan_step);
  if (!std::isfinite(roll) || !std::isfinite(gl.gap) || !std::isfinite(gr.gap)) return std::nullopt;
  RigidContactPoint p;
  p.roll = roll;
  p.lift = -0.5 * (gl.gap + gr.gap);
  p.y_w_left = gl.y_w;
  p.y_w_right = -gr.y_w;
  const double c = std::cos(roll), s = std::sin(roll);
  p.y_rail_left = shift + gl.y_w * c + wheel.height(gl.y_w) * s;
  p.y_rail_right = -(-shift + gr.y_w * c - wheel.height(gr.y_w) * s);
  // Contact angle in the wheelset frame: slope of the wheel surface z = -R(y_w), positive
  // toward the flange on both wheels.
  p.left = {wheel.height(gl.y_w), std::atan(-wheel.slope(gl.y_w))};
  p.right = {wheel.height(gr.y_w), std::atan(-wheel.slope(gr.y_w))};
  p.two_point_left = gl.second_gap - gl.gap < opt.two_point_tolerance;
  p.two_point_right = gr.second_gap - gr.gap < opt.two_point_tolerance;
  return p;
}

// Builds the table for a symmetric wheelset (left profiles given, right mirrored) on a
// uniform grid of shifts, from the centre outward with continuation in roll.
template <class Wheel, class Rail>
RigidContactTable solve_rigid_contact(const Wheel& wheel, const Rail& rail,
                                      const RigidContactOptions& opt) {
  std::string why;
  if (!opt.IsValid(&why)) throw ContactGeometryError(why);
  rigid_contact_detail::check_geometry(wheel, rail, opt.scan_step);
  double r_top = -std::numeric_limits<double>::infinity();
  const int n_scan = 2000;
  for (int i = 0; i <= n_scan; ++i)
    r_top = std::max(r_top, wheel.height(wheel.y_min() + (wheel.y_max() - wheel.y_min()) * i / n_scan));
  const int n_half = static_cast<int>(std::round(opt.max_shift / opt.step));
  RigidContactTable t;
  std::vector<RigidContactPoint> pos;  // shifts 0, step, 2 step, ... toward the left flange
  t.end_reason = "the requested range";
  double max_angle = 0.0;
  for (int i = 0; i <= n_half; ++i) {
    // Extrapolate the roll of the last two shifts as the guess.
    const std::size_t k = pos.size();
    const double guess = k == 0 ? 0.0 : k == 1 ? pos[0].roll : 2.0 * pos[k - 1].roll - pos[k - 2].roll;
    const std::optional<RigidContactPoint> p =
        solve_rigid_contact_at(wheel, rail, opt.step * i, guess, k == 0 ? 0.05 : opt.roll_window, opt);
    if (!p && pos.empty())
      throw ContactGeometryError(
          "rigid contact: the centred wheelset touches neither rail (are the wheel and rail "
          "profiles placed over each other, and in the same length unit?)");
    if (!p) {
      // Either the rigid contact folds (flange contact near atan(2a/r)), or a contact has
      // run to the end of the data of a profile.
      const RigidContactPoint& q = pos.back();
      const double margin = 2.0 * opt.scan_step;
      const bool at_end =
          std::abs(q.y_w_right) > wheel.y_max() - margin || q.y_w_left < wheel.y_min() + margin ||
          -q.y_rail_right > rail.y_max() - margin || q.y_rail_left < rail.y_min() + margin;
      t.end_reason = at_end ? "a contact reached the end of the wheel or rail profile"
                            : "the fold of the rigid contact (no roll lets both wheels touch)";
      break;
    }
    if (opt.flange_top_margin >= 0 && p->left.rolling_radius > r_top - opt.flange_top_margin) {
      t.end_reason = "contact at the flange top";
      break;
    }
    max_angle = std::max(max_angle, p->left.contact_angle);
    if (max_angle > opt.climb_angle && p->left.contact_angle < max_angle - 0.01745) {
      t.end_reason = "flange climb (the contact angle passed its maximum)";
      break;
    }
    pos.push_back(*p);
  }
  const int m = static_cast<int>(pos.size()) - 1;
  if (m < 2)
    throw ContactGeometryError("rigid contact: a usable contact at " + std::to_string(m + 1) +
                               " shifts only, at least 3 are needed (the table stops at: " +
                               t.end_reason + ")");
  double run_start = 0.0, last_jump = -std::numeric_limits<double>::infinity();
  for (int i = -m; i <= m; ++i) {
    // A symmetric wheelset: the shift -y is the mirror image of +y.
    const RigidContactPoint& q = pos[std::abs(i)];
    RigidContactPoint p = q;
    if (i < 0) {
      std::swap(p.left, p.right);
      std::swap(p.two_point_left, p.two_point_right);
      p.roll = -q.roll;
      p.y_w_left = -q.y_w_right;
      p.y_w_right = -q.y_w_left;
      p.y_rail_left = -q.y_rail_right;
      p.y_rail_right = -q.y_rail_left;
    }
    t.data.y.push_back(opt.step * i);
    t.data.r_left.push_back(p.left.rolling_radius);
    t.data.r_right.push_back(p.right.rolling_radius);
    t.data.delta_left.push_back(p.left.contact_angle);
    t.data.delta_right.push_back(p.right.contact_angle);
    t.data.roll.push_back(p.roll);
    if (!t.points.empty()) {
      const RigidContactPoint& prev = t.points.back();
      const double jump = std::max(std::abs(p.y_w_left - prev.y_w_left),
                                   std::abs(p.y_w_right - prev.y_w_right));
      if (jump > 10.0 * opt.step) {
        const double at = opt.step * (i - 0.5);
        if (!t.jumps.empty() && last_jump > at - 1.5 * opt.step) {
          t.jumps.back() = 0.5 * (run_start + at);  // a run of jumping rows: its middle
        } else {
          t.jumps.push_back(at);
          run_start = at;
        }
        last_jump = at;
      }
    }
    t.points.push_back(p);
  }
  t.data.source = "rigid contact";
  return t;
}

}  // namespace truckopt
