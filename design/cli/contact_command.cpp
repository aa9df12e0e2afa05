#include "cli/contact_command.hpp"
#include "cli/failure.hpp"

#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "contact/conicity.hpp"
#include "input/contact_table_io.hpp"
#include "input/profile_io.hpp"
#include "input/profile_table.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"

namespace truckopt {
namespace {

bool plot(const RunDirectory& dir) {
  const std::string script = R"(set terminal pngcairo size 900,540
set datafile separator ','
set grid
set key outside right
set output 'contact_geometry.png.part'
set multiplot layout 3,1
set xlabel 'lateral shift y (mm)'
set ylabel 'r_L - r_R (mm)'
plot 'contact_table.csv' every ::1 using (1000*$1):(1000*$7) with lines lw 1.5 notitle
set ylabel 'contact angle (deg)'
plot 'contact_table.csv' every ::1 using (1000*$1):($4*180/pi) with lines lw 1.5 title 'left', '' every ::1 using (1000*$1):($5*180/pi) with lines lw 1.5 title 'right'
set ylabel 'roll (mrad)'
plot 'contact_table.csv' every ::1 using (1000*$1):(1000*$6) with lines lw 1.5 notitle
unset multiplot
unset output
set output 'conicity.png.part'
set xlabel 'amplitude (mm)'
set ylabel 'equivalent conicity'
plot 'conicity.csv' every ::1 using (1000*$1):2 with linespoints lw 1.5 notitle
unset output
)";
  return dir.draw(script, {"contact_geometry.png", "conicity.png"});
}

}  // namespace

int run_contact(const ContactArgs& a) {
  ProfilePair pair;
  try {
    pair.wheel_file = a.wheel;
    pair.rail_file = a.rail;
    pair.placement = placement_preset(a.preset);
    WheelsetPlacement& p = pair.placement;
    if (a.gauge) p.track_gauge = *a.gauge;
    if (a.gauge_depth) p.gauge_depth = *a.gauge_depth;
    if (a.cant) p.rail_cant = *a.cant;
    if (a.back_to_back) p.back_to_back = *a.back_to_back;
    if (a.tape_distance) p.tape_circle_distance = *a.tape_distance;
    if (a.radius) p.nominal_rolling_radius = *a.radius;
    std::string why;
    if (!p.IsValid(&why)) throw std::invalid_argument("placement: " + why);
    if (a.rail_gauge_side != "negative" && a.rail_gauge_side != "positive")
      throw std::invalid_argument("--rail-gauge-side: expected negative or positive");
    pair.rail_gauge_side = a.rail_gauge_side == "positive" ? GaugeSide::positive_y : GaugeSide::negative_y;
    pair.wheel_flange_back = a.wheel_flange_back;
    pair.options.max_shift = a.half_range;
    pair.options.step = a.step;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const ProfileTable pt = build_profile_table(pair);
    const ContactTable table(pt.table.data);
    RunDirectory dir(a.out, "contact");
    dir.write("contact_table.csv", contact_table_csv(pt));
    std::string con = "amplitude_m,equivalent_conicity\n";
    nlohmann::json conicity = nlohmann::json::object();
    for (int k = 1; k <= 40; ++k) {
      const double amp = 0.5e-3 * k;
      const std::optional<double> l = equivalent_conicity(table, amp);
      if (!l) break;
      con += fmt::format("{:.4e},{:.6f}\n", amp, *l);
      if (k % 2 == 0 && k <= 10) conicity[fmt::format("{}_mm", k / 2)] = *l;
    }
    dir.write("conicity.csv", con);
    using nlohmann::json;
    const WheelsetPlacement& p = pair.placement;
    auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    json s;
    s["tool"] = tool_version();
    s["wheel"] = a.wheel;
    s["rail"] = a.rail;
    s["placement"] = {{"preset", a.preset}, {"track_gauge_m", p.track_gauge},
                      {"gauge_depth_m", p.gauge_depth}, {"rail_cant_rad", p.rail_cant},
                      {"back_to_back_m", p.back_to_back},
                      {"tape_circle_distance_m", p.tape_circle_distance},
                      {"nominal_rolling_radius_m", p.nominal_rolling_radius},
                      {"rail_gauge_side", a.rail_gauge_side}};
    s["rows"] = pt.table.data.y.size();
    s["range_m"] = {table.y_min(), table.y_max()};
    s["table_end"] = pt.table.end_reason;
    s["nominal_rolling_radius_m"] = table.nominal_rolling_radius();
    s["flange_contact_angle_rad"] = table.flange_angle();
    s["flange_onset_left_m"] = finite_or_null(table.flange_onset_left());
    s["flange_onset_right_m"] = finite_or_null(table.flange_onset_right());
    s["contact_jumps_m"] = pt.table.jumps;
    s["equivalent_conicity"] = conicity;
    s["generation_time_s"] = pt.generation_time;
    dir.write("summary.json", s.dump(2) + "\n");
    if (!a.no_figures) plot(dir);
    write_html_report(dir.path());
    std::cout << fmt::format("{} rows over [{:.2f}, {:.2f}] mm in {:.3f} s (ends: {}); "
                             "flange onset {:.2f} / {:.2f} mm; results in {}\n",
                             pt.table.data.y.size(), 1000 * table.y_min(), 1000 * table.y_max(),
                             pt.generation_time, pt.table.end_reason,
                             1000 * table.flange_onset_left(), 1000 * table.flange_onset_right(),
                             dir.path());
    return 0;
  } catch (const std::exception& e) {  // profile files (ProfileFormatError) and placement
    return report_command_failure(e);
  }
}

}  // namespace truckopt
