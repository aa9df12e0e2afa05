#include "evaluation_store.hpp"

namespace truckopt {

Evaluation CachedProblem::evaluation(const std::vector<double>& x) const {
  if (std::optional<Evaluation> known = store_->find(x)) {
    ++reused_;
    return *known;
  }
  const Evaluation e = timed_evaluation(inner_, x);
  ++computed_;
  store_->record(e);
  return e;
}

std::vector<double> CachedProblem::fitness(const std::vector<double>& x) const { return evaluation(x).fitness; }

std::vector<double> CachedProblem::fitness(const std::vector<double>& x, Outcome& outcome) const {
  Evaluation e = evaluation(x);
  outcome = std::move(e.outcome);
  return e.fitness;
}

std::vector<Evaluation> CachedProblem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                                     const EvaluationFinished& finished) const {
  std::vector<Evaluation> out(xs.size());
  std::vector<std::vector<double>> missing;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (std::optional<Evaluation> known = store_->find(xs[i])) {
      ++reused_;
      out[i] = *known;
      if (finished) finished(i, out[i]);
    } else {
      missing.push_back(xs[i]);
      where.push_back(i);
    }
  }
  if (missing.empty()) return out;
  const std::vector<Evaluation> fresh = inner_.batch_fitness(missing, [&](std::size_t k, const Evaluation& e) {
    ++computed_;
    store_->record(e);  // as it finishes: a run killed mid-batch keeps the finished ones
    if (finished) finished(where[k], e);
  });
  for (std::size_t k = 0; k < fresh.size(); ++k) out[where[k]] = fresh[k];
  return out;
}

}  // namespace truckopt
