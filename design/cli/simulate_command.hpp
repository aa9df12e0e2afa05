// truckopt simulate: read a case, run it, write the run folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace truckopt {

struct SimulateArgs {
  std::string file;                    // empty: the embedded baseline
  std::vector<std::string> overrides;  // key=value
  std::string out;                     // empty: runs/<stamp>-simulate
  std::string integrator;              // empty: as the case says
  std::optional<double> dt;
  bool no_figures = false;
};

// Returns the process exit code: 0 ok, 1 the run stopped early (status in summary.json),
// 2 bad input.
int run_simulate(const SimulateArgs& args);

}  // namespace truckopt
