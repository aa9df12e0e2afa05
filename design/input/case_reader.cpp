#include "input/input_limits.hpp"
#include "input/case_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "input/case_schema.hpp"
#include "input/case_source.hpp"
#include "input/input_notes.hpp"
#include "input/irregularity_reader.hpp"
#include "input/track_reader.hpp"
#include "input/catalog.hpp"
#include "input/profile_table.hpp"
#include "input/units.hpp"
#include "input/yaml_section.hpp"

namespace truckopt {
namespace {

// Reads the keys of `group` (case_schema.hpp) from `s` into `c`.
void read_keys(Section& s, const std::string& group, CurveEntryCase& c) {
  for (const CaseKey& k : case_keys()) {
    if (group != k.group) continue;
    switch (k.kind) {
      case KeyKind::quantity:
        k.set_number(c, k.required ? s.quantity(k.key, k.dimension, k.domain)
                                   : s.quantity_or(k.key, k.dimension, k.domain, k.number(c)));
        break;
      case KeyKind::whole_number:
        k.set_number(c, s.whole_number_or(k.key, k.lower, k.upper, static_cast<int>(k.number(c))));
        break;
      case KeyKind::choice:
        if (s.has(k.key) && !k.set_choice(c, s.text(k.key))) s.fail(k.key, s.raw(k.key), k.expected);
        break;
    }
  }
}

// A section of the case, its keys checked before any is read: the first unknown key is
// the error (case_section_keys: every documented key of that section).
Section case_section(Section& parent, const std::string& key) {
  Section s = parent.child(key);
  s.expect(case_section_keys(parent.full(key)));
  return s;
}

bool parse_creep_convention(const std::string& text, CreepConvention& out) {
  for (CreepConvention c : {CreepConvention::patch, CreepConvention::wheel_load, CreepConvention::thesis})
    if (text == to_string(c)) {
      out = c;
      return true;
    }
  return false;
}

// `creep_convention` receives the node of vehicle.wheel_rail.creep_convention (null when
// the case leaves it to the contact model: see apply_creep_convention).
VehicleParams read_vehicle(Section v, YAML::Node& creep_convention) {
  VehicleParams p;
  for (const char* name : kVehicleSections) {
    // A section whose every key has a default (side_bearing) may be left out.
    const bool optional = std::none_of(vehicle_parameters().begin(), vehicle_parameters().end(),
                                       [&](const VehicleParameter& f) { return f.section == std::string(name) && f.required(); });
    if (optional && !v.has(name)) continue;
    Section s = case_section(v, name);
    SecondaryVariant secondary = SecondaryVariant::any;
    if (std::string(name) == "secondary") {
      const std::string type = s.text("type");
      if (type != "viscous" && type != "coulomb")
        s.fail("type", s.raw("type"), "expected 'viscous' or 'coulomb'");
      secondary = type == "coulomb" ? SecondaryVariant::coulomb : SecondaryVariant::viscous;
      const std::string damping = s.text_or("wedge_damping", "constant");
      if (damping != "constant" && damping != "variable")
        s.fail("wedge_damping", s.raw("wedge_damping"), "expected constant or variable");
      p.wedges_follow_load = damping == "variable";
    }
    for (const VehicleParameter& f : vehicle_parameters())
      if (name == std::string(f.section) && f.applies_to(secondary))
        f.set(p, f.required() ? s.quantity(f.key, f.dimension, f.domain)
                              : s.quantity_or(f.key, f.dimension, f.domain, f.fallback));
    if (std::string(name) == "wheel_rail" && s.has("creep_convention")) {
      creep_convention = s.raw("creep_convention");
      if (!parse_creep_convention(s.text("creep_convention"), p.creep_convention))
        s.fail("creep_convention", creep_convention, "expected patch, wheel_load or thesis");
    }
    if (std::string(name) == "wheel_rail" && p.rail_lateral_damping > 0.0 &&
        !(p.rail_lateral_stiffness > 0.0))
      s.fail("rail_lateral_damping", s.raw("rail_lateral_damping"),
             "needs a positive rail_lateral_stiffness (zero stiffness means rigid rails)");
    s.finish();
  }
  v.finish();
  return p;
}

// A case that names no creep convention gets Kalker at the patch where there are patches
// (elastic contact) and Table 1 at the static wheel load on the rigid table; the rigid
// table has no patch to take Kalker's coefficients at.
void apply_creep_convention(const std::string& source, const YAML::Node& given, CurveEntryCase& c) {
  const bool elastic = c.contact.model == "elastic";
  if (!given || given.IsNull()) {  // a default YAML::Node is a defined null
    c.vehicle.creep_convention = elastic ? CreepConvention::patch : CreepConvention::wheel_load;
    return;
  }
  if (!elastic && c.vehicle.creep_convention == CreepConvention::patch)
    throw ConfigError(where(source, given) +
                          ": key 'vehicle.wheel_rail.creep_convention': patch needs contact.model "
                          "elastic (the rigid table has no contact patch); expected wheel_load or thesis",
                      "vehicle.wheel_rail.creep_convention", "patch needs elastic contact");
}

void read_contact(Section s, const std::string& base_dir, CurveEntryCase& cc) {
  ContactSpec& c = cc.contact;
  c.type = s.text("type");
  // Elastic by default; a table file has no profiles and serves the rigid model only.
  c.model = s.text_or("model", c.type == "table" ? "rigid-table" : "elastic");
  if (c.model != "elastic" && c.model != "rigid-table")
    s.fail("model", s.raw("model"), "expected 'elastic' or 'rigid-table'");
  if (c.model == "elastic" && c.type == "table")
    s.fail("model", s.raw("model"),
           "the elastic contact needs the profiles (type new_freight_wheel or profiles); a table "
           "file serves only model rigid-table");
  read_keys(s, "contact", cc);
  if (c.type == "table") {
    c.file = resolve_path(base_dir, s.text("file"));
  } else if (c.type == "new_freight_wheel") {
    read_keys(s, "contact.new_freight_wheel", cc);
    read_keys(s, "contact.grid", cc);
    if (!(c.flange_angle < 1.5))
      s.fail("flange_angle", s.raw("flange_angle"), "must be below 86 degrees");
  } else if (c.type == "profiles") {
    // Without a profiles_dir the profiles are in the case file's folder.
    c.profiles_dir = resolve_path(base_dir, s.text_or("profiles_dir", base_dir.empty() ? "" : "."));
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
    read_keys(s, "contact.placement", cc);
    std::string why;
    if (!c.placement.IsValid(&why))
      s.fail("placement", s.has("placement") ? s.raw("placement") : YAML::Node(), why);
    read_keys(s, "contact.grid", cc);
  } else if (c.type == "aar1b_136re") {
    // The analytic AAR-1B wheel on canted 136RE (north_american_profiles.hpp), placed as
    // North American freight places them; the placement's values may be overridden.
    c.placement_preset = "na-freight";
    c.placement = WheelsetPlacement::north_american_freight();
    read_keys(s, "contact.placement", cc);
    std::string why;
    if (!c.placement.IsValid(&why)) s.fail("placement", YAML::Node(), why);
    read_keys(s, "contact.grid", cc);
  } else {
    s.fail("type", s.raw("type"), "expected 'new_freight_wheel', 'aar1b_136re', 'profiles' or 'table'");
  }
  s.finish();
}

// track: the three lengths, then the curve as degree_of_curve or radius, and the
// superelevation if given (the speed may decide it). Returns the curvature.
double read_track(Section& tr, const std::string& base_dir, CurveEntryCase& c, std::optional<double>& superelevation) {
  if (tr.has("irregularities")) c.irregularity = read_irregularities(tr.raw("irregularities"), tr.source(), base_dir);
  if (tr.has("route")) {
    for (const char* key : {"tangent_length", "spiral_length", "curve_length", "degree_of_curve", "radius", "superelevation"})
      if (tr.has(key)) tr.fail(key, tr.raw(key), "a route gives its own sections: remove this key of the thesis's layout");
    c.route = read_route(tr.raw("route"), tr.source());
    tr.finish();
    // The first curve is the case's curve: its speed and cant deficiency are reported.
    for (const TrackSection& t : c.route->sections)
      if (t.kind == TrackSection::Kind::curve && t.curvature != 0.0) {
        c.track.curve_length = t.length;
        c.curve.radius = 1.0 / std::abs(t.curvature);
        c.curve.degree_of_curve = degree_of_curve_from_curvature(std::abs(t.curvature));
        superelevation = std::abs(t.superelevation);
        return std::abs(t.curvature);
      }
    c.curve.radius = INFINITY;
    return 0.0;
  }
  read_keys(tr, "track", c);
  const bool by_degree = tr.has("degree_of_curve"), by_radius = tr.has("radius");
  if (by_degree && by_radius)
    tr.fail("radius", tr.raw("radius"), "give either degree_of_curve or radius, not both");
  double curvature = 0.0;
  if (by_degree) {
    // Degrees of curve are said in degrees; a bare number is read in rad like every angle,
    // so "3" is refused, and the refusal says how to write it.
    const YAML::Node dc = tr.raw("degree_of_curve");
    char* end = nullptr;
    const double bare = dc.IsScalar() ? std::strtod(dc.Scalar().c_str(), &end) : 0.0;
    if (dc.IsScalar() && end == dc.Scalar().c_str() + dc.Scalar().size() && !dc.Scalar().empty() &&
        !kDegreeOfCurveDomain.is_plausible(bare) && kDegreeOfCurveDomain.is_plausible(bare * kPi / 180))
      tr.fail("degree_of_curve", dc, "a bare number is read in rad: write '" + dc.Scalar() + " deg'");
    c.curve.degree_of_curve = tr.quantity("degree_of_curve", dim::none, kDegreeOfCurveDomain);
    curvature = curvature_from_degree_of_curve(c.curve.degree_of_curve);
  } else if (by_radius) {
    curvature = 1.0 / tr.quantity("radius", dim::length, kRadiusDomain);
    c.curve.degree_of_curve = degree_of_curve_from_curvature(curvature);
  } else if (c.track.spiral_length > 0.0 || c.track.curve_length > 0.0) {
    // Not tangent track by default: a spiral or curve without its curvature is a key left out.
    tr.missing("degree_of_curve", " (a track with a spiral or a curve needs degree_of_curve or radius)");
  }
  c.curve.radius = curvature > 0 ? 1.0 / curvature : INFINITY;
  superelevation = read_superelevation(tr);
  tr.finish();
  return curvature;
}

// run.speed and run.cant_deficiency with the track's superelevation (eq. 2.12): two of
// speed, superelevation and cant deficiency given, the third follows.
void read_speed(Section& run, double curvature, const std::optional<double>& superelevation,
                CurveEntryCase& c) {
  const std::optional<double> cant = run.optional_quantity("cant_deficiency", dim::none, kCantDeficiencyDomain);
  const YAML::Node speed_node = run.raw("speed");
  const bool balance = speed_node.IsScalar() && speed_node.Scalar() == "balance";
  if (balance) {
    if (!superelevation)
      run.fail("speed", speed_node, "'balance' needs track.superelevation");
    if (!(curvature > 0.0)) run.fail("speed", speed_node, "'balance' needs a curve");
    const double phi = *superelevation + cant.value_or(0.0);
    if (!(phi > 0.0)) run.fail("speed", speed_node, "no balancing speed for this superelevation");
    c.run.speed = balancing_speed(curvature, phi);
    if (!kSpeedDomain.is_plausible(c.run.speed))
      run.fail("speed", speed_node,
               fmt::format("the balancing speed of this curve is {:.4g} m/s, which must be {}", c.run.speed,
                           kSpeedDomain.describe_plausible(dim::speed)));
    c.curve.superelevation = *superelevation;
  } else {
    c.run.speed = run.quantity("speed", dim::speed, kSpeedDomain);
    if (superelevation && cant)
      run.fail("cant_deficiency", run.raw("cant_deficiency"),
               "over-determined: with a given speed and track.superelevation the cant "
               "deficiency follows; remove one");
    c.curve.superelevation = superelevation ? *superelevation
                                            : cant_deficiency(c.run.speed, curvature, cant.value_or(0.0));
    // The superelevation that follows must be one a track has: name the keys given, not
    // the superelevation nobody wrote.
    if (!superelevation && !kSuperelevationDomain.is_plausible(c.curve.superelevation))
      run.fail("speed", speed_node,
               fmt::format("at {:.4g} m/s with run.cant_deficiency {:.4g} rad on a curve of radius {:.4g} m the "
                           "superelevation would be {:.4g} rad, which must be {} rad (lower the speed or raise "
                           "the cant deficiency)",
                           c.run.speed, cant.value_or(0.0), 1.0 / curvature, c.curve.superelevation,
                           kSuperelevationDomain.describe_plausible(dim::none)));
  }
  c.curve.cant_deficiency = cant_deficiency(c.run.speed, curvature, c.curve.superelevation);
  c.curve.balancing_speed = balancing_speed(curvature, c.curve.superelevation);
}

}  // namespace

CurveEntryCase read_case(const YAML::Node& root_node, const std::string& source, ContactTableCache* cache) {
  return read_case_in(root_node, source, case_directory(source), cache);
}

CurveEntryCase read_case_in(const YAML::Node& root_node, const std::string& source, const std::string& base_dir,
                            ContactTableCache* cache) {
  CurveEntryCase c;
  Section root(root_node, "", source);
  root.expect(case_section_keys(""));
  c.name = root.text_or("name", "curve entry");
  YAML::Node creep_convention;
  c.vehicle = read_vehicle(case_section(root, "vehicle"), creep_convention);
  read_contact(case_section(root, "contact"), base_dir, c);
  apply_creep_convention(source, creep_convention, c);

  Section tr = case_section(root, "track");
  std::optional<double> superelevation;
  const double curvature = read_track(tr, base_dir, c, superelevation);

  Section run = case_section(root, "run");
  read_speed(run, curvature, superelevation, c);
  c.track.curvature = curvature;
  c.track.superelevation = c.curve.superelevation;
  {
    std::string why;
    if (!c.track.IsValid(&why)) throw ConfigError(where(source, root_node["track"]) + ": track: " + why);
  }
  c.run.carbody_start_position = carbody_start_position(c.vehicle.half_truck_spacing);
  read_keys(run, "run", c);
  // Before anything runs or any folder is made: a duration of 1e5 s or an RK4 step of
  // 1e-12 s would otherwise run for days or fill the memory.
  check_run_size(c, where(source, run.raw("duration")));
  run.finish();

  if (root.has("model")) {
    Section m = case_section(root, "model");
    read_keys(m, "model", c);
    m.finish();
  }
  if (root.has("stability")) {
    Section st = case_section(root, "stability");
    read_keys(st, "stability", c);
    std::string why;
    if (!c.stability.linearisation.IsValid(&why) || !c.stability.hunting.IsValid(&why))
      st.fail("run_duration", st.raw("run_duration"), why);
    if (!(c.stability.v_low < c.stability.v_high))
      st.fail("speed_high", st.raw("speed_high"), "must be above speed_low");
    st.finish();
  }

  if (root.has("initial")) {
    Section ini = case_section(root, "initial");
    const YAML::Node st = ini.raw("state");
    // The thesis's 46 (the friction contacts relaxed), or those and the friction elements'
    // contact deflections (state.hpp).
    if (!st.IsSequence() || (st.size() != static_cast<std::size_t>(kThesisStateCount) &&
                             st.size() != static_cast<std::size_t>(kStateCount)))
      ini.fail("state", st,
               fmt::format("expected a list of {} numbers in SI (the Appendix C order), or {} with the "
                           "friction contacts' deflections", kThesisStateCount, kStateCount));
    c.initial = State::Zero();
    // Each a plain finite number in SI (yaml-cpp's as<double> takes ".nan" and ".inf").
    for (int k = 0; k < static_cast<int>(st.size()); ++k) {
      const std::string what = "element " + std::to_string(k + 1) + ": expected a finite number in SI";
      if (!st[k].IsScalar()) ini.fail("state", st[k], what);
      try {
        (*c.initial)[k] = parse_quantity(st[k].Scalar(), dim::none);
      } catch (const std::invalid_argument&) {
        ini.fail("state", st[k], what);
      }
    }
    ini.finish();
  }
  root.finish();

  std::string why;
  if (!c.vehicle.IsValid(&why)) throw ConfigError(source + ": vehicle: " + why);
  try {
    c.contact_table = contact_table_for(c.contact, cache);
    if (c.contact.model == "elastic") c.elastic_contact = elastic_contact_for(c.contact, cache);
  } catch (const ConfigError& e) {
    // The table's or profile's own file and line, after the case key that names the file.
    const std::string what = e.what();
    const auto names = [&](const std::string& file) {
      return !file.empty() && what.find(file + ":") != std::string::npos;
    };
    const std::string key = c.contact.type == "table"  ? "file"
                            : names(c.contact.rail_file)  ? "rail"
                            : names(c.contact.wheel_file) ? "wheel"
                                                          : "";
    if (key.empty()) throw;
    const YAML::Node at = root_node["contact"][key];
    if (!at) throw;
    throw ConfigError(where(source, at) + ": key 'contact." + key + "': " + e.what(), "contact." + key, e.what());
  }
  return c;
}

CurveEntryCase read_case_from_cli(const std::string& file, const std::vector<std::string>& overrides) {
  CaseDocument doc = file.empty() ? CaseDocument{parse_catalog_yaml(catalog_yaml("baseline"), "<embedded baseline>"),
                                                 "<embedded baseline>"}
                                  : load_case_document(file);
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq != std::string::npos)
      add_input_note(bare_number_note("--set " + o, o.substr(eq + 1), case_key_dimension(o.substr(0, eq))));
    apply_override(doc.root, o, doc.source);
    anchor_override_paths(doc.root, o.substr(0, o.find('=')), "");  // typed in the working directory
  }
  CurveEntryCase c;
  try {
    c = read_case(doc.root, doc.source);
  } catch (const ConfigError& e) {
    // A refused value the command line gave is the command line's, not the case file's line.
    for (const std::string& o : overrides)
      if (o.substr(0, o.find('=')) == e.key())
        throw ConfigError(doc.source + ": --set " + o + ": " + e.reason(), e.key(), e.reason());
    throw;
  }
  c.name = name_with_overrides(c.name, overrides);
  return c;
}

std::string name_with_overrides(const std::string& name, const std::vector<std::string>& overrides) {
  // A flow value (a route, irregularities) is named by its key alone.
  std::string changed;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string value = eq == std::string::npos ? "" : o.substr(eq + 1);
    const bool flow = !value.empty() && (value[0] == '[' || value[0] == '{');
    changed += (changed.empty() ? "" : ", ") + (flow ? o.substr(0, eq) + " changed" : o);
  }
  return changed.empty() ? name : name + " (with " + changed + ")";
}

}  // namespace truckopt
