// A contact table as CSV, both ways. The writer (for `truckopt contact`) puts out the six
// columns the simulation reads, y_m, r_left_m, r_right_m, delta_left_rad, delta_right_rad,
// roll_rad, followed by what people look at beside them (radius and angle differences,
// where the contacts lie, the profiles' curvatures there). The reader (for a case's
// `contact: {type: table}`) reads the first six columns of such a file, or of any file
// with a header starting "y_m"; lines starting '#' are comments.
#pragma once

#include <string>

#include "contact/contact_table.hpp"
#include "input/profile_table.hpp"

namespace truckopt {

// The table and its contact points as CSV text, header first.
std::string contact_table_csv(const ProfileTable& table);

// Throws ConfigError "PATH:LINE: ..." for a file that cannot be used.
ContactTableData read_contact_table_csv(const std::string& path);

}  // namespace truckopt
