#include "input/config.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "input/catalog.hpp"
#include "input/profile_io.hpp"
#include "input/profile_table.hpp"
#include "contact/profiles.hpp"
#include "contact/rigid_contact.hpp"
#include "input/units.hpp"
#include "input/yaml_section.hpp"

#include <fmt/format.h>

namespace truckopt {
namespace {

constexpr double kFoot = 0.3048;


// Every parameter once: where it sits in the case file, its dimension and bound, and the
// member it fills. Reading a case and writing config.resolved.yaml both walk these tables.
enum class Variant { any, viscous, coulomb };
template <class T>
struct Field {
  const char* section;
  const char* key;
  Dimension dimension;
  Bound bound;
  double& (*member)(T&);
  Variant only = Variant::any;
};
using VehicleField = Field<VehicleParams>;

#define TRUCKOPT_FIELD_ONLY(T, section, key, dimension, bound, member, only)          \
  Field<T> {                                                                          \
    section, key, dimension, bound, [](T& p) -> double& { return p.member; }, only    \
  }
#define TRUCKOPT_FIELD(section, key, dimension, bound, member) \
  TRUCKOPT_FIELD_ONLY(VehicleParams, section, key, dimension, bound, member, Variant::any)
const VehicleField kVehicleFields[] = {
    TRUCKOPT_FIELD("wheelset", "mass", dim::mass, Bound::positive, wheelset_mass),
    TRUCKOPT_FIELD("wheelset", "spin_inertia", dim::inertia, Bound::positive, wheelset_spin_inertia),
    TRUCKOPT_FIELD("wheelset", "yaw_inertia", dim::inertia, Bound::positive, wheelset_yaw_inertia),
    TRUCKOPT_FIELD("wheelset", "half_contact_spacing", dim::length, Bound::positive, half_contact_spacing),
    TRUCKOPT_FIELD("truck", "sideframe_mass", dim::mass, Bound::positive, sideframe_mass),
    TRUCKOPT_FIELD("truck", "sideframe_yaw_inertia", dim::inertia, Bound::positive, sideframe_yaw_inertia),
    TRUCKOPT_FIELD("truck", "bolster_mass", dim::mass, Bound::positive, bolster_mass),
    TRUCKOPT_FIELD("truck", "bolster_roll_inertia", dim::inertia, Bound::positive, bolster_roll_inertia),
    TRUCKOPT_FIELD("truck", "bolster_yaw_inertia", dim::inertia, Bound::positive, bolster_yaw_inertia),
    TRUCKOPT_FIELD("truck", "half_wheelbase", dim::length, Bound::positive, half_wheelbase),
    TRUCKOPT_FIELD("truck", "half_sideframe_spacing", dim::length, Bound::positive, half_sideframe_spacing),
    TRUCKOPT_FIELD("truck", "sideframe_cg_height", dim::length, Bound::non_negative, sideframe_cg_height),
    TRUCKOPT_FIELD("truck", "bolster_cg_height", dim::length, Bound::non_negative, bolster_cg_height),
    TRUCKOPT_FIELD("carbody", "mass", dim::mass, Bound::positive, carbody_mass),
    TRUCKOPT_FIELD("carbody", "roll_inertia", dim::inertia, Bound::positive, carbody_roll_inertia),
    TRUCKOPT_FIELD("carbody", "yaw_inertia", dim::inertia, Bound::positive, carbody_yaw_inertia),
    TRUCKOPT_FIELD("carbody", "cg_height", dim::length, Bound::non_negative, carbody_cg_height),
    TRUCKOPT_FIELD("carbody", "hinge_height", dim::length, Bound::non_negative, hinge_height),
    TRUCKOPT_FIELD("carbody", "half_truck_spacing", dim::length, Bound::positive, half_truck_spacing),
    TRUCKOPT_FIELD("primary", "longitudinal_stiffness", dim::stiffness, Bound::non_negative, primary_longitudinal.stiffness),
    TRUCKOPT_FIELD("primary", "longitudinal_damping", dim::damping, Bound::non_negative, primary_longitudinal.damping),
    TRUCKOPT_FIELD("primary", "lateral_stiffness", dim::stiffness, Bound::non_negative, primary_lateral.stiffness),
    TRUCKOPT_FIELD("primary", "lateral_damping", dim::damping, Bound::non_negative, primary_lateral.damping),
    TRUCKOPT_FIELD("interaxle", "shear_stiffness", dim::stiffness, Bound::non_negative, interaxle_shear_stiffness),
    TRUCKOPT_FIELD("interaxle", "bending_stiffness", dim::moment, Bound::non_negative, interaxle_bending_stiffness),
    TRUCKOPT_FIELD("secondary", "lateral_stiffness", dim::stiffness, Bound::non_negative, secondary_lateral.stiffness),
    TRUCKOPT_FIELD("secondary", "vertical_stiffness", dim::stiffness, Bound::non_negative, secondary_vertical.stiffness),
    TRUCKOPT_FIELD("secondary", "warp_stiffness", dim::moment, Bound::non_negative, warp.stiffness),
    TRUCKOPT_FIELD("secondary", "centreplate_stiffness", dim::moment, Bound::non_negative, centreplate.stiffness),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "lateral_damping", dim::damping, Bound::non_negative, secondary_lateral.damping, Variant::viscous),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "vertical_damping", dim::damping, Bound::non_negative, secondary_vertical.damping, Variant::viscous),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "warp_damping", dim::rotational_damping, Bound::non_negative, warp.damping, Variant::viscous),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "centreplate_damping", dim::rotational_damping, Bound::non_negative, centreplate.damping, Variant::viscous),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "lateral_breakout", dim::force, Bound::non_negative, secondary_lateral.breakout, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "vertical_breakout", dim::force, Bound::non_negative, secondary_vertical.breakout, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "warp_breakout", dim::moment, Bound::non_negative, warp.breakout, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "centreplate_breakout", dim::moment, Bound::non_negative, centreplate.breakout, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "lateral_band", dim::speed, Bound::positive, secondary_lateral.band, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "vertical_band", dim::speed, Bound::positive, secondary_vertical.band, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "warp_band", dim::angular_rate, Bound::positive, warp.band, Variant::coulomb),
    TRUCKOPT_FIELD_ONLY(VehicleParams, "secondary", "centreplate_band", dim::angular_rate, Bound::positive, centreplate.band, Variant::coulomb),
    TRUCKOPT_FIELD("wheel_rail", "creep_lateral", dim::force, Bound::non_negative, creep.lateral),
    TRUCKOPT_FIELD("wheel_rail", "creep_lateral_spin", dim::moment, Bound::non_negative, creep.lateral_spin),
    TRUCKOPT_FIELD("wheel_rail", "creep_spin", dim::moment_length, Bound::non_negative, creep.spin),
    TRUCKOPT_FIELD("wheel_rail", "creep_longitudinal", dim::force, Bound::non_negative, creep.longitudinal),
    TRUCKOPT_FIELD("wheel_rail", "friction_coefficient", dim::none, Bound::non_negative, friction_coefficient),
    TRUCKOPT_FIELD("wheel_rail", "rail_lateral_stiffness", dim::stiffness, Bound::non_negative, rail_lateral_stiffness),
    TRUCKOPT_FIELD("wheel_rail", "rail_lateral_damping", dim::damping, Bound::non_negative, rail_lateral_damping),
};
#undef TRUCKOPT_FIELD
const char* const kVehicleSections[] = {"wheelset", "truck", "carbody", "primary",
                                        "interaxle", "secondary", "wheel_rail"};

bool uses_coulomb(const VehicleParams& p) {
  return p.secondary_lateral.breakout > 0 || p.secondary_vertical.breakout > 0 ||
         p.warp.breakout > 0 || p.centreplate.breakout > 0;
}

bool applies(const VehicleField& f, Variant secondary) {
  return f.only == Variant::any || f.only == secondary;
}

VehicleParams read_vehicle(Section v) {
  VehicleParams p;
  for (const char* name : kVehicleSections) {
    Section s = v.child(name);
    Variant secondary = Variant::any;
    if (std::string(name) == "secondary") {
      const std::string type = s.text("type");
      if (type != "viscous" && type != "coulomb")
        s.fail("type", s.raw("type"), "expected 'viscous' or 'coulomb'");
      secondary = type == "coulomb" ? Variant::coulomb : Variant::viscous;
    }
    for (const VehicleField& f : kVehicleFields)
      if (name == std::string(f.section) && applies(f, secondary))
        f.member(p) = s.quantity(f.key, f.dimension, f.bound);
    if (std::string(name) == "wheel_rail" && p.rail_lateral_damping > 0.0 &&
        !(p.rail_lateral_stiffness > 0.0))
      s.fail("rail_lateral_damping", s.raw("rail_lateral_damping"),
             "needs a positive rail_lateral_stiffness (zero stiffness means rigid rails)");
    s.finish();
  }
  v.finish();
  return p;
}

void emit_vehicle(YAML::Emitter& e, VehicleParams p) {
  const Variant secondary = uses_coulomb(p) ? Variant::coulomb : Variant::viscous;
  e << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  for (const char* name : kVehicleSections) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    if (std::string(name) == "secondary")
      e << YAML::Key << "type" << YAML::Value
        << (secondary == Variant::coulomb ? "coulomb" : "viscous");
    for (const VehicleField& f : kVehicleFields)
      if (name == std::string(f.section) && applies(f, secondary))
        e << YAML::Key << f.key << YAML::Value << f.member(p);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

#define TRUCKOPT_WHEEL(key, dimension, bound) \
  TRUCKOPT_FIELD_ONLY(ContactSpec, "new_freight_wheel", #key, dimension, bound, key, Variant::any)
const Field<ContactSpec> kNewWheelFields[] = {
    TRUCKOPT_WHEEL(wheel_radius, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(taper, dim::none, Bound::positive),
    TRUCKOPT_WHEEL(flange_angle, dim::none, Bound::positive),
    TRUCKOPT_WHEEL(flange_height, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(throat_radius, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(flange_clearance, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(track_gauge, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(gauge_depth, dim::length, Bound::non_negative),
    TRUCKOPT_WHEEL(rail_head_width, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(rail_crown_radius, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(rail_corner_radius, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(table_step, dim::length, Bound::positive),
    TRUCKOPT_WHEEL(table_half_range, dim::length, Bound::positive),
};
#undef TRUCKOPT_WHEEL

#define TRUCKOPT_PLACE(key, member, dimension, bound) \
  TRUCKOPT_FIELD_ONLY(WheelsetPlacement, "profiles", key, dimension, bound, member, Variant::any)
const Field<WheelsetPlacement> kPlacementFields[] = {
    TRUCKOPT_PLACE("track_gauge", track_gauge, dim::length, Bound::positive),
    TRUCKOPT_PLACE("gauge_depth", gauge_depth, dim::length, Bound::non_negative),
    TRUCKOPT_PLACE("rail_cant", rail_cant, dim::none, Bound::any),
    TRUCKOPT_PLACE("back_to_back", back_to_back, dim::length, Bound::positive),
    TRUCKOPT_PLACE("tape_circle_distance", tape_circle_distance, dim::length, Bound::positive),
    TRUCKOPT_PLACE("nominal_rolling_radius", nominal_rolling_radius, dim::length, Bound::positive),
};
#undef TRUCKOPT_PLACE
#undef TRUCKOPT_FIELD_ONLY

ContactSpec read_contact(Section s, const std::string& base_dir) {
  ContactSpec c;
  c.type = s.text("type");
  c.flange_contact_angle =
      s.quantity_or("flange_contact_angle", dim::none, Bound::positive, c.flange_contact_angle);
  if (c.type == "table") {
    std::string f = s.text("file");
    if (!f.empty() && f[0] != '/' && !base_dir.empty()) f = base_dir + "/" + f;
    c.file = f;
  } else if (c.type == "new_freight_wheel") {
    for (const Field<ContactSpec>& f : kNewWheelFields)
      f.member(c) = s.quantity(f.key, f.dimension, f.bound);
    if (!(c.flange_angle < 1.5))
      s.fail("flange_angle", s.raw("flange_angle"), "must be below 86 degrees");
  } else if (c.type == "profiles") {
    c.profiles_dir = s.text_or("profiles_dir", "");
    c.wheel_file = s.text("wheel");
    c.rail_file = s.text("rail");
    c.rail_gauge_side = s.text_or("rail_gauge_side", c.rail_gauge_side);
    c.wheel_flange_back = s.optional_quantity("wheel_flange_back", dim::length, Bound::any);
    if (c.rail_gauge_side != "negative" && c.rail_gauge_side != "positive")
      s.fail("rail_gauge_side", s.raw("rail_gauge_side"), "expected negative or positive");
    c.placement_preset = s.text_or("placement", c.placement_preset);
    try {
      c.placement = placement_preset(c.placement_preset);
    } catch (const std::invalid_argument& e) {
      s.fail("placement", s.raw("placement"), e.what());
    }
    for (const Field<WheelsetPlacement>& f : kPlacementFields)
      f.member(c.placement) = s.quantity_or(f.key, f.dimension, f.bound, f.member(c.placement));
    std::string why;
    if (!c.placement.IsValid(&why))
      s.fail("placement", s.has("placement") ? s.raw("placement") : YAML::Node(), why);
    c.table_step = s.quantity("table_step", dim::length, Bound::positive);
    c.table_half_range = s.quantity("table_half_range", dim::length, Bound::positive);
  } else {
    s.fail("type", s.raw("type"), "expected 'new_freight_wheel', 'profiles' or 'table'");
  }
  s.finish();
  return c;
}

ContactTableData read_table_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open contact table");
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

double curvature_from_degree(double degree_of_curve) {
  // Chord definition (thesis section 2.4, SUBROUTINE INITIAL): a 100 ft chord subtends the
  // degree of curve, so 1/R = sin(D/2) / 50 ft.
  return std::sin(0.5 * degree_of_curve) / (50.0 * kFoot);
}

}  // namespace

namespace {

std::string resolved_numbers(const ContactSpec& c) {
  const WheelsetPlacement& p = c.placement;
  return fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", p.track_gauge,
                     p.gauge_depth, p.rail_cant, p.back_to_back, p.tape_circle_distance,
                     p.nominal_rolling_radius, c.table_step, c.table_half_range);
}

std::string in_dir(const std::string& dir, const std::string& file) {
  if (dir.empty() || (!file.empty() && file[0] == '/')) return file;
  return dir + "/" + file;
}

}  // namespace

ContactTableData build_contact_table(const ContactSpec& c) {
  if (c.type == "table") return read_table_file(c.file);
  if (c.type == "profiles") {
    ProfilePair pair;
    pair.wheel_file = in_dir(c.profiles_dir, c.wheel_file);
    pair.rail_file = in_dir(c.profiles_dir, c.rail_file);
    pair.rail_gauge_side = c.rail_gauge_side == "positive" ? GaugeSide::positive_y : GaugeSide::negative_y;
    pair.placement = c.placement;
    pair.wheel_flange_back = c.wheel_flange_back;
    pair.options.step = c.table_step;
    pair.options.max_shift = c.table_half_range;
    // Built once per process for each distinct spec: an optimisation reads its cases once
    // but may build many cars from them.
    static std::mutex mutex;
    static std::map<std::string, ContactTableData> cache;
    const std::string key = pair.wheel_file + "|" + pair.rail_file + "|" + c.rail_gauge_side + "|" +
                            resolved_numbers(c) + "|" +
                            (c.wheel_flange_back ? fmt::format("{:.17g}", *c.wheel_flange_back) : "end");
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    try {
      ContactTableData d = build_profile_table(pair).table.data;
      return cache.emplace(key, std::move(d)).first->second;
    } catch (const ProfileFormatError& e) {
      throw ConfigError(e.what());
    } catch (const std::exception& e) {
      throw ConfigError("contact: " + std::string(e.what()));
    }
  }
  NewRailShape rail;
  rail.gauge_face_position = 0.5 * c.track_gauge;
  rail.head_width = c.rail_head_width;
  rail.crown_radius = c.rail_crown_radius;
  rail.corner_radius = c.rail_corner_radius;
  NewWheelShape wheel;
  wheel.tape_line_radius = c.wheel_radius;
  wheel.taper = c.taper;
  wheel.flange_angle = c.flange_angle;
  wheel.flange_height = c.flange_height;
  wheel.throat_radius = c.throat_radius;
  // Tape line over the crown point whose slope equals the taper: the centred wheelset
  // then rolls on its tape-line radius.
  wheel.tape_line_position = rail.gauge_face_position + 0.5 * rail.head_width -
                             rail.crown_radius * std::sin(std::atan(c.taper));
  wheel.flank_position = flank_position_for_clearance(wheel, rail, c.flange_clearance, c.gauge_depth);
  RigidContactOptions opt;
  opt.step = c.table_step;
  opt.max_shift = c.table_half_range;
  try {
    ContactTableData d =
        solve_rigid_contact(NewWheelProfile(wheel), NewRailProfile(rail), opt).data;
    d.source = "new freight wheel on new rail (analytic)";
    return d;
  } catch (const std::exception& e) {
    throw ConfigError(std::string("contact: ") + e.what());
  }
}

FreightCar CurveEntryCase::make_car() const {
  auto table = std::make_shared<const ContactTable>(contact_table, contact.flange_contact_angle);
  return FreightCar(vehicle, Track(track), table, run);
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), path);
}

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  // Walk the existing tree: the key must already be there (every parameter of a case is
  // spelled out), so a typo is caught here rather than silently added.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next || !next.IsMap())
      throw ConfigError(source + ": --set '" + key + "': no section '" + parts[i] + "'");
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (!parent[parts.back()])
    throw ConfigError(source + ": --set '" + key + "': unknown key");
  parent[parts.back()] = value;
}

CurveEntryCase read_case(const YAML::Node& root_node, const std::string& source) {
  CurveEntryCase c;
  std::string base_dir;
  const auto slash = source.find_last_of('/');
  if (slash != std::string::npos) base_dir = source.substr(0, slash);
  Section root(root_node, "", source);
  c.name = root.text_or("name", "curve entry");
  c.vehicle = read_vehicle(root.child("vehicle"));
  c.contact = read_contact(root.child("contact"), base_dir);

  Section tr = root.child("track");
  c.track.tangent_length = tr.quantity("tangent_length", dim::length, Bound::non_negative);
  c.track.spiral_length = tr.quantity("spiral_length", dim::length, Bound::non_negative);
  c.track.curve_length = tr.quantity("curve_length", dim::length, Bound::non_negative);
  const bool by_degree = tr.has("degree_of_curve"), by_radius = tr.has("radius");
  if (by_degree && by_radius)
    tr.fail("radius", tr.raw("radius"), "give either degree_of_curve or radius, not both");
  double curvature = 0.0;
  if (by_degree) {
    c.curve.degree_of_curve = tr.quantity("degree_of_curve", dim::none, Bound::non_negative);
    if (!(c.curve.degree_of_curve < M_PI))
      tr.fail("degree_of_curve", tr.raw("degree_of_curve"), "must be below 180 degrees");
    curvature = curvature_from_degree(c.curve.degree_of_curve);
  } else if (by_radius) {
    curvature = 1.0 / tr.quantity("radius", dim::length, Bound::positive);
    c.curve.degree_of_curve = 2.0 * std::asin(std::min(1.0, 50.0 * kFoot * curvature));
  }
  c.curve.radius = curvature > 0 ? 1.0 / curvature : INFINITY;
  const std::optional<double> superelevation =
      tr.optional_quantity("superelevation", dim::none, Bound::any);
  tr.finish();

  Section run = root.child("run");
  const std::optional<double> cant = run.optional_quantity("cant_deficiency", dim::none, Bound::any);
  const YAML::Node speed_node = run.raw("speed");
  const bool balance = speed_node.IsScalar() && speed_node.Scalar() == "balance";
  if (balance) {
    if (!superelevation)
      run.fail("speed", speed_node, "'balance' needs track.superelevation");
    if (!(curvature > 0.0)) run.fail("speed", speed_node, "'balance' needs a curve");
    const double phi = *superelevation + cant.value_or(0.0);
    if (!(phi > 0.0)) run.fail("speed", speed_node, "no balancing speed for this superelevation");
    c.run.speed = std::sqrt(kGravity * phi / curvature);
    c.curve.superelevation = *superelevation;
  } else {
    c.run.speed = run.quantity("speed", dim::speed, Bound::positive);
    if (superelevation && cant)
      run.fail("cant_deficiency", run.raw("cant_deficiency"),
               "over-determined: with a given speed and track.superelevation the cant "
               "deficiency follows; remove one");
    c.curve.superelevation =
        superelevation ? *superelevation
                       : c.run.speed * c.run.speed * curvature / kGravity - cant.value_or(0.0);
  }
  c.curve.cant_deficiency = c.run.speed * c.run.speed * curvature / kGravity - c.curve.superelevation;
  c.curve.balancing_speed =
      curvature > 0 && c.curve.superelevation > 0 ? std::sqrt(kGravity * c.curve.superelevation / curvature) : 0.0;
  c.track.curvature = curvature;
  c.track.superelevation = c.curve.superelevation;
  {
    std::string why;
    if (!c.track.IsValid(&why)) throw ConfigError(where(source, root_node["track"]) + ": track: " + why);
  }
  // The lead truck starts at s = 0 (SUBROUTINE CURVE: DIS(1) = 0, DIS(2) = -L).
  c.run.carbody_start_position = -c.vehicle.half_truck_spacing;

  SimulationOptions& so = c.simulation;
  so.duration = run.quantity("duration", dim::time, Bound::positive);
  so.output_interval = run.quantity_or("output_interval", dim::time, Bound::positive, so.output_interval);
  const std::string integrator = run.text_or("integrator", "bdf");
  if (!parse_integrator(integrator, so.integrator))
    run.fail("integrator", run.raw("integrator"), "expected bdf, adaptive, rk4 or rk4-thesis");
  so.rk4_step = run.quantity_or("rk4_step", dim::time, Bound::positive, so.rk4_step);
  so.thesis_off_flange_step =
      run.quantity_or("thesis_off_flange_step", dim::time, Bound::positive, so.thesis_off_flange_step);
  so.thesis_on_flange_step =
      run.quantity_or("thesis_on_flange_step", dim::time, Bound::positive, so.thesis_on_flange_step);
  so.adaptive.relative_tolerance = run.quantity_or("relative_tolerance", dim::none, Bound::positive,
                                                   so.adaptive.relative_tolerance);
  so.adaptive.absolute_tolerance = run.quantity_or("absolute_tolerance", dim::none, Bound::positive,
                                                   so.adaptive.absolute_tolerance);
  so.adaptive.max_step = run.quantity_or("max_step", dim::time, Bound::positive, so.adaptive.max_step);
  StiffOptions& st = so.stiff;
  st.relative_tolerance =
      run.quantity_or("bdf_relative_tolerance", dim::none, Bound::positive, st.relative_tolerance);
  st.displacement_tolerance = run.quantity_or("bdf_displacement_tolerance", dim::none,
                                              Bound::positive, st.displacement_tolerance);
  st.rate_tolerance =
      run.quantity_or("bdf_rate_tolerance", dim::none, Bound::positive, st.rate_tolerance);
  st.max_step = run.quantity_or("bdf_max_step", dim::time, Bound::positive, st.max_step);
  st.max_order = run.whole_number_or("bdf_max_order", 1, 5, st.max_order);
  const std::string events = run.text_or("bdf_events", st.events ? "on" : "off");
  if (events != "on" && events != "off") run.fail("bdf_events", run.raw("bdf_events"), "expected on or off");
  st.events = events == "on";
  run.finish();

  if (root.has("initial")) {
    Section ini = root.child("initial");
    const YAML::Node st = ini.raw("state");
    if (!st.IsSequence() || st.size() != static_cast<std::size_t>(kStateCount))
      ini.fail("state", st, "expected a list of 46 numbers in SI (the Appendix C order)");
    c.initial = State::Zero();
    for (int k = 0; k < kStateCount; ++k) {
      try {
        (*c.initial)[k] = st[k].as<double>();
      } catch (const YAML::Exception&) {
        ini.fail("state", st[k], "expected a number");
      }
    }
    ini.finish();
  }
  root.finish();

  std::string why;
  if (!c.vehicle.IsValid(&why)) throw ConfigError(source + ": vehicle: " + why);
  c.contact_table = build_contact_table(c.contact);
  return c;
}

std::function<double&(VehicleParams&)> vehicle_parameter(const std::string& path) {
  for (const VehicleField& f : kVehicleFields)
    if (path == std::string("vehicle.") + f.section + "." + f.key) return f.member;
  throw ConfigError("'" + path + "' is not a vehicle parameter (expected e.g. "
                    "vehicle.interaxle.shear_stiffness)");
}

Dimension vehicle_parameter_dimension(const std::string& path) {
  for (const VehicleField& f : kVehicleFields)
    if (path == std::string("vehicle.") + f.section + "." + f.key) return f.dimension;
  throw ConfigError("'" + path + "' is not a vehicle parameter");
}

CurveEntryCase read_case_from_cli(const std::string& file, const std::vector<std::string>& overrides) {
  const std::string source = file.empty() ? "<embedded baseline>" : file;
  YAML::Node root = file.empty() ? parse_yaml(catalog_yaml("baseline"), source) : load_yaml_file(file);
  for (const std::string& o : overrides) apply_override(root, o, source);
  return read_case(root, source);
}

std::string resolved_yaml(const CurveEntryCase& c) {
  const VehicleParams& p = c.vehicle;
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::Comment("Every parameter of this run, in SI units; this file can be run again.");
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  auto kv = [&](const char* k, double v) { e << YAML::Key << k << YAML::Value << v; };
  emit_vehicle(e, p);

  const ContactSpec& cs = c.contact;
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << cs.type;
  kv("flange_contact_angle", cs.flange_contact_angle);
  if (cs.type == "table") {
    e << YAML::Key << "file" << YAML::Value << cs.file;
  } else if (cs.type == "profiles") {
    e << YAML::Key << "profiles_dir" << YAML::Value << cs.profiles_dir;
    e << YAML::Key << "wheel" << YAML::Value << cs.wheel_file;
    e << YAML::Key << "rail" << YAML::Value << cs.rail_file;
    e << YAML::Key << "rail_gauge_side" << YAML::Value << cs.rail_gauge_side;
    if (cs.wheel_flange_back) kv("wheel_flange_back", *cs.wheel_flange_back);
    e << YAML::Key << "placement" << YAML::Value << cs.placement_preset;
    WheelsetPlacement copy = cs.placement;
    for (const Field<WheelsetPlacement>& f : kPlacementFields) kv(f.key, f.member(copy));
    kv("table_step", cs.table_step);
    kv("table_half_range", cs.table_half_range);
  } else {
    ContactSpec copy = cs;
    for (const Field<ContactSpec>& f : kNewWheelFields) kv(f.key, f.member(copy));
  }
  e << YAML::EndMap;

  e << YAML::Key << "track" << YAML::Value << YAML::BeginMap;
  kv("tangent_length", c.track.tangent_length);
  kv("spiral_length", c.track.spiral_length);
  kv("curve_length", c.track.curve_length);
  if (c.track.curvature > 0) kv("radius", 1.0 / c.track.curvature);
  kv("superelevation", c.track.superelevation);
  e << YAML::EndMap;
  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  kv("speed", c.run.speed);
  kv("duration", c.simulation.duration);
  kv("output_interval", c.simulation.output_interval);
  e << YAML::Key << "integrator" << YAML::Value << to_string(c.simulation.integrator);
  kv("rk4_step", c.simulation.rk4_step);
  kv("thesis_off_flange_step", c.simulation.thesis_off_flange_step);
  kv("thesis_on_flange_step", c.simulation.thesis_on_flange_step);
  kv("relative_tolerance", c.simulation.adaptive.relative_tolerance);
  kv("absolute_tolerance", c.simulation.adaptive.absolute_tolerance);
  kv("max_step", c.simulation.adaptive.max_step);
  kv("bdf_relative_tolerance", c.simulation.stiff.relative_tolerance);
  kv("bdf_displacement_tolerance", c.simulation.stiff.displacement_tolerance);
  kv("bdf_rate_tolerance", c.simulation.stiff.rate_tolerance);
  kv("bdf_max_step", c.simulation.stiff.max_step);
  kv("bdf_max_order", c.simulation.stiff.max_order);
  e << YAML::Key << "bdf_events" << YAML::Value << (c.simulation.stiff.events ? "on" : "off");
  e << YAML::EndMap;
  if (c.initial) {
    e << YAML::Key << "initial" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "state" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < kStateCount; ++k) e << (*c.initial)[k];
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace truckopt
