// A run's two time histories formatted while it goes on, on a side thread (SideThread):
// a default curve entry's 5.5 ms of formatting hidden behind its 10 ms of simulation.
// The simulation hands over each output sample as it is made (simulate's
// `output_samples`), into a ring of a few dozen; the side thread formats them in batches
// and the texts are ready shortly after the run ends, or written to the run's folder from
// the side thread while the caller writes the rest.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"
#include "output/csv_text.hpp"
#include "output/run_directory.hpp"
#include "output/side_thread.hpp"

namespace truckopt {

struct HistoriesCsv {
  std::string timeseries, patches;  // timeseries_csv's and patches_csv's text
};

class StreamedHistories {
 public:
  // For a run of about `samples` output samples (sample_capacity of its options): the
  // room its texts are given at the start.
  explicit StreamedHistories(std::size_t samples);
  StreamedHistories(const StreamedHistories&) = delete;
  StreamedHistories& operator=(const StreamedHistories&) = delete;
  ~StreamedHistories();

  // On the run's thread: the next output sample (it waits while the side thread is a
  // ring's worth of samples behind).
  void add(const Observation& o);
  // The texts of `r`'s samples: those handed over, when they are r's (else, which the
  // simulation never gives, formatted afresh from r).
  HistoriesCsv finish(const SimulationResult& r);
  // The same texts written to `dir` (a copy, holding its lock) as timeseries.csv and
  // patches.csv, by the side thread while the caller goes on (writing 1.7 MB took a default
  // curve entry 0.4 ms); written() returns when they are and rethrows what failed.
  void write_to(const RunDirectory& dir, const SimulationResult& r);
  void written();

 private:
  void format();       // the side thread's work
  void format_rows();  // its rows, until stop
  void end_run(std::optional<RunDirectory> dir);  // no more samples; the texts go to dir, if any
  void stop();

  static constexpr std::size_t kBatch = 16;         // samples a wake-up: 40 wake-ups, not 600
  static constexpr std::size_t kRing = 8 * kBatch;  // samples held: 0.4 MB, whatever the run
  std::vector<Observation> ring_;  // sample n in slot n % kRing, from n's add until formatted
  std::size_t added_ = 0;          // the run's thread only
  std::size_t room_until_ = kRing; // added_ may grow to this before the run's thread asks again
  std::mutex mutex_;
  std::condition_variable more_, room_;
  std::size_t published_ = 0;      // under mutex_: samples the side thread may format
  std::size_t formatted_ = 0;      // under mutex_: samples formatted (their slots free again)
  bool finished_ = false;          // under mutex_
  bool broken_ = false;            // under mutex_: the side thread failed
  std::optional<RunDirectory> folder_;  // set with finished_: where the side thread writes
  CsvText series_, patches_;       // the side thread's only, until it has ended
  std::optional<SideThread> thread_;
};

}  // namespace truckopt
