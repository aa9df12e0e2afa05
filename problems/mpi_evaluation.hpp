// Evaluation across machines with MPI (OpenMPI): the solver runs on rank 0 and every
// batch it asks (a generation, Ipopt's difference probes, a sweep) is handed out
// dynamically: each rank, rank 0 included, takes as many designs as it has threads, and
// when it has finished them takes the next, so a slow design (a hard-flanging run) holds
// up no rank's share. Results are sent back as they finish. Designs are evaluated
// deterministically, so the answers, and with them the solver's path, are the same for
// any number of ranks and any order of completion.
//
//   mpirun -np 8 --hostfile hosts truckopt pareto study.yaml
//
// Every rank reads the study and builds the same problem; only rank 0 writes files.
#pragma once

#include "parallel.hpp"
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
  // `threads`: the designs this rank evaluates at once (the problem's own threads), at
  // most its cores (usable_threads).
  explicit MpiProblem(const Problem& inner, int threads = 1)
      : inner_(inner), threads_(static_cast<std::size_t>(usable_threads(threads))) {}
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
  std::size_t threads_;
};

// The other ranks: take `threads` designs at a time (at most their cores) of every batch
// rank 0 sends and evaluate them, until it is done.
void serve_evaluations(const Problem& inner, int threads = 1);

// The module's table (MPI initialised and finished, this rank and the number of ranks, a
// batch spread over the ranks, the others released, a rank serving), and the module
// opened once: by MpiSession, only under mpirun.
struct MpiModule {
  void (*start)(int&, char**&);
  void (*finish)();
  int (*rank)();
  int (*size)();
  std::vector<Evaluation> (*spread)(const Problem&, std::size_t threads, const std::vector<std::vector<double>>&,
                                    const EvaluationFinished&);
  void (*release)();
  void (*serve)(const Problem&, int threads);
};
const MpiModule& mpi_module();

}  // namespace truckopt

extern "C" const truckopt::MpiModule* truckopt_mpi_module();
