#include "mpi_evaluation.hpp"

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

// Every call goes through the PMPI_ names: Ipopt's sequential MUMPS (libdmumps_seq)
// exports stub MPI_Init, MPI_Finalize, MPI_Comm_rank and MPI_Wtime, and the dynamic linker
// binds whichever library loads first, so MPI_Comm_rank could answer 0 on every rank.
namespace truckopt {
namespace {

constexpr int kResultTag = 7;
bool g_active = false;

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

// A batch header: the number of designs (0: no more batches) and their dimension.
struct Header {
  std::uint64_t count = 0, dimension = 0;
};

void broadcast_header(Header& h) { PMPI_Bcast(&h, 2, MPI_UINT64_T, 0, MPI_COMM_WORLD); }

// One result on the wire: index, fitness size, fitness, wall time, outcome.
std::string encode(std::size_t index, const Evaluation& e) {
  const std::uint64_t head[2] = {index, e.fitness.size()};
  std::string out(reinterpret_cast<const char*>(head), sizeof head);
  out.append(reinterpret_cast<const char*>(e.fitness.data()), e.fitness.size() * sizeof(double));
  out.append(reinterpret_cast<const char*>(&e.wall_time), sizeof(double));
  append_outcome(out, e.outcome);
  return out;
}

std::size_t decode(const std::string& in, Evaluation& e) {
  std::uint64_t head[2];
  if (in.size() < sizeof head + sizeof(double)) throw std::runtime_error("mpi: short result message");
  std::memcpy(head, in.data(), sizeof head);
  std::size_t at = sizeof head;
  if (in.size() < at + (head[1] + 1) * sizeof(double)) throw std::runtime_error("mpi: short result message");
  e.fitness.resize(head[1]);
  std::memcpy(e.fitness.data(), in.data() + at, head[1] * sizeof(double));
  at += head[1] * sizeof(double);
  std::memcpy(&e.wall_time, in.data() + at, sizeof(double));
  at += sizeof(double);
  e.outcome = read_outcome(in, at);
  if (at != in.size()) throw std::runtime_error("mpi: a result message longer than its content");
  return head[0];
}

// This rank's share of a batch: indices i with i mod size == rank.
std::vector<std::size_t> share(std::size_t count) {
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(MpiSession::rank()); i < count;
       i += static_cast<std::size_t>(MpiSession::size()))
    mine.push_back(i);
  return mine;
}

// Runs this rank's share of the broadcast designs, reporting each through `done`.
void run_share(const Problem& inner, const std::vector<std::vector<double>>& xs,
               const std::function<void(std::size_t, const Evaluation&)>& done) {
  const std::vector<std::size_t> mine = share(xs.size());
  std::vector<std::vector<double>> subset;
  for (std::size_t i : mine) subset.push_back(xs[i]);
  inner.batch_fitness(subset, [&](std::size_t k, const Evaluation& e) { done(mine[k], e); });
}

std::vector<std::vector<double>> receive_batch(const Header& h) {
  std::vector<double> flat(h.count * h.dimension);
  PMPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<std::vector<double>> xs;
  for (std::size_t i = 0; i < h.count; ++i)
    xs.emplace_back(flat.begin() + static_cast<long>(i * h.dimension),
                    flat.begin() + static_cast<long>((i + 1) * h.dimension));
  return xs;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpirun()) return;
  int provided = 0;
  // Results are sent from the evaluation threads, one at a time (their callback is
  // serialised), so SERIALIZED suffices.
  PMPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    PMPI_Finalize();
    throw std::runtime_error("mpi: the MPI library does not support MPI_THREAD_SERIALIZED");
  }
  g_active = true;
}

MpiSession::~MpiSession() {
  if (g_active) PMPI_Finalize();
  g_active = false;
}

int MpiSession::rank() {
  int r = 0;
  if (g_active) PMPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int MpiSession::size() {
  int n = 1;
  if (g_active) PMPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

MpiProblem::~MpiProblem() {
  if (!g_active || MpiSession::size() == 1) return;
  Header stop;
  broadcast_header(stop);
}

std::vector<Evaluation> MpiProblem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                                  const EvaluationFinished& finished) const {
  if (!g_active || MpiSession::size() == 1 || xs.empty()) return inner_.batch_fitness(xs, finished);
  Header h{xs.size(), xs.front().size()};
  broadcast_header(h);
  std::vector<double> flat;
  for (const auto& x : xs) flat.insert(flat.end(), x.begin(), x.end());
  PMPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);

  std::vector<Evaluation> out(xs.size());
  std::size_t local = 0;
  run_share(inner_, xs, [&](std::size_t i, const Evaluation& e) {
    out[i] = e;
    ++local;
    if (finished) finished(i, e);
  });
  for (std::size_t received = local; received < xs.size(); ++received) {
    MPI_Status status;
    PMPI_Probe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &status);
    int bytes = 0;
    PMPI_Get_count(&status, MPI_CHAR, &bytes);
    std::string message(static_cast<std::size_t>(bytes), '\0');
    PMPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Evaluation e;
    const std::size_t i = decode(message, e);
    if (i >= xs.size()) throw std::runtime_error("mpi: a result for a design not asked");
    e.x = xs[i];
    out[i] = e;
    if (finished) finished(i, e);
  }
  return out;
}

void serve_evaluations(const Problem& inner) {
  if (!g_active) return;
  for (;;) {
    Header h;
    broadcast_header(h);
    if (h.count == 0) return;
    const std::vector<std::vector<double>> xs = receive_batch(h);
    run_share(inner, xs, [](std::size_t i, const Evaluation& e) {
      const std::string m = encode(i, e);
      PMPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
    });
  }
}

}  // namespace truckopt
