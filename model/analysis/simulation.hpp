// A curve-entry run: integrate the freight car from an initial state over a duration and
// sample its observations on a uniform output grid ending at the end of the run, whichever
// integrator steps it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "freight_car.hpp"
#include "integrators/integrators.hpp"
#include "analysis/observation.hpp"

namespace truckopt {

enum class IntegratorKind {
  bdf,         // CVODE's BDF, stiff, restarted at flange onsets (the default)
  adaptive,    // Dormand-Prince 5(4), error controlled
  rk4,         // classical RK4 at one fixed step throughout
  rk4_thesis,  // RK4 switching to a smaller step while any wheel is on its flange, as the
               // thesis's program does (MAIN PROGRAM, SUBROUTINE EQUATION)
};
const char* to_string(IntegratorKind k);
// The error-controlled integrators (bdf, adaptive) cannot step across the jumps of
// quasi-static rails (rail stiffness with zero damping), which the thesis ran with RK4.
bool needs_fixed_step(IntegratorKind k, const VehicleParams& p);
bool parse_integrator(const std::string& name, IntegratorKind& out);

// The stiff integrator's error control. Absolute tolerances are per kind of state, in SI:
// displacements and angles, and their rates.
struct StiffOptions {
  double relative_tolerance = 1e-4;
  double displacement_tolerance = 1e-7;  // m or rad
  double rate_tolerance = 1e-5;          // m/s or rad/s
  double max_step = 0.05;                // s
  int max_order = 2;                     // of the BDF formulas, 1-5
  // Stop and restart at flange contact onsets and track section boundaries instead of
  // letting error control find them.
  bool events = true;
  bool IsValid(std::string* why) const;
};

struct SimulationOptions {
  double duration = 0.0;          // s
  double output_interval = 1e-3;  // s, spacing of the observation samples
  // Observations on the output grid, kept as the run's time histories (what a user
  // reads), or, with output_grid false, only at each accepted step's end, given to the
  // sink and not kept (an optimiser's evaluation, which needs peaks and integrals, not
  // histories: within 0.02 % of a 1 ms grid's, bench/README.md). The samples then hold
  // the first and the last observation.
  bool output_grid = true;
  IntegratorKind integrator = IntegratorKind::bdf;
  AdaptiveOptions adaptive;
  StiffOptions stiff;
  double rk4_step = 1e-3;                   // s, for rk4
  double thesis_off_flange_step = 1e-3;     // DT1 of the listing, s
  double thesis_on_flange_step = 2.5e-4;    // DT2 of the listing, s

  bool IsValid(std::string* why) const;
};

// Physical ends of a run (wheel lift, flange climb, a wheel off the profile data) and the
// rigid table's own end; new values go last (stored as integers in evaluation databases).
enum class RunStatus { ok, wheel_lift, left_contact_table, not_finite, integrator_failure, flange_climb, off_profile };
const char* to_string(RunStatus s);

struct SimulationResult {
  RunStatus status = RunStatus::ok;
  std::string message;                // human-readable reason when status != ok
  std::vector<Observation> samples;   // at t = 0, dt, 2 dt, ... and at the end of the run
                                      // (a shorter last interval when dt does not divide
                                      // it); a stopped run ends at its last grid point
  double sim_time = 0.0;              // s reached
  double wall_time = 0.0;             // s of computing
  IntegratorStats stats;
  long normal_force_nonconverged = 0; // model evaluations whose normal-force solve did not
                                      // reach its tolerance
  State final_state = State::Zero();
};

// Receives, in time order, every observation of a run: the output samples and the state
// at the end of each accepted integrator step, so that what it measures (peaks, integrals)
// comes from the integration and not from the output interval.
using ObservationSink = std::function<void(const Observation&)>;

// `output_samples`, if given, receives each output sample as it joins the result's samples
// (the sink sees them too, among the step ends): for writers that keep pace with the run.
SimulationResult simulate(const FreightCar& car, const State& initial,
                          const SimulationOptions& options, const ObservationSink& sink = {},
                          const ObservationSink& output_samples = {});

}  // namespace truckopt
