// Calibration of vehicle parameters (friction breakouts above all) to reference traces,
// with Ceres Solver: nonlinear least squares on the weighted differences between the
// simulated and the reference channels, then the parameters' covariance and which of them
// the data actually determine.
//
// Parameters: a design space's variables; positive ones are fitted as theta = ln(value),
// so that the finite-difference probes (a relative step of theta) cannot cross zero and
// standard errors are relative. Residuals: one block per scenario (one simulation per
// scenario per evaluation, the blocks in parallel), r = (simulated - reference) / sigma at
// each reference sample, the simulation resampled linearly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "channels.hpp"
#include "design_space.hpp"
#include "scenario.hpp"

namespace truckopt {

// One scenario's reference: channels sampled at times (or distances) with their sigmas.
struct CalibrationTarget {
  Scenario scenario;
  bool by_distance = false;
  std::vector<double> abscissa;            // s or m
  std::vector<const Channel*> channels;
  std::vector<std::vector<double>> values;  // [channel][sample], SI
  std::vector<double> sigma;                // per channel, SI
};

enum class RobustLoss { none, huber, cauchy };

struct CalibrationOptions {
  RobustLoss loss = RobustLoss::huber;
  double loss_scale = 3.0;        // in sigmas: residuals beyond it are down-weighted
  int max_iterations = 50;
  double relative_step = 1e-3;    // central differences: h = relative_step * |theta|
  int threads = 1;                // scenarios evaluated in parallel
  // A parameter is undetermined when its 95 % interval spans more than this factor either
  // way (log parameters), or more than its whole range: a breakout known only within a
  // factor 2 is no better known than before the test.
  double undetermined_factor = 2.0;
};

struct FittedParameter {
  std::string name;
  double initial = 0.0, fitted = 0.0;  // SI
  bool log_scale = false;
  std::optional<double> standard_error;  // of theta (ln value for log parameters: relative)
  std::optional<double> lower95, upper95;  // SI
  bool determined = true;
  std::string why_undetermined;
};

struct CalibrationResult {
  std::vector<FittedParameter> parameters;
  std::vector<std::vector<double>> correlation;  // of theta; NaN rows for undetermined ones
  double initial_cost = 0.0, final_cost = 0.0;   // Ceres's: 1/2 sum rho(r^2)
  double residual_variance = 0.0;                // sum r^2 / (m - n), at the fit
  int residuals = 0, iterations = 0;
  bool converged = false;
  std::string termination, report;                // Ceres's message and full report
  std::vector<std::string> warnings;
};

// Fits `space`'s variables of `base`, starting from `start` (SI, one per variable). Opens
// the Ceres module (module_loader.hpp) on its first call.
CalibrationResult calibrate(const VehicleParams& base, const DesignSpace& space,
                            const std::vector<CalibrationTarget>& targets, const std::vector<double>& start,
                            const CalibrationOptions& options);

// The simulated channels of `car` at the target's samples: [channel][sample], SI; the
// run's status message in `status` ("ok" when it finished).
std::vector<std::vector<double>> simulated_channels(const VehicleParams& car, const CalibrationTarget& target,
                                                    std::string* status = nullptr);

// The module's table, and the module opened once.
struct CeresModule {
  CalibrationResult (*fit)(const VehicleParams&, const DesignSpace&, const std::vector<CalibrationTarget>&,
                           const std::vector<double>&, const CalibrationOptions&);
};
const CeresModule& ceres_module();

}  // namespace truckopt

extern "C" const truckopt::CeresModule* truckopt_ceres_module();
