// NLopt, called directly (Debian's pagmo is built without it). The adapter keeps the best
// point itself: NLopt 2.7.1's COBYLA can return a worse point than the best it evaluated,
// and BOBYQA can return one a round-off outside the bounds (clamped here).
#pragma once

#include <string>
#include <vector>

#include "problem.hpp"

namespace truckopt {

enum class NloptAlgorithm { bobyqa, cobyla, sbplx, direct_l, crs2, isres, mlsl };
bool parse_nlopt_algorithm(const std::string& name, NloptAlgorithm& out);
const char* to_string(NloptAlgorithm a);

struct NloptOptions {
  NloptAlgorithm algorithm = NloptAlgorithm::bobyqa;
  int max_evaluations = 200;
  double relative_tolerance = 1e-8;  // on x (ftol is not used: black-box noise)
  double constraint_tolerance = 1e-8;
  unsigned seed = 1;                 // for the stochastic global methods
  // Methods without constraint support (BOBYQA, Sbplx, DIRECT-L, CRS2, MLSL) see
  // f + penalty * sum max(0, g)^2.
  double penalty = 1e3;
  // False, with the reason in *why, for options no solve can use (no evaluations, a
  // tolerance or penalty not positive).
  bool IsValid(std::string* why) const;
};

// How a solve ended, as data (after Ceres' Summary::termination_type): the kind of end to
// branch on, the solver's own return code, and its words.
struct SolverStatus {
  enum class Termination {
    not_run,           // the solver did not start (Ipopt failed to initialise)
    converged,         // a tolerance or the stop value reached
    evaluation_limit,  // max_evaluations (NLopt) or max_iterations (Ipopt) spent
    time_limit,
    roundoff_limited,  // no further progress in floating point (the best point stands)
    stopped,           // forced or user-requested stop
    failed,            // the solver reports an error or an infeasible problem
  };
  Termination termination = Termination::not_run;
  int code = 0;         // NLopt's nlopt_result or Ipopt's SolverReturn, as the library numbers it
  std::string message;  // for people and summary.json: "nlopt code 4", "ipopt status 1", or
                        // the message of the exception NLopt stopped with
  // A normal end: converged or a limit reached; the best point is an answer.
  bool ok() const {
    return termination == Termination::converged || termination == Termination::evaluation_limit ||
           termination == Termination::time_limit;
  }
};
const char* to_string(SolverStatus::Termination t);

struct OptimizeResult {
  std::vector<double> x;   // best feasible point (or least infeasible if none)
  double f = 0.0;          // its objective
  bool feasible = false;
  int evaluations = 0;
  SolverStatus status;     // how the solve ended
};

// Throws std::invalid_argument for options that are not IsValid. Opens the NLopt module
// (module_loader.hpp) on its first call.
OptimizeResult minimize_nlopt(const Problem& problem, std::vector<double> x0,
                              const NloptOptions& options);

// The module's table, and the module opened once.
struct NloptModule {
  OptimizeResult (*minimize)(const Problem&, std::vector<double>, const NloptOptions&);
};
const NloptModule& nlopt_module();

}  // namespace truckopt

extern "C" const truckopt::NloptModule* truckopt_nlopt_module();
