// The typed outcome of one evaluated design: what its runs did, scenario by scenario, and
// the stability and safety numbers its fitness was made of. It travels with the fitness in
// `Evaluation`: in memory, in the evaluation database (as columns) and over MPI (as
// bytes), so that no one re-simulates a design to learn what was already computed, and no
// one parses prose. Units SI; problems without an outcome (test functions, calibration)
// leave it empty.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"  // RunStatus
#include "critical_speed.hpp"

namespace truckopt {

// One scenario's run of a design.
struct ScenarioOutcome {
  RunStatus status = RunStatus::ok;
  std::string message;             // the run's reason when status != ok
  double total_wear_work = 0.0;    // J, all wheelsets
  double peak_flange_force = 0.0;  // N, over all wheelsets
  double sustained_l_over_v = 0.0; // largest wheel L/V held for 50 ms (kFreightLvWindow)
  bool operator==(const ScenarioOutcome& o) const;
};

// Names of the critical speed's statuses, for the database ("found", ...).
const char* to_string(CriticalSpeed::Status s);
bool parse_critical_speed_status(const std::string& text, CriticalSpeed::Status& out);
// Names of the run statuses, read back (to_string(RunStatus) writes them).
bool parse_run_status(const std::string& text, RunStatus& out);

struct CriticalSpeedOutcome {
  CriticalSpeed::Status status = CriticalSpeed::Status::found;
  double speed = 0.0;      // m/s as the problem used it (0 when unstable throughout)
  double frequency = 0.0;  // Hz of the critical mode (linear method)
  std::string mode;        // the critical mode's description (linear method)
  bool operator==(const CriticalSpeedOutcome& o) const;
};

struct Outcome {
  std::vector<ScenarioOutcome> scenarios;           // in the scenario set's order
  std::optional<CriticalSpeedOutcome> critical_speed;  // when the problem computed it
  std::optional<double> sustained_l_over_v;  // largest over the scenarios, with an L/V limit
  // Margins of the limits a study sets, as constraints g <= 0 read (whether the problem
  // treats them as constraints or penalties): 1 - v_c / v_target, L/V / limit - 1.
  std::optional<double> critical_speed_margin;
  std::optional<double> l_over_v_margin;
  bool empty() const { return scenarios.empty() && !critical_speed && !sustained_l_over_v; }
  bool operator==(const Outcome& o) const;
};

// The outcome as bytes (for MPI: the same machine word order on every rank), appended to
// `out`; read_outcome reads one back from `in` at `at`, advancing it, and throws
// std::runtime_error on a short or malformed message.
void append_outcome(std::string& out, const Outcome& o);
Outcome read_outcome(const std::string& in, std::size_t& at);

}  // namespace truckopt
