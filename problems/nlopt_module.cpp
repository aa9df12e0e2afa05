// The NLopt module, libtruckopt_nlopt.so (module_loader.hpp).
#include "nlopt_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlopt.hpp>

#include "first_failure.hpp"

namespace truckopt {
namespace {

nlopt::algorithm nlopt_id(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::bobyqa: return nlopt::LN_BOBYQA;
    case NloptAlgorithm::cobyla: return nlopt::LN_COBYLA;
    case NloptAlgorithm::sbplx: return nlopt::LN_SBPLX;
    case NloptAlgorithm::direct_l: return nlopt::GN_DIRECT_L;
    case NloptAlgorithm::crs2: return nlopt::GN_CRS2_LM;
    case NloptAlgorithm::isres: return nlopt::GN_ISRES;
    case NloptAlgorithm::mlsl: return nlopt::G_MLSL_LDS;
  }
  return nlopt::LN_BOBYQA;
}

bool handles_constraints(NloptAlgorithm a) {
  return a == NloptAlgorithm::cobyla || a == NloptAlgorithm::isres;
}

struct Context {
  const Problem* problem;
  const NloptOptions* options;
  std::vector<double> lower, upper;
  OptimizeResult best;
  double best_violation = std::numeric_limits<double>::infinity();
  // The last fitness, shared by the objective and the constraint callbacks (NLopt calls
  // the objective first at each point).
  std::vector<double> last_x, last_fitness;
  FirstFailure failure;  // NLopt's C++ interface would keep only "nlopt failure"

  const std::vector<double>& fitness_at(const std::vector<double>& x) {
    return failure.guard([&]() -> const std::vector<double>& { return evaluate_at(x); });
  }

 private:
  const std::vector<double>& evaluate_at(const std::vector<double>& x_raw) {
    std::vector<double> x(x_raw.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x_raw[i], lower[i], upper[i]);
    if (x != last_x) {
      last_fitness = problem->fitness(x);
      last_x = x;
      ++best.evaluations;
      double violation = 0.0;
      for (std::size_t i = 1; i < last_fitness.size(); ++i) violation += std::max(0.0, last_fitness[i]);
      const bool feasible = violation <= options->constraint_tolerance;
      const bool better = feasible ? (!best.feasible || last_fitness[0] < best.f)
                                   : (!best.feasible && violation < best_violation);
      if (better) {
        best.x = x;
        best.f = last_fitness[0];
        best.feasible = feasible;
        best_violation = violation;
      }
    }
    return last_fitness;
  }
};

double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  Context& c = *static_cast<Context*>(data);
  const std::vector<double>& f = c.fitness_at(x);
  if (handles_constraints(c.options->algorithm)) return f[0];
  double penalty = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i) penalty += std::pow(std::max(0.0, f[i]), 2);
  return f[0] + c.options->penalty * penalty;
}

struct ConstraintData {
  Context* context;
  std::size_t index;
};

double constraint(const std::vector<double>& x, std::vector<double>&, void* data) {
  const ConstraintData& d = *static_cast<ConstraintData*>(data);
  return d.context->fitness_at(x)[1 + d.index];
}

// The options are checked by minimize_nlopt (nlopt_solver.cpp) before the module opens.
OptimizeResult minimize(const Problem& problem, std::vector<double> x0, const NloptOptions& o) {
  const auto [lower, upper] = problem.get_bounds();
  Context c{&problem, &o, lower, upper, {}, std::numeric_limits<double>::infinity(), {}, {}, {}};
  nlopt::srand(o.seed);
  nlopt::opt opt(nlopt_id(o.algorithm), static_cast<unsigned>(x0.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(objective, &c);
  opt.set_xtol_rel(o.relative_tolerance);
  opt.set_maxeval(o.max_evaluations);
  // First steps of a tenth of the box: NLopt's default for COBYLA can be far too timid or
  // bold when the variables are not scaled to the box.
  std::vector<double> step(x0.size());
  for (std::size_t i = 0; i < step.size(); ++i) step[i] = 0.1 * (upper[i] - lower[i]);
  if (o.algorithm == NloptAlgorithm::bobyqa || o.algorithm == NloptAlgorithm::cobyla ||
      o.algorithm == NloptAlgorithm::sbplx)
    opt.set_initial_step(step);
  nlopt::opt local(nlopt::LN_BOBYQA, static_cast<unsigned>(x0.size()));
  if (o.algorithm == NloptAlgorithm::mlsl) {  // MLSL polishes each start with BOBYQA
    local.set_xtol_rel(o.relative_tolerance);
    opt.set_local_optimizer(local);
  }
  std::vector<ConstraintData> cdata;
  if (handles_constraints(o.algorithm)) {
    for (std::size_t i = 0; i < problem.get_nic(); ++i) cdata.push_back({&c, i});
    for (ConstraintData& d : cdata) opt.add_inequality_constraint(constraint, &d, o.constraint_tolerance);
  }
  for (std::size_t i = 0; i < x0.size(); ++i) x0[i] = std::clamp(x0[i], lower[i], upper[i]);
  double f = 0.0;
  using T = SolverStatus::Termination;
  SolverStatus& status = c.best.status;
  try {
    const nlopt::result r = opt.optimize(x0, f);
    status.code = static_cast<int>(r);
    status.termination = r == nlopt::MAXEVAL_REACHED ? T::evaluation_limit
                         : r == nlopt::MAXTIME_REACHED ? T::time_limit
                                                       : T::converged;  // success, stopval, ftol, xtol
    status.message = "nlopt code " + std::to_string(status.code);
  } catch (const nlopt::roundoff_limited& e) {  // the C++ API throws the negative codes: keep the best
    status = {T::roundoff_limited, nlopt::ROUNDOFF_LIMITED, e.what()};
  } catch (const nlopt::forced_stop& e) {
    status = {T::stopped, nlopt::FORCED_STOP, e.what()};
  } catch (const std::exception& e) {
    status = {T::failed, nlopt::FAILURE, e.what()};
  }
  c.failure.rethrow();
  return c.best;
}

constexpr NloptModule kModule{&minimize};

}  // namespace
}  // namespace truckopt

extern "C" const truckopt::NloptModule* truckopt_nlopt_module() { return &truckopt::kModule; }
