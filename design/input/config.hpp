// A curve-entry case read from YAML: vehicle, contact geometry, track, speed and the
// integration settings, converted to SI and checked. Bad input throws ConfigError with
// the file, line, key and what was expected; the CLI turns it into exit code 2.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "contact/contact_table.hpp"
#include "contact/placement.hpp"
#include "freight_car.hpp"
#include "analysis/simulation.hpp"
#include "track.hpp"
#include "input/units.hpp"
#include "vehicle_params.hpp"

namespace truckopt {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the curve and the speed were specified, kept for reports.
struct CurveSpec {
  double radius = 0.0;           // m (infinite for tangent track: curvature 0)
  double degree_of_curve = 0.0;  // rad, 100 ft chord definition
  double superelevation = 0.0;   // rad
  double cant_deficiency = 0.0;  // rad, in the body of the curve at the run's speed
  double balancing_speed = 0.0;  // m/s, speed of zero cant deficiency
};

// The contact geometry as specified: the analytic new freight wheel on new rail; a wheel
// and a rail profile file placed on the track; or a table file (columns y_m, r_left_m,
// r_right_m, delta_left_rad, delta_right_rad, roll_rad).
struct ContactSpec {
  std::string type = "new_freight_wheel";  // or "profiles", "table"
  std::string file;                         // for "table": its path
  // For "profiles": the folder holding them (relative paths are from the working
  // directory), the files in it, which side of the rail file faces the gauge, and where
  // wheels and rails sit (a preset, each value overridable).
  std::string profiles_dir, wheel_file, rail_file, rail_gauge_side = "negative";
  std::string placement_preset = "na-freight";
  WheelsetPlacement placement;
  std::optional<double> wheel_flange_back;  // flange back in the wheel file's y, m
  double wheel_radius = 0.0, taper = 0.0, flange_angle = 0.0, flange_height = 0.0;
  double throat_radius = 0.0, flange_clearance = 0.0, track_gauge = 0.0, gauge_depth = 0.0;
  double rail_head_width = 0.0, rail_crown_radius = 0.0, rail_corner_radius = 0.0;
  double table_step = 0.0, table_half_range = 0.0;
  double flange_contact_angle = ContactTable::kDefaultFlangeAngle;
};

// Builds the table a contact spec describes (throws ConfigError for unusable specs).
ContactTableData build_contact_table(const ContactSpec& spec);

struct CurveEntryCase {
  std::string name;
  VehicleParams vehicle;
  TrackLayout track;
  CurveSpec curve;
  RunConditions run;
  SimulationOptions simulation;
  ContactSpec contact;
  ContactTableData contact_table;
  // Initial state when the case gives one; otherwise the car starts at its centred
  // equilibrium (FreightCar::centred_equilibrium).
  std::optional<State> initial;

  // The model this case describes.
  FreightCar make_car() const;
};

// Reads a YAML document. `source` names it in messages (a file path, or "<embedded
// baseline>"). `overrides` are "dotted.key=value" strings applied before conversion.
YAML::Node parse_yaml(const std::string& text, const std::string& source);
YAML::Node load_yaml_file(const std::string& path);
void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source);
CurveEntryCase read_case(const YAML::Node& root, const std::string& source);

// A case from the command line: FILE (empty: the embedded baseline) with --set overrides.
CurveEntryCase read_case_from_cli(const std::string& file, const std::vector<std::string>& overrides);

// The vehicle parameter at a case-file path such as "vehicle.interaxle.shear_stiffness"
// (for design variables); throws ConfigError naming the path when there is none.
std::function<double&(VehicleParams&)> vehicle_parameter(const std::string& path);
// Its dimension, for reading bounds with units.
Dimension vehicle_parameter_dimension(const std::string& path);

// Every parameter actually used, in SI, as YAML.
std::string resolved_yaml(const CurveEntryCase& c);

}  // namespace truckopt
