// The command line of the study commands (optimize, pareto, calibrate): a study YAML,
// overrides on it, the output folder, and whether to resume from its evaluation database.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct StudyArgs {
  std::string study;                   // study YAML
  std::vector<std::string> overrides;  // key=value on the study
  std::string out;                     // empty: runs/<stamp>-<command>
  bool resume = false;                 // answer finished evaluations from out/evaluations.db
  bool no_figures = false;
};

}  // namespace truckopt
