// The shape every optimisation problem takes, after pagmo's user-defined problems: a
// fitness vector [objective, inequality constraints <= 0 ...] over a bounded box, so that
// one problem feeds every solver adapter. Problems are small values; a solver may copy
// them.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "outcome.hpp"

namespace truckopt {

// One finished evaluation, as the evaluation store keeps it.
struct Evaluation {
  std::vector<double> x;        // as the solver asked (the unit box for designs)
  std::vector<double> fitness;  // [f..., g...]
  double wall_time = 0.0;       // s
  Outcome outcome;              // what the runs did (empty for problems without one)
};

// Called once per design of a batch as soon as it is finished (from any thread, never two
// at once), with its index in the batch.
using EvaluationFinished = std::function<void(std::size_t index, const Evaluation&)>;

class Problem {
 public:
  virtual ~Problem() = default;
  // [f, g_1, ..., g_m] with g_i <= 0 feasible ([f_1..f_k, g...] for k = get_nobj()).
  virtual std::vector<double> fitness(const std::vector<double>& x) const = 0;
  // The same, with the typed outcome of what was evaluated (per-scenario metrics and
  // statuses, critical speed, L/V) for the evaluation record; problems without one leave
  // it empty.
  virtual std::vector<double> fitness(const std::vector<double>& x, Outcome& outcome) const {
    outcome = Outcome{};
    return fitness(x);
  }
  // Many designs at once (a generation, a set of difference probes, a sweep): problems
  // that can run them in parallel, here or on other machines, override this. The result
  // is the same as evaluating them one by one, in any order.
  virtual std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                                const EvaluationFinished& finished = {}) const;
  virtual std::pair<std::vector<double>, std::vector<double>> get_bounds() const = 0;
  virtual std::size_t get_nic() const { return 0; }  // number of inequality constraints
  virtual std::size_t get_nobj() const { return 1; }  // objectives before the constraints
};

// Evaluates one design through `fitness` (which fills in the outcome), timing it: the
// building block of every batch.
Evaluation timed_evaluation(const std::vector<double>& x,
                            const std::function<std::vector<double>(Outcome& outcome)>& fitness);
inline Evaluation timed_evaluation(const Problem& problem, const std::vector<double>& x) {
  return timed_evaluation(x, [&](Outcome& outcome) { return problem.fitness(x, outcome); });
}

// Runs `xs` on `threads` workers through `evaluate_one`, reporting each as it finishes.
std::vector<Evaluation> parallel_batch(const std::vector<std::vector<double>>& xs, int threads,
                                       const std::function<Evaluation(const std::vector<double>&)>& evaluate_one,
                                       const EvaluationFinished& finished);

}  // namespace truckopt
