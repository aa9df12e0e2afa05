// truckopt stability: linear and nonlinear critical speed of a case's car on tangent track.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct StabilityArgs {
  std::string file;                    // empty: the embedded baseline
  std::vector<std::string> overrides;  // key=value
  std::string method = "linear";       // linear | nonlinear | both
  std::string speeds = "5:60:12";      // a:b:n in m/s, for the scan and the search range
  std::string out;
  bool no_figures = false;
};

// Exit code: 0 ok, 2 bad input.
int run_stability(const StabilityArgs& args);

}  // namespace truckopt
