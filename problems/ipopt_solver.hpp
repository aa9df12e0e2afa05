// Ipopt, through its TNLP interface (Debian's pagmo is built without it). Ipopt 3.11 cannot
// difference the objective itself, so gradients and constraint Jacobians come from central
// differences computed here, the 2n probes of each one batch of the problem (run in parallel
// by problems that can); the Hessian is
// Ipopt's limited-memory approximation. Suits smooth formulations (KS aggregate, penalty
// instead of the worst case) of problems whose evaluations are cheap enough for 2n per
// step. Ipopt's linear solver (MUMPS) is not thread-safe: never run two solves at once.
#pragma once

#include "nlopt_solver.hpp"  // OptimizeResult
#include "problem.hpp"

namespace truckopt {

struct IpoptOptions {
  int max_iterations = 100;
  double tolerance = 1e-8;       // Ipopt's tol (scaled KKT error)
  double difference_step = 1e-5; // in the problem's coordinates (the unit box for designs)
  // False, with the reason in *why, unless every option is positive.
  bool IsValid(std::string* why) const;
};

// Throws std::invalid_argument for options that are not IsValid. Opens the Ipopt module
// (module_loader.hpp) on its first call.
OptimizeResult minimize_ipopt(const Problem& problem, const std::vector<double>& x0,
                              const IpoptOptions& options);

// The module's table, and the module opened once.
struct IpoptModule {
  OptimizeResult (*minimize)(const Problem&, const std::vector<double>&, const IpoptOptions&);
};
const IpoptModule& ipopt_module();

}  // namespace truckopt

extern "C" const truckopt::IpoptModule* truckopt_ipopt_module();
