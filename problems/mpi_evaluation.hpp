// Evaluation across machines with MPI (OpenMPI): the solver runs on rank 0 and every
// batch it asks (a generation, Ipopt's difference probes, a sweep) is dealt round-robin to
// all ranks, rank 0 included; each rank runs its share with its own threads and sends each
// result back as it finishes. Designs are evaluated deterministically, so the answers, and
// with them the solver's path, are the same for any number of ranks.
//
//   mpirun -np 8 --hostfile hosts truckopt pareto study.yaml
//
// Every rank reads the study and builds the same problem; only rank 0 writes files.
#pragma once

#include "problem.hpp"

namespace truckopt {

// MPI for the life of the process, initialised only when mpirun (or another PMI launcher)
// started it: a plain run never touches MPI.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  static int rank();  // 0 without MPI
  static int size();  // 1 without MPI
};

// Rank 0's view of `inner`: batches spread over the ranks. Single evaluations run here.
// Its destruction releases the other ranks (they return from serve_evaluations).
class MpiProblem : public Problem {
 public:
  explicit MpiProblem(const Problem& inner) : inner_(inner) {}
  ~MpiProblem() override;
  MpiProblem(const MpiProblem&) = delete;
  MpiProblem& operator=(const MpiProblem&) = delete;
  std::vector<double> fitness(const std::vector<double>& x) const override { return inner_.fitness(x); }
  std::vector<double> fitness(const std::vector<double>& x, Outcome& outcome) const override {
    return inner_.fitness(x, outcome);
  }
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished = {}) const override;
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override { return inner_.get_bounds(); }
  std::size_t get_nic() const override { return inner_.get_nic(); }
  std::size_t get_nobj() const override { return inner_.get_nobj(); }

 private:
  const Problem& inner_;
};

// The other ranks: evaluate their share of every batch rank 0 sends, until it is done.
void serve_evaluations(const Problem& inner);

}  // namespace truckopt
