// Calibration's side in the program: the simulated channels a fit compares, and the door
// to the Ceres module (calibration_fit.cpp), which opens only for a well-posed fit.
#include "calibration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace truckopt {

std::vector<std::vector<double>> simulated_channels(const VehicleParams& car, const CalibrationTarget& t,
                                                    std::string* status) {
  const Scenario& s = t.scenario;
  std::vector<Observation> samples;
  try {
    const FreightCar model = s.make_car(car);
    Workspace ws = model.make_workspace();
    SimulationResult r = simulate(model, model.centred_equilibrium(ws), s.simulation);
    if (status) *status = r.status == RunStatus::ok ? "ok" : r.message;
    samples = std::move(r.samples);
  } catch (const std::exception& e) {  // a car the model refuses
    if (status) *status = e.what();
  }
  std::vector<std::vector<double>> out(t.channels.size(), std::vector<double>(t.abscissa.size(), 0.0));
  if (samples.empty()) return out;
  if (!t.by_distance) {
    for (std::size_t c = 0; c < t.channels.size(); ++c)
      for (std::size_t i = 0; i < t.abscissa.size(); ++i) out[c][i] = channel_at(samples, *t.channels[c], t.abscissa[i]);
    return out;
  }
  // By distance: the samples' distance increases with time (the car runs forward).
  for (std::size_t i = 0; i < t.abscissa.size(); ++i) {
    const auto it = std::lower_bound(samples.begin(), samples.end(), t.abscissa[i],
                                     [](const Observation& o, double d) { return o.distance < d; });
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - samples.begin()), 1, samples.size() - 1);
    const Observation &a = samples[k - 1], &b = samples[k];
    const double span = b.distance - a.distance;
    const double w = span > 0 ? std::clamp((t.abscissa[i] - a.distance) / span, 0.0, 1.0) : 0.0;
    for (std::size_t c = 0; c < t.channels.size(); ++c)
      out[c][i] = (1 - w) * t.channels[c]->value(a) + w * t.channels[c]->value(b);
  }
  return out;
}

CalibrationResult calibrate(const VehicleParams& base, const DesignSpace& space,
                            const std::vector<CalibrationTarget>& targets, const std::vector<double>& start,
                            const CalibrationOptions& o) {
  const std::size_t n = space.size();
  if (start.size() != n) throw std::invalid_argument("calibrate: one starting value per parameter");
  if (targets.empty()) throw std::invalid_argument("calibrate: no reference traces");
  for (const CalibrationTarget& t : targets) {  // a residual divides by its sigma
    if (t.sigma.size() != t.channels.size())
      throw std::invalid_argument("calibrate: " + t.scenario.name + ": one sigma per channel");
    for (double s : t.sigma)
      if (!(s > 0.0 && std::isfinite(s)))
        throw std::invalid_argument("calibrate: " + t.scenario.name + ": a sigma is not a positive finite number");
  }
  return ceres_module().fit(base, space, targets, start, o);
}

}  // namespace truckopt
