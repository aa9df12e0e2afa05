#include "input/case_schema.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "input/config_error.hpp"
#include "input/geometry_plausibility.hpp"

namespace truckopt {
namespace {

#define TRUCKOPT_QUANTITY(group, key, required, dimension, domain, member)                                  \
  CaseKey {                                                                                                 \
    group, key, KeyKind::quantity, required, dimension, Domain::domain, 0, 0, "",                           \
        [](const CurveEntryCase& c) -> double { return c.member; },                                         \
        [](CurveEntryCase& c, double v) { c.member = v; }, nullptr, nullptr                                 \
  }
#define TRUCKOPT_REQUIRED(group, key, dimension, domain, member) \
  TRUCKOPT_QUANTITY(group, key, true, dimension, domain, member)
#define TRUCKOPT_OPTIONAL(group, key, dimension, domain, member) \
  TRUCKOPT_QUANTITY(group, key, false, dimension, domain, member)

bool set_profile(CurveEntryCase& c, const std::string& t) {
  if (t != "table_slopes" && t != "equivalent_conicity") return false;
  c.stability.linearisation.profile = t == "table_slopes" ? LinearisationOptions::Profile::table_slopes
                                                : LinearisationOptions::Profile::equivalent_conicity;
  return true;
}

// A switch: on or off, as the files write it, or a YAML boolean (a case loaded and dumped
// again by PyYAML, or built from a Python dict with True, comes back as true or false).
bool set_on_off(bool& flag, const std::string& t) {
  auto among = [&](std::initializer_list<const char*> words) {
    return std::any_of(words.begin(), words.end(), [&](const char* w) { return t == w; });
  };
  if (among({"on", "true", "True", "TRUE"})) flag = true;
  else if (among({"off", "false", "False", "FALSE"})) flag = false;
  else return false;
  return true;
}

bool set_events(CurveEntryCase& c, const std::string& t) { return set_on_off(c.simulation.stiff.events, t); }

}  // namespace

const std::vector<CaseKey>& case_keys() {
  // Plausible ranges (SI) of the contact geometry, the track and the run, each with why;
  // the catalog, studies and tests lie well inside.
  static const std::vector<CaseKey> table = {
      // Above 3 deg (the tread's 1:20) and below the flange flank (60-75 deg, AAR and S1002).
      // Steel: Young's modulus of steels 190-215 GPa; Poisson's ratio 0.25-0.33.
      TRUCKOPT_OPTIONAL("contact", "youngs_modulus", dim::pressure, positive.plausible(1.5e11, 2.5e11), contact.youngs_modulus),
      TRUCKOPT_OPTIONAL("contact", "poisson_ratio", dim::none, non_negative.plausible(0.2, 0.35), contact.poisson_ratio),
      // A regularisation of multi-Hertz contact: from a micrometre to a tread's Hertzian
      // approach (about 0.1 mm under a loaded freight wheel).
      TRUCKOPT_OPTIONAL("contact", "patch_fade_depth", dim::length, positive.plausible(1e-6, 1e-4), contact.patch_fade_depth),
      TRUCKOPT_OPTIONAL("contact", "flange_contact_angle", dim::none, positive.plausible(0.05, 1.4), contact.flange_contact_angle),
      // Wheels of 12 in (0.3 m, small industrial) to 60 in; freight runs 28-38 in.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "wheel_radius", dim::length, positive.plausible(kMinimumRollingRadius, kMaximumRollingRadius), contact.wheel_radius),
      // Tread tapers run 1:40 (0.025) to 1:10; 1:3 is no tread.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "taper", dim::none, positive.plausible(0.001, 0.3), contact.taper),
      // Flange flanks of 30 to 86 deg (AAR 75 deg, S1002 70 deg); the reader also refuses 86.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_angle", dim::none, positive.plausible(0.5, 1.5), contact.flange_angle),
      // A flange is 25.4 mm (AAR, 1 in) to 28 mm (S1002) high new, up to 36 mm worn (EN 15313).
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_height", dim::length, positive.plausible(kMinimumFlangeHeight, 0.05), contact.flange_height),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "throat_radius", dim::length, positive.plausible(0.002, 0.05), contact.throat_radius),
      // Flangeway clearance each side: 9.5 mm new (catalog), some 20 mm worn.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_clearance", dim::length, positive.plausible(0.001, 0.04), contact.flange_clearance),
      // 600 mm narrow gauge to 1676 mm broad gauge, measured 0-30 mm below the top of rail.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "track_gauge", dim::length, positive.plausible(0.6, 1.8), contact.track_gauge),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "gauge_depth", dim::length, non_negative.plausible(0, 0.03), contact.gauge_depth),
      // Rail heads 50-80 mm wide (136RE 74.6 mm), crowns of 200-400 mm, corners of ~13 mm.
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_head_width", dim::length, positive.plausible(0.03, 0.12), contact.rail_head_width),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_crown_radius", dim::length, positive.plausible(0.05, 2), contact.rail_crown_radius),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_corner_radius", dim::length, positive.plausible(0.002, 0.05), contact.rail_corner_radius),
      TRUCKOPT_OPTIONAL("contact.placement", "track_gauge", dim::length, positive.plausible(0.6, 1.8), contact.placement.track_gauge),
      TRUCKOPT_OPTIONAL("contact.placement", "gauge_depth", dim::length, non_negative.plausible(0, 0.03), contact.placement.gauge_depth),
      // Rails are canted 0 to 1:20 (0.05 rad); 0.1 rad either way is past any tie plate.
      TRUCKOPT_OPTIONAL("contact.placement", "rail_cant", dim::none, any.plausible(-0.1, 0.1), contact.placement.rail_cant),
      // Flange backs 1360 mm (UIC) and 53 in (1346 mm) apart on standard gauge.
      TRUCKOPT_OPTIONAL("contact.placement", "back_to_back", dim::length, positive.plausible(0.5, 1.7), contact.placement.back_to_back),
      // The tape circle lies 70 mm (S1002) or 2 3/4 in (AAR) from the flange back.
      TRUCKOPT_OPTIONAL("contact.placement", "tape_circle_distance", dim::length, positive.plausible(0.03, 0.12), contact.placement.tape_circle_distance),
      TRUCKOPT_OPTIONAL("contact.placement", "nominal_rolling_radius", dim::length, positive.plausible(kMinimumRollingRadius, kMaximumRollingRadius), contact.placement.nominal_rolling_radius),
      // The table's step (0.05 mm in the catalog) and its half range: a wheelset moves at
      // most its flange clearance plus the rails' spread, some 25 mm, either way.
      TRUCKOPT_REQUIRED("contact.grid", "table_step", dim::length, positive.plausible(1e-6, 0.002), contact.table_step),
      TRUCKOPT_REQUIRED("contact.grid", "table_half_range", dim::length, positive.plausible(0.002, kMaximumTableExcursion), contact.table_half_range),

      // A curve entry is tens to hundreds of metres of track; 10 km is a long run.
      TRUCKOPT_REQUIRED("track", "tangent_length", dim::length, non_negative.plausible(0, 1e4), track.tangent_length),
      TRUCKOPT_REQUIRED("track", "spiral_length", dim::length, non_negative.plausible(0, 1e4), track.spiral_length),
      TRUCKOPT_REQUIRED("track", "curve_length", dim::length, non_negative.plausible(0, 1e4), track.curve_length),

      // Seconds to minutes of running (the work limits of input_limits.hpp bound the rest);
      // steps and tolerances have upper bounds only: a small one is costly, not wrong.
      TRUCKOPT_REQUIRED("run", "duration", dim::time, positive.plausible(0, 1e5), simulation.duration),
      TRUCKOPT_OPTIONAL("run", "output_interval", dim::time, positive.plausible(0, 10), simulation.output_interval),
      CaseKey{"run", "integrator", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected bdf, adaptive, rk4 or rk4-thesis", nullptr, nullptr,
              [](const CurveEntryCase& c) { return std::string(to_string(c.simulation.integrator)); },
              [](CurveEntryCase& c, const std::string& t) { return parse_integrator(t, c.simulation.integrator); }},
      TRUCKOPT_OPTIONAL("run", "rk4_step", dim::time, positive.plausible(0, 0.1), simulation.rk4_step),
      TRUCKOPT_OPTIONAL("run", "thesis_off_flange_step", dim::time, positive.plausible(0, 0.1), simulation.thesis_off_flange_step),
      TRUCKOPT_OPTIONAL("run", "thesis_on_flange_step", dim::time, positive.plausible(0, 0.1), simulation.thesis_on_flange_step),
      TRUCKOPT_OPTIONAL("run", "relative_tolerance", dim::none, positive.plausible(0, 0.1), simulation.adaptive.relative_tolerance),
      TRUCKOPT_OPTIONAL("run", "absolute_tolerance", dim::none, positive.plausible(0, 0.1), simulation.adaptive.absolute_tolerance),
      TRUCKOPT_OPTIONAL("run", "max_step", dim::time, positive.plausible(0, 10), simulation.adaptive.max_step),
      TRUCKOPT_OPTIONAL("run", "bdf_relative_tolerance", dim::none, positive.plausible(0, 0.1), simulation.stiff.relative_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_displacement_tolerance", dim::none, positive.plausible(0, 0.1), simulation.stiff.displacement_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_rate_tolerance", dim::none, positive.plausible(0, 0.1), simulation.stiff.rate_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_max_step", dim::time, positive.plausible(0, 10), simulation.stiff.max_step),
      CaseKey{"run", "bdf_max_order", KeyKind::whole_number, false, dim::none, Domain::any, 1, 5, "",
              [](const CurveEntryCase& c) -> double { return c.simulation.stiff.max_order; },
              [](CurveEntryCase& c, double v) { c.simulation.stiff.max_order = static_cast<int>(v); }, nullptr,
              nullptr},
      CaseKey{"run", "bdf_events", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected on or off (or true or false)",
              nullptr, nullptr,
              [](const CurveEntryCase& c) { return std::string(c.simulation.stiff.events ? "on" : "off"); },
              set_events},

      // The model's options beyond the thesis (freight_car.hpp, ModelOptions).
      CaseKey{"model", "track_twist", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected on or off (or true or false)",
              nullptr, nullptr, [](const CurveEntryCase& c) { return std::string(c.track_twist ? "on" : "off"); },
              [](CurveEntryCase& c, const std::string& t) { return set_on_off(c.track_twist, t); }},
      CaseKey{"model", "load_transfer", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected quasi_static or dynamic", nullptr, nullptr,
              [](const CurveEntryCase& c) { return std::string(c.dynamic_load_transfer ? "dynamic" : "quasi_static"); },
              [](CurveEntryCase& c, const std::string& t) {
                if (t != "quasi_static" && t != "dynamic") return false;
                c.dynamic_load_transfer = t == "dynamic";
                return true;
              }},

      // The critical speeds (analysis/stability.hpp, analysis/hunting.hpp). The linear
      // analysis: the profile's slopes at the centre, or a cone of the equivalent conicity
      // at an amplitude of 0.1-20 mm; the friction elements' viscous equivalents at a
      // reference relative velocity (the describing function 4 F_b / (pi v)).
      CaseKey{"stability", "linearisation_profile", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected table_slopes or equivalent_conicity", nullptr, nullptr,
              [](const CurveEntryCase& c) {
                return std::string(c.stability.linearisation.profile == LinearisationOptions::Profile::table_slopes
                                       ? "table_slopes" : "equivalent_conicity");
              },
              set_profile},
      // How a study finds a design's critical speed (objectives/critical_speed.hpp): linear
      // (the default), nonlinear (a limit cycle after a kick on smooth tangent) or track
      // (the hunting onset by 49 CFR 213.333 on FRA class `track_class`'s random tangent).
      CaseKey{"stability", "method", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected linear, nonlinear or track", nullptr, nullptr,
              [](const CurveEntryCase& c) {
                const auto m = c.stability.method;
                return std::string(m == CriticalSpeedOptions::Method::linear      ? "linear"
                                   : m == CriticalSpeedOptions::Method::nonlinear ? "nonlinear"
                                                                                  : "track");
              },
              [](CurveEntryCase& c, const std::string& t) {
                using M = CriticalSpeedOptions::Method;
                if (t != "linear" && t != "nonlinear" && t != "track") return false;
                c.stability.method = t == "linear" ? M::linear : t == "nonlinear" ? M::nonlinear : M::track;
                return true;
              }},
      CaseKey{"stability", "track_class", KeyKind::whole_number, false, dim::none, Domain::any, 1, 6, "",
              [](const CurveEntryCase& c) -> double { return c.stability.track_class; },
              [](CurveEntryCase& c, double v) { c.stability.track_class = static_cast<int>(v); }, nullptr, nullptr},
      CaseKey{"stability", "track_seed", KeyKind::whole_number, false, dim::none, Domain::any, 0, 1000000000, "",
              [](const CurveEntryCase& c) -> double { return static_cast<double>(c.stability.track_seed); },
              [](CurveEntryCase& c, double v) { c.stability.track_seed = static_cast<std::uint64_t>(v); }, nullptr, nullptr},
      // The range a study's critical speed is searched in (m/s; 5-60 by default), and the
      // speeds its linear analysis scans before bisecting.
      TRUCKOPT_OPTIONAL("stability", "speed_low", dim::speed, positive.plausible(0.5, 150), stability.v_low),
      TRUCKOPT_OPTIONAL("stability", "speed_high", dim::speed, positive.plausible(0.5, 150), stability.v_high),
      CaseKey{"stability", "scan_points", KeyKind::whole_number, false, dim::none, Domain::any, 2, 200, "",
              [](const CurveEntryCase& c) -> double { return c.stability.scan_points; },
              [](CurveEntryCase& c, double v) { c.stability.scan_points = static_cast<int>(v); }, nullptr, nullptr},
      TRUCKOPT_OPTIONAL("stability", "conicity_amplitude", dim::length, positive.plausible(1e-4, 0.02), stability.linearisation.conicity_amplitude),
      TRUCKOPT_OPTIONAL("stability", "friction_velocity", dim::speed, positive.plausible(1e-4, 1), stability.linearisation.friction_velocity),
      TRUCKOPT_OPTIONAL("stability", "friction_angular_velocity", dim::angular_rate, positive.plausible(1e-4, 1), stability.linearisation.friction_angular_velocity),
      // The nonlinear search: a lateral kick of the lead truck (up to a flangeway, 30 mm),
      // runs of seconds to minutes, windows of track holding whole kinematic wavelengths,
      // a limit cycle of 0.01-10 mm amplitude that keeps a fraction of its size.
      TRUCKOPT_OPTIONAL("stability", "disturbance", dim::length, positive.plausible(1e-4, 0.03), stability.hunting.disturbance),
      TRUCKOPT_OPTIONAL("stability", "run_duration", dim::time, positive.plausible(1, 600), stability.hunting.duration),
      TRUCKOPT_OPTIONAL("stability", "window", dim::time, positive.plausible(0.1, 60), stability.hunting.window),
      TRUCKOPT_OPTIONAL("stability", "window_distance", dim::length, positive.plausible(1, 1000), stability.hunting.window_distance),
      TRUCKOPT_OPTIONAL("stability", "limit_cycle_amplitude", dim::length, positive.plausible(1e-5, 0.01), stability.hunting.limit_cycle_amplitude),
      TRUCKOPT_OPTIONAL("stability", "limit_cycle_persistence", dim::none, positive.plausible(0.1, 1), stability.hunting.persistence),
      TRUCKOPT_OPTIONAL("stability", "speed_tolerance", dim::speed, positive.plausible(1e-3, 5), stability.hunting.tolerance),
      TRUCKOPT_OPTIONAL("stability", "ramp_deceleration", dim::acceleration, positive.plausible(0.01, 5), stability.hunting.ramp_deceleration),
  };
  return table;
}
#undef TRUCKOPT_OPTIONAL
#undef TRUCKOPT_REQUIRED
#undef TRUCKOPT_QUANTITY

const VehicleParameter& vehicle_parameter(const std::string& path) {
  if (const VehicleParameter* p = find_vehicle_parameter(path)) return *p;
  throw ConfigError("'" + path + "' is not a vehicle parameter (expected e.g. "
                    "vehicle.interaxle.shear_stiffness)");
}

const std::vector<std::string>& documented_case_paths() {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> p = {"name", "track.degree_of_curve", "track.radius", "track.superelevation", "track.irregularities", "track.route",
                                  "run.speed", "run.cant_deficiency", "vehicle.secondary.type", "vehicle.secondary.wedge_damping", "vehicle.wheel_rail.creep_convention", "contact.type", "contact.model", "contact.file",
                                  "contact.profiles_dir", "contact.wheel", "contact.rail",
                                  "contact.rail_gauge_side", "contact.placement", "contact.wheel_flange_back",
                                  "initial.state"};
    for (const CaseKey& k : case_keys()) {
      const std::string group = k.group;
      p.push_back(group.substr(0, group.find('.')) + "." + k.key);
    }
    for (const VehicleParameter& v : vehicle_parameters()) p.push_back(v.path());
    return p;
  }();
  return paths;
}

std::optional<Dimension> case_key_dimension(const std::string& path) {
  std::optional<Dimension> d;
  // The quantities read outside the key table (case_reader.cpp); angles and ratios have no
  // unit to assume.
  if (path == "run.speed") d = dim::speed;
  if (path == "track.radius" || path == "contact.wheel_flange_back") d = dim::length;
  if (const VehicleParameter* v = find_vehicle_parameter(path)) d = v->dimension;
  for (const CaseKey& k : case_keys()) {
    const std::string group = k.group;
    if (k.kind == KeyKind::quantity && group.substr(0, group.find('.')) + "." + k.key == path) d = k.dimension;
  }
  if (d && *d == dim::none) d.reset();
  return d;
}

std::string bare_number_note(const std::string& what, const std::string& value, std::optional<Dimension> d) {
  if (!d || value.empty()) return "";
  char* end = nullptr;
  std::strtod(value.c_str(), &end);
  if (end != value.c_str() + value.size() || std::isspace(static_cast<unsigned char>(value[0]))) return "";
  return what + " has no unit: read as " + value + " " + si_unit(*d) + " (SI)";
}

std::vector<std::string> case_section_keys(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> keys;
  for (const std::string& p : documented_case_paths()) {
    if (p.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string next = p.substr(prefix.size(), p.find('.', prefix.size()) - prefix.size());
    if (std::find(keys.begin(), keys.end(), next) == keys.end()) keys.push_back(next);
  }
  return keys;
}

std::vector<std::string> keys_displaced_by(const std::string& path, const YAML::Node& root) {
  const auto present = [&](const char* section, const char* key) {
    return root.IsMap() && root[section] && root[section].IsMap() && root[section][key];
  };
  const bool numeric_speed = present("run", "speed") && !(root["run"]["speed"].IsScalar() &&
                                                           root["run"]["speed"].Scalar() == "balance");
  std::vector<std::string> dropped;
  if (path == "track.radius" && present("track", "degree_of_curve")) dropped.push_back("track.degree_of_curve");
  if (path == "track.degree_of_curve" && present("track", "radius")) dropped.push_back("track.radius");
  if (path == "track.superelevation" && numeric_speed && present("run", "cant_deficiency"))
    dropped.push_back("run.cant_deficiency");
  if (path == "run.cant_deficiency" && numeric_speed && present("track", "superelevation"))
    dropped.push_back("track.superelevation");
  return dropped;
}

}  // namespace truckopt
