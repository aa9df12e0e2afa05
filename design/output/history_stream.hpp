// A run's two time histories formatted and written into its folder while it goes on, on a
// side thread (SideThread): a default curve entry's 5.5 ms of formatting and 0.4 ms of
// writing hidden behind its 10 ms of simulation. The simulation hands over each output
// sample as it is made (simulate's `output_samples`), into a ring of a few hundred; the side
// thread formats them in batches and appends the text to the two files (PendingFile) as it
// grows, and puts them in place as timeseries.csv and patches.csv when the run has ended.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <vector>

#include "analysis/simulation.hpp"
#include "output/csv_text.hpp"
#include "output/run_directory.hpp"
#include "output/side_thread.hpp"

namespace truckopt {

class StreamedHistories {
 public:
  // Into `folder` (a copy: the folder stays locked while the stream lives).
  explicit StreamedHistories(RunDirectory folder);
  StreamedHistories(const StreamedHistories&) = delete;
  StreamedHistories& operator=(const StreamedHistories&) = delete;
  ~StreamedHistories();  // files not yet put in place are removed

  // On the run's thread: the next output sample (it waits while the side thread is a
  // ring's worth of samples behind).
  void add(const Observation& o);
  // The run `r` has ended: the side thread writes the rest and puts timeseries.csv and
  // patches.csv in place while the caller goes on; written() returns when it has, and
  // rethrows what failed. A result whose samples are not the ones handed over (which the
  // simulation never gives) is written afresh from its samples.
  void write(const SimulationResult& r);
  void written();

 private:
  void format();       // the side thread's work
  bool format_rows();  // its rows, until the run has ended; whether to keep the files
  void end_run(bool keep);
  void spill(bool all);  // appends the texts to the files: all of them, or once they are long

  // Samples a wake-up: ten a default run. Each wake-up is a system call of the run's thread
  // (a few microseconds on a VM); 16 a batch, 40 of them, were 0.5-1 % of a simulate.
  static constexpr std::size_t kBatch = 64;
  static constexpr std::size_t kRing = 4 * kBatch;  // samples held: 0.8 MB, whatever the run
  static constexpr std::size_t kSpill = 256u << 10; // bytes of a text appended at a time
  RunDirectory folder_;
  std::vector<Observation> ring_;  // sample n in slot n % kRing, from n's add until formatted
  std::size_t added_ = 0;          // the run's thread only
  std::size_t room_until_ = kRing; // added_ may grow to this before the run's thread asks again
  std::mutex mutex_;
  std::condition_variable more_, room_;
  std::size_t published_ = 0;      // under mutex_: samples the side thread may format
  std::size_t formatted_ = 0;      // under mutex_: samples formatted (their slots free again)
  bool finished_ = false;          // under mutex_: no more samples
  bool keep_ = false;              // under mutex_, set with finished_: put the files in place
  bool broken_ = false;            // under mutex_: the side thread failed
  // The side thread's only, until it has ended: the texts not yet appended, and the files.
  CsvText series_, patches_;
  std::optional<PendingFile> series_file_, patches_file_;
  std::optional<SideThread> thread_;
};

}  // namespace truckopt
