// A design space: the suspension parameters an optimiser may change (or a calibration
// fits), each a vehicle parameter descriptor with bounds inside its physical domain,
// linear or logarithmic scaling, and its baseline value. Solvers see the unit box [0, 1]^n;
// the space maps it to parameters (log scaling spreads decades evenly, for stiffnesses).
#pragma once

#include <string>
#include <vector>

#include "vehicle_parameters.hpp"

namespace truckopt {

struct DesignVariable {
  std::string name;  // for reports, e.g. "k_S"
  std::string path;  // where it lives in a case file, e.g. "vehicle.interaxle.shear_stiffness"
  double lower = 0.0, upper = 0.0;  // SI
  bool log_scale = false;           // needs lower > 0
  double baseline = 0.0;            // SI
  const VehicleParameter* parameter = nullptr;  // the parameter it sets (vehicle_parameters())

  // Checks the parameter is set, lower < upper, both bounds in the parameter's domain,
  // log scaling only above zero, and the baseline within the bounds.
  bool IsValid(std::string* why) const;
  double to_unit(double value) const;    // SI -> [0, 1]
  double from_unit(double u) const;      // [0, 1] -> SI (clamped to the bounds)
};

class DesignSpace {
 public:
  explicit DesignSpace(std::vector<DesignVariable> variables);  // throws on invalid ones

  std::size_t size() const { return vars_.size(); }
  const std::vector<DesignVariable>& variables() const { return vars_; }
  // The car of design `unit` (coordinates in [0, 1]) built on `base`.
  VehicleParams apply(const VehicleParams& base, const std::vector<double>& unit) const;
  std::vector<double> baseline_unit() const;
  std::vector<double> values(const std::vector<double>& unit) const;  // SI, per variable
  // The car with `values` (SI, one per variable, in order) set on `base`.
  VehicleParams with_values(const VehicleParams& base, const std::vector<double>& values) const;

 private:
  std::vector<DesignVariable> vars_;
};

}  // namespace truckopt
