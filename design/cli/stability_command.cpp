#include "cli/stability_command.hpp"
#include "cli/failure.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "input/input_limits.hpp"
#include "input/case_reader.hpp"
#include "critical_speed.hpp"
#include "output/html_report.hpp"
#include "cli/number_option.hpp"
#include "input/input_notes.hpp"
#include "output/run_directory.hpp"

namespace truckopt {
namespace {

std::vector<double> parse_speeds(const std::string& text) {
  const std::string format =
      "--speeds '" + text + "': expected a:b:n with speeds 0 < a < b ('10 mph:130 mph:12', or m/s) and n >= 2";
  const auto c1 = text.find(':'), c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string::npos) throw ConfigError(format);
  const std::string lower = text.substr(0, c1), upper = text.substr(c1 + 1, c2 - c1 - 1);
  const auto speed = [&](const std::string& part) {
    try {
      return parse_quantity(part, dim::speed);
    } catch (const std::invalid_argument&) {
      throw ConfigError(format);
    }
  };
  const double a = speed(lower), b = speed(upper);
  if (!(0 < a && a < b)) throw ConfigError(format);
  const std::string bare = bare_number_note("", lower, dim::speed) + bare_number_note("", upper, dim::speed);
  if (!bare.empty()) add_input_note("--speeds " + text + " has no unit: its speeds read in m/s (SI)");
  // n is checked as a whole number in range before any speed is made (1e9 would fill the
  // memory, 2.5 was truncated to 2).
  const int n = static_cast<int>(
      parse_whole_number("--speeds '" + text + "': n", text.substr(c2 + 1), 2, kMaxStabilitySpeeds));
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

const char* status_text(LinearCriticalSpeed::Status s) {
  switch (s) {
    case LinearCriticalSpeed::Status::found: return "found";
    case LinearCriticalSpeed::Status::stable_in_range: return "stable in the range";
    case LinearCriticalSpeed::Status::unstable_at_lowest_speed: return "unstable at the lowest speed";
  }
  return "";
}

bool plot(const RunDirectory& dir) {
  const std::string script = R"(set terminal pngcairo size 900,540
set datafile separator ','
set grid
set output 'root_locus.png.part'
set xlabel 'real part (1/s)'
set ylabel 'frequency (Hz)'
set xrange [-30:2]
set yrange [0:15]
plot 'eigen.csv' every ::1 using 3:5:1 with points pt 7 ps 0.6 palette title 'eigenvalues (colour: speed, m/s)'
unset output
set output 'damping.png.part'
set xrange [*:*]
set yrange [-0.1:0.5]
set xlabel 'speed (m/s)'
set ylabel 'damping ratio'
plot 'eigen.csv' every ::1 using 1:($5 > 0.05 ? $6 : 1/0) with points pt 7 ps 0.6 title 'oscillatory modes'
unset output
)";
  return dir.draw(script, {"root_locus.png", "damping.png"});
}

}  // namespace

int run_stability(const StabilityArgs& a) {
  CurveEntryCase c;
  std::vector<double> speeds;
  try {
    c = read_case_from_cli(a.file, a.overrides);
    speeds = parse_speeds(a.speeds);
    if (a.method != "linear" && a.method != "nonlinear" && a.method != "both")
      throw ConfigError("--method '" + a.method + "': expected linear, nonlinear or both");
  } catch (const ConfigError& e) {
    return report_failure(e);  // exit 2
  }
  try {
    using nlohmann::json;
    const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
    c.vehicle = with_table_creep(c.vehicle, table, c.elastic_contact.get());
    RunDirectory dir(a.out, "stability");
    json s;
    s["tool"] = tool_version();
    s["case"] = c.name;
    s["speed_range_mps"] = {speeds.front(), speeds.back()};
    std::string report = c.name + ":";
    if (a.method != "nonlinear") {
      const LinearCriticalSpeed l =
          linear_critical_speed(c.vehicle, table, c.stability.linearisation, speeds, 1e-3, /*scan_modes=*/true);
      std::string eig = "speed_mps,mode,real_per_s,imag_per_s,frequency_Hz,damping_ratio,description\n";
      for (const auto& sample : l.scan)
        for (std::size_t k = 0; k < sample.modes.size(); ++k) {
          const Mode& m = sample.modes[k];
          eig += fmt::format("{:.4f},{},{:.6e},{:.6e},{:.6f},{:.6f},\"{}\"\n", sample.speed, k,
                             m.eigenvalue.real(), m.eigenvalue.imag(), m.frequency,
                             m.damping_ratio, m.description);
        }
      dir.write("eigen.csv", eig);
      s["linear_status"] = status_text(l.status);
      s["linear_critical_speed_mps"] =
          l.status == LinearCriticalSpeed::Status::found ? json(l.speed) : json(nullptr);
      s["critical_mode"] = {{"frequency_Hz", l.mode.frequency},
                            {"damping_ratio", l.mode.damping_ratio},
                            {"real_per_s", l.mode.eigenvalue.real()},
                            {"description", l.mode.description}};
      report += fmt::format(" linear critical speed {} ({:.2f} Hz, {})",
                            l.status == LinearCriticalSpeed::Status::found
                                ? fmt::format("{:.2f} m/s", l.speed)
                                : status_text(l.status),
                            l.mode.frequency, l.mode.description);
    }
    if (a.method != "linear") {
      const HuntingOptions& ho = c.stability.hunting;
      const NonlinearCriticalSpeed n = nonlinear_critical_speed(
          c.vehicle, std::make_shared<const ContactTable>(table), speeds.front(), speeds.back(), ho);
      const bool found = n.status == NonlinearCriticalSpeed::Status::found;
      s["nonlinear_critical_speed_mps"] = found ? json(n.speed) : json(nullptr);
      s["nonlinear_limit_cycle_amplitude_m"] = n.amplitude;
      s["nonlinear_ramp_down_speed_mps"] = n.ramp_speed > 0 ? json(n.ramp_speed) : json(nullptr);
      if (found) {  // the track-safety hunting criterion on the limit cycle just above
        const SimulationResult lc = hunting_simulation(
            c.vehicle, std::make_shared<const ContactTable>(table), n.speed, ho);
        json crit = json::array();
        for (int j = 0; j < kTruckCount; ++j) {
          const double rms = truck_hunting_rms(lc.samples, j);
          crit.push_back({{"truck", j + 1}, {"rms_mps2", rms}, {"hunting", rms > kHuntingRmsLimit}});
        }
        s["hunting_criterion"] = {
            {"rule", "49 CFR 213.333 (1998): truck lateral acceleration band-passed 0.5-10 Hz, "
                     "2 s RMS above 0.4 g"},
            {"limit_mps2", kHuntingRmsLimit},
            {"at_speed_mps", n.speed},
            {"trucks", crit}};
      }
      s["nonlinear_method"] = {{"disturbance_m", ho.disturbance}, {"run_s", ho.duration},
                               {"window_s", ho.window}, {"window_distance_m", ho.window_distance},
                               {"limit_cycle_amplitude_m", ho.limit_cycle_amplitude},
                               {"limit_cycle_persistence", ho.persistence},
                               {"ramp_deceleration_mps2", ho.ramp_deceleration}};
      if (a.method == "both") report += ";";
      report += found ? fmt::format(" nonlinear {:.2f} m/s (limit cycle {:.1f} mm), ramp-down {:.2f} m/s",
                                    n.speed, 1000 * n.amplitude, n.ramp_speed)
                      : " nonlinear: no limit cycle change in the range";
    }
    dir.write("summary.json", s.dump(2) + "\n");
    if (!a.no_figures && a.method != "nonlinear") plot(dir);
    write_html_report(dir.path());
    std::cout << report << "\n  results in " << dir.path() << "\n";
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
