// truckopt pareto: the front of a trade-off (critical speed against wear work or flange
// force) over a study's design space, with pagmo, every evaluation in evaluations.db, and
// under mpirun the evaluations spread over all ranks.
#pragma once

#include "cli/study_args.hpp"

namespace truckopt {

using ParetoArgs = StudyArgs;

// Exit code: 0 ok, 2 bad input. Under MPI, ranks other than 0 serve evaluations and
// write nothing.
int run_pareto(const ParetoArgs& args);

}  // namespace truckopt
