#include "input/case_schema.hpp"

#include "input/config_error.hpp"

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

bool set_events(CurveEntryCase& c, const std::string& t) {
  if (t != "on" && t != "off") return false;
  c.simulation.stiff.events = t == "on";
  return true;
}

}  // namespace

const std::vector<CaseKey>& case_keys() {
  static const std::vector<CaseKey> table = {
      TRUCKOPT_OPTIONAL("contact", "flange_contact_angle", dim::none, positive, contact.flange_contact_angle),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "wheel_radius", dim::length, positive, contact.wheel_radius),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "taper", dim::none, positive, contact.taper),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_angle", dim::none, positive, contact.flange_angle),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_height", dim::length, positive, contact.flange_height),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "throat_radius", dim::length, positive, contact.throat_radius),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "flange_clearance", dim::length, positive, contact.flange_clearance),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "track_gauge", dim::length, positive, contact.track_gauge),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "gauge_depth", dim::length, non_negative, contact.gauge_depth),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_head_width", dim::length, positive, contact.rail_head_width),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_crown_radius", dim::length, positive, contact.rail_crown_radius),
      TRUCKOPT_REQUIRED("contact.new_freight_wheel", "rail_corner_radius", dim::length, positive, contact.rail_corner_radius),
      TRUCKOPT_OPTIONAL("contact.placement", "track_gauge", dim::length, positive, contact.placement.track_gauge),
      TRUCKOPT_OPTIONAL("contact.placement", "gauge_depth", dim::length, non_negative, contact.placement.gauge_depth),
      TRUCKOPT_OPTIONAL("contact.placement", "rail_cant", dim::none, any, contact.placement.rail_cant),
      TRUCKOPT_OPTIONAL("contact.placement", "back_to_back", dim::length, positive, contact.placement.back_to_back),
      TRUCKOPT_OPTIONAL("contact.placement", "tape_circle_distance", dim::length, positive, contact.placement.tape_circle_distance),
      TRUCKOPT_OPTIONAL("contact.placement", "nominal_rolling_radius", dim::length, positive, contact.placement.nominal_rolling_radius),
      TRUCKOPT_REQUIRED("contact.grid", "table_step", dim::length, positive, contact.table_step),
      TRUCKOPT_REQUIRED("contact.grid", "table_half_range", dim::length, positive, contact.table_half_range),

      TRUCKOPT_REQUIRED("track", "tangent_length", dim::length, non_negative, track.tangent_length),
      TRUCKOPT_REQUIRED("track", "spiral_length", dim::length, non_negative, track.spiral_length),
      TRUCKOPT_REQUIRED("track", "curve_length", dim::length, non_negative, track.curve_length),

      TRUCKOPT_REQUIRED("run", "duration", dim::time, positive, simulation.duration),
      TRUCKOPT_OPTIONAL("run", "output_interval", dim::time, positive, simulation.output_interval),
      CaseKey{"run", "integrator", KeyKind::choice, false, dim::none, Domain::any, 0, 0,
              "expected bdf, adaptive, rk4 or rk4-thesis", nullptr, nullptr,
              [](const CurveEntryCase& c) { return std::string(to_string(c.simulation.integrator)); },
              [](CurveEntryCase& c, const std::string& t) { return parse_integrator(t, c.simulation.integrator); }},
      TRUCKOPT_OPTIONAL("run", "rk4_step", dim::time, positive, simulation.rk4_step),
      TRUCKOPT_OPTIONAL("run", "thesis_off_flange_step", dim::time, positive, simulation.thesis_off_flange_step),
      TRUCKOPT_OPTIONAL("run", "thesis_on_flange_step", dim::time, positive, simulation.thesis_on_flange_step),
      TRUCKOPT_OPTIONAL("run", "relative_tolerance", dim::none, positive, simulation.adaptive.relative_tolerance),
      TRUCKOPT_OPTIONAL("run", "absolute_tolerance", dim::none, positive, simulation.adaptive.absolute_tolerance),
      TRUCKOPT_OPTIONAL("run", "max_step", dim::time, positive, simulation.adaptive.max_step),
      TRUCKOPT_OPTIONAL("run", "bdf_relative_tolerance", dim::none, positive, simulation.stiff.relative_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_displacement_tolerance", dim::none, positive, simulation.stiff.displacement_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_rate_tolerance", dim::none, positive, simulation.stiff.rate_tolerance),
      TRUCKOPT_OPTIONAL("run", "bdf_max_step", dim::time, positive, simulation.stiff.max_step),
      CaseKey{"run", "bdf_max_order", KeyKind::whole_number, false, dim::none, Domain::any, 1, 5, "",
              [](const CurveEntryCase& c) -> double { return c.simulation.stiff.max_order; },
              [](CurveEntryCase& c, double v) { c.simulation.stiff.max_order = static_cast<int>(v); }, nullptr,
              nullptr},
      CaseKey{"run", "bdf_events", KeyKind::choice, false, dim::none, Domain::any, 0, 0, "expected on or off",
              nullptr, nullptr,
              [](const CurveEntryCase& c) { return std::string(c.simulation.stiff.events ? "on" : "off"); },
              set_events},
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
    std::vector<std::string> p = {"name", "track.degree_of_curve", "track.radius", "track.superelevation",
                                  "run.speed", "run.cant_deficiency", "contact.type", "contact.file",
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
