// Where finished evaluations go as they finish, so that an interrupted optimisation loses
// none: a store answers a design it has seen, and `CachedProblem` asks it before running.
// The store itself (an SQLite file in the run folder) lives in design/, with the files.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problem.hpp"

namespace truckopt {

using EvaluationRecord = Evaluation;

class EvaluationStore {
 public:
  virtual ~EvaluationStore() = default;
  // The evaluation recorded for exactly this x (bit for bit), if any: its fitness and
  // outcome as they were computed (its wall time as recorded).
  virtual std::optional<Evaluation> find(const std::vector<double>& x) const = 0;
  virtual void record(const EvaluationRecord& r) = 0;
};

// A problem whose evaluations are answered from, and recorded in, a store. Solvers are
// deterministic for a given seed, so a resumed run asks the same points in the same order
// and reaches the same result as an uninterrupted one.
class CachedProblem : public Problem {
 public:
  CachedProblem(const Problem& inner, std::shared_ptr<EvaluationStore> store)
      : inner_(inner), store_(std::move(store)) {}
  std::vector<double> fitness(const std::vector<double>& x) const override;
  std::vector<double> fitness(const std::vector<double>& x, Outcome& outcome) const override;
  // The whole evaluation of x, from the store or computed (and recorded) now.
  Evaluation evaluation(const std::vector<double>& x) const;
  // The known designs from the store; the others in one batch of the inner problem, each
  // recorded as it finishes.
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished = {}) const override;
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override {
    return inner_.get_bounds();
  }
  std::size_t get_nic() const override { return inner_.get_nic(); }
  std::size_t get_nobj() const override { return inner_.get_nobj(); }
  long reused() const { return reused_; }
  long computed() const { return computed_; }

 private:
  const Problem& inner_;
  std::shared_ptr<EvaluationStore> store_;  // must be thread-safe (solvers may probe in parallel)
  mutable std::atomic<long> reused_{0}, computed_{0};
};

}  // namespace truckopt
