// The keys of a case file, as data: every key that maps to one value of a CurveEntryCase,
// with its group (the section it sits in), kind, dimension and domain (or accepted values),
// whether it must be given, and how to read and set the value. The case reader
// (case_reader.hpp) and the case writer (case_writer.hpp) both walk this one table, so a
// key is read and written from the same entry. The vehicle section's keys are the model's
// parameter descriptors (model/vehicle_parameters.hpp).
//
// Keys whose value follows from several keys are not in the table; the reader and writer
// handle them: name; track.degree_of_curve | track.radius and track.superelevation;
// run.speed (a speed or "balance") and run.cant_deficiency; contact.type and the contact
// keys that are text (file, profiles_dir, wheel, rail, rail_gauge_side, placement,
// wheel_flange_back); initial.state. track.superelevation is an angle or a cant height
// (case_reader.cpp, kCantBase).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "input/case.hpp"
#include "quantity.hpp"
#include "vehicle_parameters.hpp"

namespace truckopt {

enum class KeyKind {
  quantity,      // a number in SI or "number unit", in `domain`
  whole_number,  // a whole number from `lower` to `upper`
  choice,        // a text among fixed values (`expected` says which)
};

struct CaseKey {
  // Where the key sits: "track", "run", "stability", "contact" (every contact type), or a group of
  // keys of the contact section read together: "contact.new_freight_wheel" (the analytic
  // wheel and rail), "contact.placement" (profiles and aar1b_136re: overrides of the
  // placement preset), "contact.grid" (the table's step and half range, for every type but
  // table).
  const char* group;
  const char* key;
  KeyKind kind;
  bool required;           // false: an absent key keeps the case's default
  Dimension dimension;     // quantity
  Domain domain;           // quantity
  int lower, upper;        // whole_number
  const char* expected;    // choice: the message for a value not accepted
  double (*number)(const CurveEntryCase&);  // quantity and whole_number
  void (*set_number)(CurveEntryCase&, double);
  std::string (*choice)(const CurveEntryCase&);  // choice
  bool (*set_choice)(CurveEntryCase&, const std::string&);  // false: not an accepted value
};

// Every key of the table, group by group, in the order a case file lists them.
const std::vector<CaseKey>& case_keys();

// Plausible ranges of the keys outside the table (read by case_reader.cpp, where they
// interact), in SI:
// A speed up to the world rail speed record (574.8 km/h, 159.7 m/s); freight runs below 40 m/s.
inline constexpr Domain kSpeedDomain = Domain::positive.plausible(0, 160);  // m/s
// Cant deficiency: the FRA allows up to 6 in of unbalance (0.1 rad on a 60 in base,
// 49 CFR 213.57), tilting trains some 0.2 rad; 0.3 rad (17 deg) either way is past both.
inline constexpr Domain kCantDeficiencyDomain = Domain::any.plausible(-0.3, 0.3);  // rad
// Superelevation: at most 7 in on US track (0.117 rad, 49 CFR 213.57); the model refuses
// 0.2 rad (model/track.cpp).
inline constexpr Domain kSuperelevationDomain = Domain::any.plausible(-0.15, 0.15);  // rad
// Curves of 30 m radius (57 degrees of curve, yard track) to 1e6 m (tangent for all purposes).
inline constexpr Domain kRadiusDomain = Domain::positive.plausible(30, 1e6);              // m
inline constexpr Domain kDegreeOfCurveDomain = Domain::non_negative.plausible(0, 1.0);    // rad

// The keys a section of a case may have ("" the top level, "vehicle", "vehicle.secondary",
// "track", ...): the next part of every documented path under it.
std::vector<std::string> case_section_keys(const std::string& section);

// The vehicle parameter at a case-file path such as "vehicle.interaxle.shear_stiffness"
// (for design variables and calibration parameters); throws ConfigError naming the path
// when there is none.
const VehicleParameter& vehicle_parameter(const std::string& path);

// Every key path a case documents, e.g. "track.superelevation": the table's keys, the
// vehicle descriptors and the keys with interactions listed above. --set, a study's
// set/list and a sweep may set any of them, present in the case or not.
const std::vector<std::string>& documented_case_paths();

// The dimension of the quantity at `path` ("run.speed": speed), or nullopt for a key that
// is not a quantity with a unit (a choice, a whole number, a ratio, a path).
std::optional<Dimension> case_key_dimension(const std::string& path);
// What a bare number typed for a quantity becomes, said once: "--set run.speed=40 has no
// unit: read as 40 m/s (SI)"; "" when `value` has a unit, is no number, or `path` has no
// unit. `what` names where it was typed ("--set run.speed=40", "--gauge 1.4351").
std::string bare_number_note(const std::string& what, const std::string& value, std::optional<Dimension> d);

// The keys present in `root` that setting `path` makes contradictory, to be dropped (the
// key set explicitly wins): track.radius and track.degree_of_curve displace each other;
// with a numeric run.speed, track.superelevation displaces run.cant_deficiency and the
// reverse (speed and one of them determine the other).
std::vector<std::string> keys_displaced_by(const std::string& path, const YAML::Node& root);

}  // namespace truckopt
