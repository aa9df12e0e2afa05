#include "curving.hpp"

#include <algorithm>
#include <cmath>

namespace truckopt {

void CurvingMeter::add(const Observation& o) {
  for (int i = 0; i < kWheelsetCount; ++i) {
    const WheelsetObservation& w = o.wheelset[i];
    WheelsetCurving& c = s_.wheelsets[i];
    c.peak_flange_force = std::max({c.peak_flange_force, w.left.flange_force, w.right.flange_force});
    c.peak_angle_of_attack = std::max(c.peak_angle_of_attack, std::abs(w.angle_of_attack));
    c.peak_l_over_v = std::max({c.peak_l_over_v, w.left.l_over_v, w.right.l_over_v});
    c.peak_lateral = std::max(c.peak_lateral, std::abs(w.lateral));
    c.peak_wheel_lateral_force =
        std::max({c.peak_wheel_lateral_force, w.left.lateral_force, w.right.lateral_force});
    // Each wheel's lateral_force points inward; their difference is what the wheelset
    // puts into the track (positive outward of a right-hand curve: toward the left rail).
    c.peak_net_lateral_force =
        std::max(c.peak_net_lateral_force, std::abs(w.left.lateral_force - w.right.lateral_force));
    if (!c.first_flange_contact && (w.left.on_flange || w.right.on_flange)) c.first_flange_contact = o.time;
    c.min_wheel_load_ratio =
        std::min({c.min_wheel_load_ratio, w.left.vertical_force / static_wheel_load_, w.right.vertical_force / static_wheel_load_});
    if (previous_) {
      const WheelsetObservation& p = previous_->wheelset[i];
      c.wear_work += 0.5 * (p.wear_number + w.wear_number) * (o.distance - previous_->distance);
    }
  }
  sustained_.add(o);
  nadal_.add(o);
  previous_ = o;
}

CurvingSummary CurvingMeter::summary() const {
  CurvingSummary s = s_;
  const auto sustained = sustained_.worst();
  const auto nadal = nadal_.worst();
  for (int i = 0; i < kWheelsetCount; ++i) {
    WheelsetCurving& c = s.wheelsets[i];
    c.sustained_l_over_v = sustained[i];
    c.nadal = nadal[i];
    s.peak_flange_force = std::max(s.peak_flange_force, c.peak_flange_force);
    s.total_wear_work += c.wear_work;
  }
  return s;
}

CurvingSummary summarize_curving(const std::vector<Observation>& samples, double mu, double static_wheel_load) {
  CurvingMeter m(mu, static_wheel_load);
  for (const Observation& o : samples) m.add(o);
  return m.summary();
}

CurvingRun run_curving(const FreightCar& car, const State& initial, const SimulationOptions& options,
                       const ObservationSink& output_samples) {
  CurvingMeter meter(car.params().friction_coefficient, car.params().static_wheel_load(kGravity));
  CurvingRun r;
  r.simulation = simulate(car, initial, options, [&](const Observation& o) { meter.add(o); }, output_samples);
  r.curving = meter.summary();
  return r;
}

}  // namespace truckopt
