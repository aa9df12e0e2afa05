// Nonlinear critical speed by simulation on tangent track (the thesis's empirical method,
// section 2.7): disturb the car laterally and see whether the oscillation dies out or
// settles into a limit cycle. Two searches: bisection on constant-speed runs, and a slow
// ramp down in speed from above (as GENSYS does), where the limit cycle ends.
#pragma once

#include <string>
#include <vector>

#include "contact/contact_table.hpp"
#include "freight_car.hpp"
#include "analysis/simulation.hpp"

namespace truckopt {

struct HuntingOptions {
  double disturbance = 0.006;       // m, initial lateral offset of the lead truck and its
                                    // wheelsets (a large kick finds the lowest limit cycle)
  double duration = 8.0;            // s of each constant-speed run
  double window = 2.0;              // s, the amplitude is measured over the last window
  double limit_cycle_amplitude = 5e-4;  // m: a lead-wheelset oscillation above this...
  double persistence = 0.9;         // ...that keeps this fraction of the previous window's
                                    // amplitude is a limit cycle
  double tolerance = 0.1;           // m/s, of the bisection
  double ramp_deceleration = 0.5;   // m/s^2, of the ramp-down
  bool IsValid(std::string* why) const;
};

struct HuntingRun {
  bool limit_cycle = false;
  double amplitude = 0.0;  // m, half peak-to-peak of the lead wheelset over the last window
  RunStatus status = RunStatus::ok;
};

// A constant-speed run on tangent track from the disturbed centred state, and its verdict.
SimulationResult hunting_simulation(const VehicleParams& params,
                                    std::shared_ptr<const ContactTable> table, double speed,
                                    const HuntingOptions& options);
HuntingRun hunting_run(const VehicleParams& params, std::shared_ptr<const ContactTable> table,
                       double speed, const HuntingOptions& options);

struct NonlinearCriticalSpeed {
  enum class Status { found, stable_in_range, hunting_at_lowest_speed } status;
  double speed = 0.0;      // m/s: the lowest speed with a limit cycle (bisection)
  double amplitude = 0.0;  // m, of the limit cycle just above it
  double ramp_speed = 0.0; // m/s: where the limit cycle ends on the ramp down from 15 %
                           // above `speed` (0: it did not end, or the ramp run failed)
};

NonlinearCriticalSpeed nonlinear_critical_speed(const VehicleParams& params,
                                                std::shared_ptr<const ContactTable> table,
                                                double v_low, double v_high,
                                                const HuntingOptions& options);

}  // namespace truckopt
