#include "problem.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace truckopt {

Evaluation timed_evaluation(const Problem& problem, const std::vector<double>& x) {
  const auto start = std::chrono::steady_clock::now();
  Evaluation e;
  e.x = x;
  e.fitness = problem.fitness(x, e.details);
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
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::exception_ptr error;  // the first failure, rethrown once every worker has stopped
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < xs.size();) {
      try {
        out[i] = evaluate_one(xs[i]);  // each worker writes only its own slot
        std::lock_guard<std::mutex> lock(report);
        if (finished && !error) finished(i, out[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!error) error = std::current_exception();
        next = xs.size();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(xs.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace truckopt
