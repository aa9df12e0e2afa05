// Curving performance of a run: the numbers a designer judges a curve entry by, per
// wheelset (lead wheelset of the lead truck first), measured on every observation the
// integration makes (its accepted steps and the output samples), so that they do not
// depend on the output interval.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "analysis/observation.hpp"
#include "analysis/simulation.hpp"
#include "safety.hpp"

namespace truckopt {

struct WheelsetCurving {
  double peak_flange_force = 0.0;  // N, largest lateral normal-force component on either wheel
  double peak_angle_of_attack = 0.0;  // rad, largest |psi_W|
  double peak_l_over_v = 0.0;      // largest L/V of either wheel (positive: pushing its rail out)
  double wear_work = 0.0;          // J, wear number integrated over the distance travelled
  double peak_lateral = 0.0;       // m, largest |y_W| (lateral excursion from the centreline)
  double peak_net_lateral_force = 0.0;  // N, largest |lateral force of both wheels together|
  // N, largest lateral force one wheel puts on its rail, pushing it out: the flange's
  // normal force net of the creep force on the same wheel (the L of L/V)
  double peak_wheel_lateral_force = 0.0;
  std::optional<double> first_flange_contact;  // s, first observation with a wheel on its flange
  double sustained_l_over_v = 0.0;  // largest wheel L/V held for kFreightLvWindow (50 ms)
  // Nadal's criterion on the flange (NadalMeter), the worse wheel: s above the limit in all,
  // the longest exceedance in s and in m, and whether it lasted 50 ms or 5 ft.
  NadalExceedance nadal;
  // Smallest vertical load of either wheel over the static wheel load (spiral twist and
  // flange climb; 49 CFR 238 Appendix C asks for at least 10 %, kMinimumWheelLoadRatio).
  double min_wheel_load_ratio = 1e300;
};

struct CurvingSummary {
  std::array<WheelsetCurving, kWheelsetCount> wheelsets;
  double peak_flange_force = 0.0;  // N, over all wheelsets
  double total_wear_work = 0.0;    // J, all wheelsets
};

// Peaks over the observations, in time order; wear work by the trapezoidal rule in
// distance between consecutive ones.
class CurvingMeter {
 public:
  // mu: the wheel/rail friction coefficient of the case, for Nadal's limit; the static
  // vertical load of a wheel (N) for the wheel-load ratio.
  CurvingMeter(double friction_coefficient, double static_wheel_load)
      : static_wheel_load_(static_wheel_load), nadal_(friction_coefficient) {}
  void add(const Observation& o);
  CurvingSummary summary() const;

 private:
  CurvingSummary s_;
  double static_wheel_load_;
  std::optional<Observation> previous_;
  SustainedLOverV sustained_{kFreightLvWindow};
  NadalMeter nadal_;
};

CurvingSummary summarize_curving(const std::vector<Observation>& samples, double friction_coefficient,
                                 double static_wheel_load);

// A run with its curving numbers measured as it integrates.
struct CurvingRun {
  SimulationResult simulation;
  CurvingSummary curving;
};
// `output_samples`: simulate's, each output sample as it is made.
CurvingRun run_curving(const FreightCar& car, const State& initial, const SimulationOptions& options,
                       const ObservationSink& output_samples = {});

}  // namespace truckopt
