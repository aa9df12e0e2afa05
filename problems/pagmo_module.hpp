// pagmo behind a door: the entry points of pagmo_solver.hpp that need pagmo live in the
// shared module libtruckopt_pagmo.so, beside the executable, opened on first use, so
// that a process which traces no front never loads libpagmo (its start-up costs about
// 50 ms: serialisation types registered by the hundred). The module resolves the Problem
// machinery from the executable, which exports truckopt's symbols (cmake/program_exports.list).
#pragma once

#include <memory>
#include <vector>

#include "pagmo_solver.hpp"

namespace truckopt {

struct PagmoModule {
  ParetoFront (*pareto_front)(const Problem&, const MultiObjectiveOptions&, const std::vector<double>&,
                              const GenerationFinished&);
  double (*hypervolume)(const std::vector<std::vector<double>>&, const std::vector<double>&);
  std::unique_ptr<Problem> (*zdt_problem)(unsigned, unsigned);
};

// The module's entry points; loads it once (thread-safe). Throws std::runtime_error naming
// the file when it cannot be opened.
const PagmoModule& pagmo_module();

}  // namespace truckopt

extern "C" const truckopt::PagmoModule* truckopt_pagmo_module();
