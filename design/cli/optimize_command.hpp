// truckopt optimize: search a truck design over a scenario set (study YAML), with every
// evaluation in evaluations.db and --resume answering the finished ones.
#pragma once

#include "cli/study_args.hpp"

namespace truckopt {

using OptimizeArgs = StudyArgs;

// Exit code: 0 ok, 2 bad input.
int run_optimize(const OptimizeArgs& args);

}  // namespace truckopt
