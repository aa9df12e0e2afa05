// Test fixtures: a vehicle parameter by its case-file path (model/vehicle_parameters.hpp),
// for tests below design that name design variables and calibration parameters by path.
// The descriptor is the model's static table entry; the reference stays valid for the
// whole program.
#pragma once

#include <stdexcept>
#include <string>

#include "vehicle_parameters.hpp"

namespace truckopt::testing {

// The descriptor at `path`; throws std::invalid_argument for a path that names none, so a
// mistyped path fails the test rather than dereferencing nullptr.
inline const VehicleParameter& parameter_at(const std::string& path) {
  if (const VehicleParameter* p = find_vehicle_parameter(path)) return *p;
  throw std::invalid_argument("'" + path + "' is not a vehicle parameter");
}

}  // namespace truckopt::testing
