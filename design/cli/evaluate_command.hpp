// truckopt evaluate STUDY.yaml --params FILE: one design of a study, for an optimiser that
// runs a program per design (Dakota's fork interface, OpenMDAO's external code component).
// FILE is JSON: each design variable by name, a number in SI or a string with a unit
// ({"k_S": "2e6 lbf/ft", "k_PY": 1.5e7}); a variable left out keeps the base design's
// value. The answer, on stdout or into --out FILE (written whole or not at all), is JSON:
// the design in SI, the fitness as the study's solver sees it (objectives, then constraints
// g <= 0), each scenario's status and metrics, the critical speed and the margins: what the
// optimiser records of the same design, to the last digit.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct EvaluateArgs {
  std::string study;
  std::vector<std::string> overrides;  // key=value on the study
  std::string params;                  // the design, JSON
  std::string out;                     // empty: stdout
};

// 0 evaluated (a design whose runs fail is an answer: its statuses say so), 2 bad input.
int run_evaluate(const EvaluateArgs& args);

}  // namespace truckopt
