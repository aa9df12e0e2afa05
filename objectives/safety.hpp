// Derailment-safety measures of a run, pure functions of its samples (uniformly spaced in
// time), per wheelset with the lead wheelset of the lead truck first.
#pragma once

#include <array>
#include <vector>

#include "analysis/observation.hpp"

namespace truckopt {

// The largest L/V that a wheel sustains for a whole window: the maximum over time of the
// window's minimum. Freight-car acceptance practice judges wheel L/V over 50 ms (AAR
// Manual of Standards and Recommended Practices, Section C, Chapter XI), passenger rules
// over the time to travel 5 ft (49 CFR 238, Appendix C); a peak alone overstates brief
// spikes. Returns the worst wheel of each wheelset.
std::array<double, kWheelsetCount> sustained_l_over_v(const std::vector<Observation>& samples,
                                                      double window_s);
inline constexpr double kFreightLvWindow = 0.050;  // s, AAR Chapter XI

// Nadal's flange-climb limit (L/V)_N = (tan d - mu)/(1 + mu tan d) at contact angle d,
// and the smallest margin 1 - (L/V) / (L/V)_N over the samples at which a wheel is on
// its flange (1 when never on a flange): negative means the wheel could climb.
double nadal_limit(double contact_angle, double friction_coefficient);
std::array<double, kWheelsetCount> nadal_margin(const std::vector<Observation>& samples,
                                                double friction_coefficient);

// Smallest vertical wheel load as a fraction of the static one. 49 CFR 238 Appendix C
// asks for at least 10 % on a wheel.
std::array<double, kWheelsetCount> minimum_wheel_load_ratio(
    const std::vector<Observation>& samples, double static_wheel_load);
inline constexpr double kMinimumWheelLoadRatio = 0.10;

// Penalty for a critical speed v below a target: zero at and above it, ((v_t - v)/v_t)^2
// below (continuous with its slope at the target, so gradient-based solvers see no kink).
double critical_speed_penalty(double critical_speed, double target_speed);

}  // namespace truckopt
