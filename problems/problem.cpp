#include "problem.hpp"

#include <chrono>
#include <mutex>

#include "parallel.hpp"

namespace truckopt {

Evaluation timed_evaluation(const std::vector<double>& x,
                            const std::function<std::vector<double>(Outcome& outcome)>& fitness) {
  const auto start = std::chrono::steady_clock::now();
  Evaluation e;
  e.x = x;
  e.fitness = fitness(e.outcome);
  e.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

std::vector<Evaluation> Problem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                               const EvaluationFinished& finished) const {
  return parallel_batch(xs, 1, [this](const std::vector<double>& x) { return timed_evaluation(*this, x); },
                        finished);
}

std::vector<Evaluation> parallel_batch(const std::vector<std::vector<double>>& xs, int threads,
                                       const std::function<Evaluation(const std::vector<double>&)>& evaluate_one,
                                       const EvaluationFinished& finished) {
  std::vector<Evaluation> out(xs.size());
  std::mutex report;
  parallel_for(xs.size(), threads, [&](std::size_t i) {
    out[i] = evaluate_one(xs[i]);  // each worker writes only its own slot
    std::lock_guard<std::mutex> lock(report);
    if (finished) finished(i, out[i]);
  });
  return out;
}

}  // namespace truckopt
