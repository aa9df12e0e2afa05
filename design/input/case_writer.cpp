#include "input/case_writer.hpp"

#include "input/case_source.hpp"

#include <yaml-cpp/yaml.h>

#include "input/case_schema.hpp"

namespace truckopt {
namespace {

// Writes the keys of `group` (case_schema.hpp) of `c`.
void write_keys(YAML::Emitter& e, const std::string& group, const CurveEntryCase& c) {
  for (const CaseKey& k : case_keys()) {
    if (group != k.group) continue;
    e << YAML::Key << k.key << YAML::Value;
    if (k.kind == KeyKind::choice)
      e << k.choice(c);
    else
      e << k.number(c);
  }
}

void write_vehicle(YAML::Emitter& e, const VehicleParams& p) {
  const SecondaryVariant secondary = secondary_variant(p);
  e << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  for (const char* name : kVehicleSections) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    if (std::string(name) == "secondary")
      e << YAML::Key << "type" << YAML::Value
        << (secondary == SecondaryVariant::coulomb ? "coulomb" : "viscous") << YAML::Key << "wedge_damping"
        << YAML::Value << (p.wedges_follow_load ? "variable" : "constant");
    for (const VehicleParameter& f : vehicle_parameters())
      if (name == std::string(f.section) && f.applies_to(secondary))
        e << YAML::Key << f.key << YAML::Value << f.get(p);
    if (std::string(name) == "wheel_rail")
      e << YAML::Key << "creep_convention" << YAML::Value << to_string(p.creep_convention);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

void write_contact(YAML::Emitter& e, const CurveEntryCase& c, const std::optional<std::string>& folder) {
  const ContactSpec& cs = c.contact;
  const auto path = [&](const std::string& p) { return folder ? path_from(*folder, p) : p; };
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << cs.type;
  e << YAML::Key << "model" << YAML::Value << cs.model;
  write_keys(e, "contact", c);
  if (cs.type == "table") {
    e << YAML::Key << "file" << YAML::Value << path(cs.file);
  } else if (cs.type == "profiles") {
    e << YAML::Key << "profiles_dir" << YAML::Value << path(cs.profiles_dir.empty() ? "." : cs.profiles_dir);
    e << YAML::Key << "wheel" << YAML::Value << cs.wheel_file;
    e << YAML::Key << "rail" << YAML::Value << cs.rail_file;
    e << YAML::Key << "rail_gauge_side" << YAML::Value << cs.rail_gauge_side;
    if (cs.wheel_flange_back) e << YAML::Key << "wheel_flange_back" << YAML::Value << *cs.wheel_flange_back;
    e << YAML::Key << "placement" << YAML::Value << cs.placement_preset;
    write_keys(e, "contact.placement", c);
    write_keys(e, "contact.grid", c);
  } else if (cs.type == "aar1b_136re") {
    write_keys(e, "contact.placement", c);
    write_keys(e, "contact.grid", c);
  } else {
    write_keys(e, "contact.new_freight_wheel", c);
    write_keys(e, "contact.grid", c);
  }
  e << YAML::EndMap;
}

void write_route(YAML::Emitter& e, const Route& route) {
  e.SetDoublePrecision(17);  // the run repeated exactly
  e << YAML::Key << "route" << YAML::Value << YAML::BeginSeq;
  for (const TrackSection& t : route.sections) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << to_string(t.kind) << YAML::Value << t.length;
    if (t.kind == TrackSection::Kind::curve) {
      const double side = t.curvature < 0 ? -1.0 : 1.0;
      if (t.curvature != 0) e << YAML::Key << "radius" << YAML::Value << 1.0 / std::abs(t.curvature);
      else e << YAML::Key << "degree_of_curve" << YAML::Value << 0.0;
      e << YAML::Key << "direction" << YAML::Value << (side > 0 ? "right" : "left");
      e << YAML::Key << "superelevation" << YAML::Value << side * t.superelevation;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e.SetDoublePrecision(10);
}

// The irregularities as the samples the car meets, to the last digit: the run is repeated
// exactly without the files or the seed's synthesis.
void write_irregularity(YAML::Emitter& e, const IrregularitySamples& s) {
  e.SetDoublePrecision(17);
  e << YAML::Key << "irregularities" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "samples" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "start" << YAML::Value << s.start;
  e << YAML::Key << "spacing" << YAML::Value << s.spacing;
  const std::pair<const char*, const std::vector<double>*> channels[] = {
      {"alignment", &s.alignment}, {"gauge", &s.gauge}, {"cross_level", &s.cross_level}};
  for (const auto& [name, values] : channels)
    if (!values->empty()) e << YAML::Key << name << YAML::Value << YAML::Flow << *values;
  e << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
  e.SetDoublePrecision(10);
}

}  // namespace

std::string resolved_yaml(const CurveEntryCase& c, const std::optional<std::string>& folder) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::Comment("Every parameter of this run, in SI units; this file can be run again.");
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  write_vehicle(e, c.vehicle);
  write_contact(e, c, folder);

  e << YAML::Key << "track" << YAML::Value << YAML::BeginMap;
  if (c.route) {
    write_route(e, *c.route);
  } else {
    write_keys(e, "track", c);
    if (c.track.curvature > 0) e << YAML::Key << "radius" << YAML::Value << 1.0 / c.track.curvature;
    e << YAML::Key << "superelevation" << YAML::Value << c.track.superelevation;
  }
  if (c.irregularity) write_irregularity(e, c.irregularity->samples());
  e << YAML::EndMap;
  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "speed" << YAML::Value << c.run.speed;
  write_keys(e, "run", c);
  e << YAML::EndMap;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  write_keys(e, "model", c);
  e << YAML::EndMap;
  e << YAML::Key << "stability" << YAML::Value << YAML::BeginMap;
  write_keys(e, "stability", c);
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
