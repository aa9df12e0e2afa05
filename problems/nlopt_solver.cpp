// NLopt's side in the program: its options, the names of its methods and the door to its
// module (nlopt_module.cpp).
#include "nlopt_solver.hpp"

#include <stdexcept>
#include <utility>

namespace truckopt {

const char* to_string(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::bobyqa: return "bobyqa";
    case NloptAlgorithm::cobyla: return "cobyla";
    case NloptAlgorithm::sbplx: return "sbplx";
    case NloptAlgorithm::direct_l: return "direct-l";
    case NloptAlgorithm::crs2: return "crs2";
    case NloptAlgorithm::isres: return "isres";
    case NloptAlgorithm::mlsl: return "mlsl";
  }
  return "";
}

const char* to_string(SolverStatus::Termination t) {
  switch (t) {
    case SolverStatus::Termination::not_run: return "not run";
    case SolverStatus::Termination::converged: return "converged";
    case SolverStatus::Termination::evaluation_limit: return "evaluation limit";
    case SolverStatus::Termination::time_limit: return "time limit";
    case SolverStatus::Termination::roundoff_limited: return "roundoff limited";
    case SolverStatus::Termination::stopped: return "stopped";
    case SolverStatus::Termination::failed: return "failed";
  }
  return "unknown";
}

bool NloptOptions::IsValid(std::string* why) const {
  if (max_evaluations >= 1 && relative_tolerance > 0 && constraint_tolerance >= 0 && penalty >= 0) return true;
  if (why)
    *why = "nlopt options: max_evaluations must be at least 1, the tolerances positive and the penalty at least 0";
  return false;
}

bool parse_nlopt_algorithm(const std::string& name, NloptAlgorithm& out) {
  for (NloptAlgorithm a : {NloptAlgorithm::bobyqa, NloptAlgorithm::cobyla, NloptAlgorithm::sbplx,
                           NloptAlgorithm::direct_l, NloptAlgorithm::crs2, NloptAlgorithm::isres,
                           NloptAlgorithm::mlsl})
    if (name == to_string(a)) {
      out = a;
      return true;
    }
  return false;
}

OptimizeResult minimize_nlopt(const Problem& problem, std::vector<double> x0, const NloptOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  return nlopt_module().minimize(problem, std::move(x0), o);
}

}  // namespace truckopt
