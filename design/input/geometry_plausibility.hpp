// Plausible sizes of wheel-rail geometry, checked where profiles and contact tables are
// read, before any contact is solved: a file in the wrong length unit (a wheel in mm
// declared as metres spans ~130 m, not ~0.13 m) or a wheel without a flange would
// otherwise give a table, and a simulation, that is silently wrong (or crashes the solver).
#pragma once

#include <string>
#include <vector>

#include "contact/contact_table.hpp"
#include "contact/profile.hpp"

namespace truckopt {

// A flange rises 25.4 mm (AAR, 1 in: AAR Manual of Standards S-621) to 28 mm (S1002,
// EN 13715) above the tape circle when new, more when worn (EN 15313 allows 36 mm); a
// tapered tread alone rises ~3.5 mm over its 70 mm to the flange back (1:20). A rise below
// 10 mm is no flange.
inline constexpr double kMinimumFlangeHeight = 0.010;  // m
// A wheelset moves laterally at most its flangeway clearance (~10 mm new, ~20 mm worn) plus
// the rails' spread before it climbs: no contact table needs more than 60 mm either way.
inline constexpr double kMaximumTableExcursion = 0.06;  // m
// Wheels of 12 to 60 in: freight runs on 28-38 in wheels (0.36-0.48 m radius).
inline constexpr double kMinimumRollingRadius = 0.15, kMaximumRollingRadius = 0.75;  // m
// A rail head is ~75 mm wide, a wheel rim ~135 mm, a whole rail section's foot ~150 mm and
// its height ~190 mm (136RE 185 mm): the widths and heights a profile file may span.
inline constexpr double kMinimumProfileWidth = 0.02, kMaximumProfileWidth = 0.3;  // m
inline constexpr double kMaximumProfileHeight = 0.25;                             // m

// Throws ProfileFormatError "SOURCE: ..." for a profile (as read, metres, z up) whose width or
// height is not a wheel's or a rail's, saying which unit it looks like.
void check_profile_size(const std::vector<double>& y, const std::vector<double>& z, const std::string& source);

// Throws ProfileFormatError for a placed wheel (rolling radius against y_w) whose highest radius
// lies less than kMinimumFlangeHeight above its nominal rolling radius: no flange.
void check_wheel_flange(const Profile& placed_wheel, double nominal_rolling_radius, const std::string& source);

// Throws ConfigError "SOURCE:LINE: ..." for a contact table row whose excursion, rolling
// radius or contact angle is not a wheelset's (a column in mm or degrees).
void check_contact_table_row(double y, double r_left, double r_right, double delta_left, double delta_right,
                             const std::string& source, int line);

}  // namespace truckopt
