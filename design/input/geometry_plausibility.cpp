#include "input/geometry_plausibility.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "input/config_error.hpp"
#include "input/profile_io.hpp"

namespace truckopt {
namespace {

// "looks like millimetres" when the value is about 1000 times too large, "looks like
// metres declared as millimetres" when 1000 times too small.
std::string unit_hint(double value, double lo, double hi) {
  if (value > hi && value / 1000.0 <= hi) return ": looks like millimetres (expected metres)";
  if (value < lo && value * 1000.0 >= lo) return ": looks like metres read as millimetres (expected metres)";
  return "";
}

}  // namespace

void check_profile_size(const std::vector<double>& y, const std::vector<double>& z, const std::string& source) {
  if (y.empty() || z.empty()) return;  // the Profile constructor reports too few points
  const auto [y_lo, y_hi] = std::minmax_element(y.begin(), y.end());
  const auto [z_lo, z_hi] = std::minmax_element(z.begin(), z.end());
  const double width = *y_hi - *y_lo, height = *z_hi - *z_lo;
  // Where a file says its length unit: SIMPACK's units.len.f, a CSV's column names.
  const bool csv = source.size() >= 4 && source.compare(source.size() - 4, 4, ".csv") == 0;
  if (!(width >= kMinimumProfileWidth && width <= kMaximumProfileWidth)) {
    const std::string unit_key = width > kMaximumProfileWidth
                                     ? (csv ? " (the header y_mm,z_mm declares millimetres)"
                                            : " (units.len.f = 1000 declares millimetres)")
                                     : (csv ? " (the header y_m,z_m declares metres)" : " (units.len.f = 1 declares metres)");
    const std::string hint = unit_hint(width, kMinimumProfileWidth, kMaximumProfileWidth);
    throw ProfileFormatError(fmt::format("{}: the profile is {:.6g} m wide, expected from {} to {} m for a wheel or a rail{}",
                                  source, width, kMinimumProfileWidth, kMaximumProfileWidth,
                                  hint + (hint.empty() ? "" : unit_key)));
  }
  if (!(height <= kMaximumProfileHeight))
    throw ProfileFormatError(fmt::format("{}: the profile is {:.6g} m high, expected at most {} m for a wheel or a rail{}",
                                  source, height, kMaximumProfileHeight, unit_hint(height, 0.0, kMaximumProfileHeight)));
}

void check_wheel_flange(const Profile& placed_wheel, double nominal_rolling_radius, const std::string& source) {
  const std::vector<double>& radius = placed_wheel.z();
  const double rise = *std::max_element(radius.begin(), radius.end()) - nominal_rolling_radius;
  if (!(rise >= kMinimumFlangeHeight))
    throw ProfileFormatError(fmt::format("{}: no flange: the wheel rises {:.3g} mm above its tape circle, expected a "
                                  "flange of at least {:.0f} mm (25-28 mm new, AAR and S1002)",
                                  source, 1000 * rise, 1000 * kMinimumFlangeHeight));
}

void check_contact_table_row(double y, double r_left, double r_right, double delta_left, double delta_right,
                             const std::string& source, int line) {
  const std::string at = source + ":" + std::to_string(line);
  if (!(std::fabs(y) <= kMaximumTableExcursion))
    throw ConfigError(fmt::format("{}: excursion y_m = {:.6g} m, expected at most {} m either way (a wheelset's "
                                  "lateral excursion is some 25 mm){}",
                                  at, y, kMaximumTableExcursion, unit_hint(std::fabs(y), 0.0, kMaximumTableExcursion)));
  for (const double r : {r_left, r_right})
    if (!(r >= kMinimumRollingRadius && r <= kMaximumRollingRadius))
      throw ConfigError(fmt::format("{}: rolling radius {:.6g} m, expected from {} to {} m{}", at, r,
                                    kMinimumRollingRadius, kMaximumRollingRadius,
                                    unit_hint(r, kMinimumRollingRadius, kMaximumRollingRadius)));
  // A contact angle is below 90 deg (a flange flank is at most ~75 deg): above, degrees.
  for (const double d : {delta_left, delta_right})
    if (!(std::fabs(d) < 1.5))
      throw ConfigError(fmt::format("{}: contact angle {:.6g} rad, expected less than 1.5 rad (86 deg){}", at, d,
                                    std::fabs(d) <= 90.0 ? ": looks like degrees (expected radians)" : ""));
}

}  // namespace truckopt
