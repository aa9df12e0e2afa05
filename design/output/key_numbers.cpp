#include "output/key_numbers.hpp"

#include <cmath>

#include <fmt/format.h>

#include "output/html_report.hpp"
#include "quantity.hpp"
#include "track.hpp"  // kCantBase

namespace truckopt {
namespace {

using nlohmann::json;


double num(const json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN; }

std::string verdict(bool pass) {
  return pass ? "<b class=status-ok>pass</b>" : "<b class=status-bad>fail</b>";
}

std::string row(const std::string& what, const std::string& value) {
  return "<tr><th>" + html_escape(what) + "</th><td>" + value + "</td></tr>\n";
}

std::string speed(double v) { return fmt::format("{:.2f} m/s ({:.1f} mph)", v, v / kMph); }

// A curve entry's (simulate): the car, then a wheelset a row. The limits are 49 CFR 238
// Appendix C's as the summary measures them (objectives/vehicle_track_criteria.hpp):
// Nadal's single-wheel L/V not exceeded for 50 ms or 5 ft, and each wheel's vertical load
// above 10 % of its static load (here its instantaneous minimum: stricter than the rule's
// 5 ft window).
std::string curve_entry(const json& s) {
  std::string h = "<h2>What the run shows</h2>\n<table class=key>\n";
  h += row("speed", speed(num(s, "speed_mps")));
  if (s.contains("curve")) {
    const json& c = s["curve"];
    h += row("curve", fmt::format("{:.2f}°, cant deficiency {:.2f} in ({:.4f} rad)", num(c, "degree_of_curve_deg"),
                                  num(c, "cant_deficiency_rad") * kCantBase / kInch, num(c, "cant_deficiency_rad")));
  }
  h += row("peak lateral normal (flange) force", fmt::format("{:.2f} kN", num(s, "peak_flange_force_N") / 1000));
  h += row("wear work, all wheels", fmt::format("{:.0f} J", num(s, "total_wear_work_J")));
  h += "</table>\n<div class=scroll><table class=key>\n<tr><th>wheelset</th><th>peak lateral normal force (kN)</th>"
       "<th>peak angle of attack (mrad)</th><th>peak L/V</th><th>Nadal L/V, 50 ms and 5 ft</th><th>wear work (J)</th>"
       "<th>lowest wheel load (% of static)</th><th>wheel load above 10 %</th><th>first flange contact (s)</th></tr>\n";
  for (const json& w : s["wheelsets"]) {
    const bool nadal = !(w.value("nadal_exceeded_50ms", false) || w.value("nadal_exceeded_5ft", false));
    const double load = num(w, "min_wheel_load_ratio");
    const json& first = w.contains("first_flange_contact_s") ? w["first_flange_contact_s"] : json();
    h += fmt::format(
        "<tr><td>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.3f}</td><td>{}</td><td>{:.0f}</td><td>{:.0f}</td>"
        "<td>{}</td><td>{}</td></tr>\n",
        w.value("wheelset", 0), num(w, "peak_flange_force_N") / 1000, 1000 * num(w, "peak_aoa_rad"), num(w, "peak_lv"),
        verdict(nadal), num(w, "wear_work_J"), 100 * load, verdict(load > 0.10),
        first.is_number() ? fmt::format("{:.3f}", first.get<double>()) : std::string("none"));
  }
  return h + "</table></div>\n<p class=note>Limits: 49 CFR 238 Appendix C (Nadal's single-wheel L/V, μ 0.5, held 5 ft; "
             "AAR Chapter XI holds it 50 ms; each wheel's vertical load above 10 % of static, here at its "
             "lowest instant). The lateral normal force is the lateral component of the wheel's normal force: "
             "the flange force on the flange, the cone's share on the tread.</p>\n";
}

std::string critical_speed(const json& c) {
  return speed(num(c, "speed_m_s")) + (c.contains("mode") && c["mode"].is_string() && !c["mode"].get<std::string>().empty()
                                           ? ", " + html_escape(c["mode"].get<std::string>())
                                           : "") +
         fmt::format(" ({:.2f} Hz; {})", num(c, "frequency_Hz"), html_escape(c.value("status", "")));
}

// An optimisation's (optimize): the objective's change, the best design and its margins.
std::string optimisation(const json& s) {
  const double b = num(s, "baseline_objective"), f = num(s, "best_objective");
  std::string h = "<h2>What the optimisation found</h2>\n<table class=key>\n";
  h += row("objective", fmt::format("{:.6g} → {:.6g} ({:+.1f} %)", b, f, 100 * (f / b - 1)));
  if (s.contains("solver")) h += row("solver", html_escape(s["solver"].value("algorithm", "")) + ": " + html_escape(s["solver"].value("status", "")));
  if (s.contains("best_critical_speed")) h += row("best design's critical speed", critical_speed(s["best_critical_speed"]));
  if (s.contains("best_margins"))
    for (const auto& [name, m] : s["best_margins"].items())
      h += row(name == "critical_speed" ? "critical speed ≥ target" : "sustained L/V ≤ limit",
               verdict(m.value("holds", false)) + fmt::format(" (margin g = {:.4g}; g ≤ 0 holds)", num(m, "g")));
  if (s.contains("best_design"))
    for (const auto& [name, v] : s["best_design"].items())
      if (v.is_number()) {
        const json units = s.value("best_design_units", json::object());
        h += row("best " + name, fmt::format("{:.4g} {}", v.get<double>(), units.value(name, "(SI)")));
      }
  h += "</table>\n";
  if (s.contains("best_scenarios")) {
    h += "<table>\n<tr><th>scenario</th><th>status</th><th>peak lateral normal force (kN)</th><th>wear work "
         "(J)</th></tr>\n";
    for (const json& r : s["best_scenarios"])
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.2f}</td><td>{:.0f}</td></tr>\n", html_escape(r.value("scenario", "")),
                       html_escape(r.value("status", "")), num(r, "peak_flange_force_N") / 1000, num(r, "total_wear_work_J"));
    h += "</table>\n";
  }
  return h;
}

// A front's (pareto): its size and its knee.
std::string front(const json& s) {
  std::string h = "<h2>The front</h2>\n<table class=key>\n";
  h += row("non-dominated designs", std::to_string(s.value("front_size", 0)));
  const json& knee = s["knee"];
  if (knee.contains("objectives"))
    for (const auto& [name, v] : knee["objectives"].items())
      if (v.is_number())
        h += row("knee: " + name, name == "critical_speed_m_s" ? speed(v.get<double>()) : fmt::format("{:.4g}", v.get<double>()));
  if (knee.contains("design"))
    for (const auto& [name, v] : knee["design"].items())
      if (v.is_number()) h += row("knee: " + name + " (SI)", fmt::format("{:.4g}", v.get<double>()));
  return h + "</table>\n";
}

// A stability run's: the linear critical speed and its mode.
std::string stability(const json& s) {
  std::string h = "<h2>Stability</h2>\n<table class=key>\n";
  h += row("linear critical speed",
           s["linear_critical_speed_mps"].is_number() ? speed(num(s, "linear_critical_speed_mps")) : std::string("—"));
  h += row("status", html_escape(s.value("linear_status", "")));
  if (s.contains("critical_mode") && s["critical_mode"].is_object()) {
    const json& m = s["critical_mode"];
    h += row("critical mode", html_escape(m.value("description", "")) + fmt::format(", {:.2f} Hz", num(m, "frequency_Hz")));
  }
  if (s.contains("nonlinear_critical_speed_mps") && s["nonlinear_critical_speed_mps"].is_number())
    h += row("nonlinear critical speed", speed(num(s, "nonlinear_critical_speed_mps")));
  return h + "</table>\n";
}

}  // namespace

std::string key_numbers_html(const json& s) {
  if (!s.is_object()) return "";
  if (s.contains("wheelsets") && s["wheelsets"].is_array() && s.contains("speed_mps")) return curve_entry(s);
  if (s.contains("best_objective")) return optimisation(s);
  if (s.contains("front_size") && s.contains("knee")) return front(s);
  if (s.contains("linear_critical_speed_mps")) return stability(s);
  return "";
}

}  // namespace truckopt
