#include "input/input_limits.hpp"
#include "input/contact_table_io.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "input/config_error.hpp"
#include "input/geometry_plausibility.hpp"

namespace truckopt {

// The wheels' curvatures are d2R/dy2 in the cross-section (for Hertz contact dimensions),
// the rails' d2z/dy2; both wheels' from the mirrored left profiles.
std::string contact_table_csv(const ProfileTable& pt) {
  std::string out =
      "y_m,r_left_m,r_right_m,delta_left_rad,delta_right_rad,roll_rad,delta_r_m,"
      "delta_delta_rad,contact_left_on_wheel_m,contact_right_on_wheel_m,"
      "contact_left_on_rail_m,contact_right_on_rail_m,two_point_left,two_point_right,"
      "wheel_curvature_left_1pm,wheel_curvature_right_1pm,rail_curvature_left_1pm,"
      "rail_curvature_right_1pm\n";
  const ContactTableData& d = pt.table.data;
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    const RigidContactPoint& p = pt.table.points[i];
    out += fmt::format(
        "{:.7e},{:.10e},{:.10e},{:.10e},{:.10e},{:.10e},{:.7e},{:.7e},{:.7e},{:.7e},{:.7e},{:.7e},"
        "{},{},{:.6e},{:.6e},{:.6e},{:.6e}\n",
        d.y[i], d.r_left[i], d.r_right[i], d.delta_left[i], d.delta_right[i], d.roll[i],
        d.r_left[i] - d.r_right[i], d.delta_left[i] - d.delta_right[i], p.y_w_left, p.y_w_right,
        p.y_rail_left, p.y_rail_right, int(p.two_point_left), int(p.two_point_right),
        pt.wheel.curvature(p.y_w_left), pt.wheel.curvature(-p.y_w_right),
        pt.rail.curvature(p.y_rail_left), pt.rail.curvature(-p.y_rail_right));
  }
  return out;
}

ContactTableData read_contact_table_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open contact table");
  check_input_file(path);  // not /dev/zero, not over the size limit
  ContactTableData d;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // first non-comment line names the columns
      header = true;
      if (line.rfind("y_m", 0) != 0)
        throw ConfigError(path + ":" + std::to_string(line_no) +
                          ": expected a header starting with y_m");
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    double v[6];
    for (int k = 0; k < 6; ++k) {
      if (!std::getline(ss, cell, ','))
        throw ConfigError(path + ":" + std::to_string(line_no) + ": expected 6 columns");
      char* end = nullptr;
      v[k] = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || !std::isfinite(v[k]))
        throw ConfigError(path + ":" + std::to_string(line_no) + ": column " +
                          std::to_string(k + 1) + " is not a number: '" + cell + "'");
    }
    check_contact_table_row(v[0], v[1], v[2], v[3], v[4], path, line_no);  // a column in mm or degrees
    d.y.push_back(v[0]);
    d.r_left.push_back(v[1]);
    d.r_right.push_back(v[2]);
    d.delta_left.push_back(v[3]);
    d.delta_right.push_back(v[4]);
    d.roll.push_back(v[5]);
  }
  std::string why;
  if (!d.IsValid(&why)) throw ConfigError(path + ": " + why);
  d.source = path;
  return d;
}

}  // namespace truckopt
