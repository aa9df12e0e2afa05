// The program's side of MPI: whether mpirun started it, and the door to the MPI module
// (mpi_evaluation.cpp), opened only then.
#include <cstdlib>

#include "mpi_evaluation.hpp"

namespace truckopt {
namespace {

const MpiModule* g_mpi = nullptr;  // set for the session's life under mpirun

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpirun()) return;
  const MpiModule& mpi = mpi_module();
  mpi.start(argc, argv);
  g_mpi = &mpi;
}

MpiSession::~MpiSession() {
  if (g_mpi) g_mpi->finish();
  g_mpi = nullptr;
}

int MpiSession::rank() { return g_mpi ? g_mpi->rank() : 0; }

int MpiSession::size() { return g_mpi ? g_mpi->size() : 1; }

MpiProblem::~MpiProblem() {
  if (g_mpi && MpiSession::size() > 1) g_mpi->release();
}

std::vector<Evaluation> MpiProblem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                                  const EvaluationFinished& finished) const {
  if (!g_mpi || MpiSession::size() == 1 || xs.empty()) return inner_.batch_fitness(xs, finished);
  return g_mpi->spread(inner_, threads_, xs, finished);
}

void serve_evaluations(const Problem& inner, int threads) {
  if (g_mpi) g_mpi->serve(inner, usable_threads(threads));
}

}  // namespace truckopt
