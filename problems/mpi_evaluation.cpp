// The MPI module, libtruckopt_mpi.so (module_loader.hpp); mpi_session.cpp opens it.
#include "mpi_evaluation.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

// Every call goes through the PMPI_ names: Ipopt's sequential MUMPS (libdmumps_seq)
// exports stub MPI_Init, MPI_Finalize, MPI_Comm_rank and MPI_Wtime, and the dynamic linker
// binds whichever library loads first, so MPI_Comm_rank could answer 0 on every rank.
namespace truckopt {
namespace {

constexpr int kResultTag = 7;

int rank() {
  int r = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int n = 1;
  PMPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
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

// Work on the wire: a worker asks for designs (kRequestTag, how many it can take); rank 0
// answers with their indices (kWorkTag; none: the batch is done for it; kLater alone: ask
// again once the designs you hold are done).
constexpr int kRequestTag = 8, kWorkTag = 9;
constexpr std::uint64_t kLater = std::numeric_limits<std::uint64_t>::max();

// The next designs of a batch, taken by rank 0's own threads and by its dispatcher for the
// other ranks alike: whoever is free takes the next ones.
class WorkQueue {
 public:
  explicit WorkQueue(std::size_t count) : count_(count) {}
  std::vector<std::uint64_t> take(std::size_t n) {
    std::vector<std::uint64_t> out;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = next_.fetch_add(1);
      if (i >= count_) break;
      out.push_back(i);
    }
    return out;
  }
  // Nothing more to hand out (the batch failed here): the other ranks finish what they
  // hold and are released.
  void close() { next_.store(count_); }
  std::size_t left() const {
    const std::size_t n = next_.load();
    return n < count_ ? count_ - n : 0;
  }

 private:
  std::size_t count_;
  std::atomic<std::size_t> next_{0};
};

// Evaluates designs `indices` of `xs` on this rank's threads, each reported through `done`.
void run_designs(const Problem& inner, const std::vector<std::vector<double>>& xs,
                 const std::vector<std::uint64_t>& indices,
                 const std::function<void(std::size_t, const Evaluation&)>& done) {
  std::vector<std::vector<double>> subset;
  for (std::uint64_t i : indices) subset.push_back(xs[i]);
  inner.batch_fitness(subset, [&](std::size_t k, const Evaluation& e) { done(indices[k], e); });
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

void start(int& argc, char**& argv) {
  int provided = 0;
  // Results are sent from the evaluation threads, one at a time (their callback is
  // serialised), so SERIALIZED suffices.
  PMPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    PMPI_Finalize();
    throw std::runtime_error("mpi: the MPI library does not support MPI_THREAD_SERIALIZED");
  }
}

void finish() { PMPI_Finalize(); }

void release() {
  Header stop;
  broadcast_header(stop);
}

std::vector<Evaluation> spread(const Problem& inner, std::size_t threads, const std::vector<std::vector<double>>& xs,
                               const EvaluationFinished& finished) {
  Header h{xs.size(), xs.front().size()};
  broadcast_header(h);
  std::vector<double> flat;
  for (const auto& x : xs) flat.insert(flat.end(), x.begin(), x.end());
  PMPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);

  // Dynamic scheduling: a dispatcher thread (the only one to call MPI during the batch)
  // answers the other ranks' requests from the queue and collects their results, while
  // this thread's evaluations take from the same queue, `threads` designs at a time.
  // Every design's evaluation is deterministic, so which rank ran it changes nothing.
  std::vector<Evaluation> out(xs.size());
  WorkQueue queue(xs.size());
  std::mutex report;  // finished() and out[] from both threads
  auto record = [&](std::size_t i, const Evaluation& e) {
    const std::lock_guard<std::mutex> lock(report);
    out[i] = e;
    if (finished) finished(i, e);
  };
  std::exception_ptr dispatch_error;
  std::thread dispatcher([&] {
    try {
      // Done when every other rank has been told the queue is empty and every design
      // handed out has come back (a rank asks for its next designs before it runs these).
      std::size_t outstanding = 0;
      // Designs each rank holds, and how many it takes at a time (rank 0: its threads).
      std::vector<std::size_t> held(static_cast<std::size_t>(size()), 0);
      std::vector<std::size_t> takes(held.size(), 0);
      takes[0] = static_cast<std::size_t>(threads);
      for (int released = 0; released < size() - 1 || outstanding > 0;) {
        // Polled with a nap, not a blocking probe: Open MPI's blocking calls spin, and this
        // thread shares rank 0's cores with its evaluations. The naps cost no rank any
        // waiting: each has its next designs asked for before it needs them.
        MPI_Status status;
        int pending = 0;
        PMPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &pending, &status);
        if (!pending) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        int bytes = 0;
        PMPI_Get_count(&status, MPI_CHAR, &bytes);
        std::string message(static_cast<std::size_t>(bytes), '\0');
        PMPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                  MPI_STATUS_IGNORE);
        if (status.MPI_TAG == kRequestTag) {
          std::uint64_t wanted = 0;
          if (message.size() != sizeof wanted) throw std::runtime_error("mpi: a malformed request");
          std::memcpy(&wanted, message.data(), sizeof wanted);
          const auto source = static_cast<std::size_t>(status.MPI_SOURCE);
          takes[source] = static_cast<std::size_t>(wanted);
          // A rank asks for its next designs before it runs those it holds. Near the
          // batch's end those would wait for it while another rank's slots go idle (half a
          // design a generation, 0.5 s of the committed front on two ranks): it asks again
          // once free, when the others' slots could not take all that is left.
          std::size_t others = 0;
          for (std::size_t r = 0; r < takes.size(); ++r)
            if (r != source) others += takes[r];
          if (held[source] > 0 && queue.left() > 0 && queue.left() <= others) {
            PMPI_Send(&kLater, 1, MPI_UINT64_T, status.MPI_SOURCE, kWorkTag, MPI_COMM_WORLD);
            continue;
          }
          const std::vector<std::uint64_t> work = queue.take(static_cast<std::size_t>(wanted));
          PMPI_Send(work.data(), static_cast<int>(work.size()), MPI_UINT64_T, status.MPI_SOURCE, kWorkTag,
                    MPI_COMM_WORLD);
          if (work.empty()) ++released;
          outstanding += work.size();
          held[source] += work.size();
          continue;
        }
        Evaluation e;
        const std::size_t i = decode(message, e);
        if (i >= xs.size()) throw std::runtime_error("mpi: a result for a design not asked");
        e.x = xs[i];
        record(i, e);
        --outstanding;
        --held[static_cast<std::size_t>(status.MPI_SOURCE)];
      }
    } catch (...) {
      dispatch_error = std::current_exception();
    }
  });
  std::exception_ptr local_error;
  try {
    for (;;) {
      const std::vector<std::uint64_t> work = queue.take(threads);
      if (work.empty()) break;
      run_designs(inner, xs, work, record);
    }
  } catch (...) {  // the dispatcher must still release the other ranks before this leaves
    local_error = std::current_exception();
    queue.close();
  }
  dispatcher.join();
  if (local_error) std::rethrow_exception(local_error);
  if (dispatch_error) std::rethrow_exception(dispatch_error);
  return out;
}

void serve(const Problem& inner, int threads) {
  for (;;) {
    Header h;
    broadcast_header(h);
    if (h.count == 0) return;
    const std::vector<std::vector<double>> xs = receive_batch(h);
    // As many designs at a time as this rank has threads, the next ones asked for before
    // these run, so that none waits for rank 0's answer; until none are left.
    const std::uint64_t wanted = static_cast<std::uint64_t>(std::max(1, threads));
    auto ask = [&] { PMPI_Send(&wanted, static_cast<int>(sizeof wanted), MPI_CHAR, 0, kRequestTag, MPI_COMM_WORLD); };
    ask();
    for (;;) {
      MPI_Status status;
      PMPI_Probe(0, kWorkTag, MPI_COMM_WORLD, &status);
      int count = 0;
      PMPI_Get_count(&status, MPI_UINT64_T, &count);
      std::vector<std::uint64_t> work(static_cast<std::size_t>(count));
      PMPI_Recv(work.data(), count, MPI_UINT64_T, 0, kWorkTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (work.empty()) break;
      if (work.size() == 1 && work[0] == kLater) {  // free now: ask again
        ask();
        continue;
      }
      for (std::uint64_t i : work)
        if (i >= xs.size()) throw std::runtime_error("mpi: work for a design not in the batch");
      ask();
      run_designs(inner, xs, work, [](std::size_t i, const Evaluation& e) {
        const std::string m = encode(i, e);
        PMPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
      });
    }
  }
}

constexpr MpiModule kModule{&start, &finish, &rank, &size, &spread, &release, &serve};

}  // namespace
}  // namespace truckopt

extern "C" const truckopt::MpiModule* truckopt_mpi_module() { return &truckopt::kModule; }
