// A run's two time histories formatted while it goes on, on a side thread (SideThread):
// a default curve entry's 5.5 ms of formatting hidden behind its 10 ms of simulation.
// The simulation hands over each output sample as it is made (simulate's `samples`); the
// side thread formats them in batches and the texts are ready shortly after the run ends.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"
#include "output/csv_text.hpp"
#include "output/side_thread.hpp"

namespace truckopt {

struct HistoriesCsv {
  std::string timeseries, patches;  // timeseries_csv's and patches_csv's text
};

class StreamedHistories {
 public:
  // For a run of at most `capacity` samples (sample_capacity of its options).
  explicit StreamedHistories(std::size_t capacity);
  StreamedHistories(const StreamedHistories&) = delete;
  StreamedHistories& operator=(const StreamedHistories&) = delete;
  ~StreamedHistories();

  // On the run's thread: the next output sample.
  void add(const Observation& o);
  // The texts of `r`'s samples: those handed over, when they are r's (else, which the
  // simulation never gives, formatted afresh from r).
  HistoriesCsv finish(const SimulationResult& r);

 private:
  void format();  // the side thread's work
  void stop();

  static constexpr std::size_t kBatch = 16;  // samples a wake-up: 40 wake-ups, not 600
  std::vector<Observation> samples_;  // reserved: never reallocated, so the side thread
  const Observation* first_;          // reads its elements through first_ only
  bool overflowed_ = false;           // more samples than capacity: not streamed
  std::mutex mutex_;
  std::condition_variable more_;
  std::size_t published_ = 0;         // samples the side thread may format (under mutex_)
  bool finished_ = false;             // (under mutex_)
  CsvText series_, patches_;          // the side thread's only, until it has ended
  std::optional<SideThread> thread_;
};

}  // namespace truckopt
