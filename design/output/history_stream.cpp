#include "output/history_stream.hpp"

#include "output/history_rows.hpp"
#include "output/report.hpp"

namespace truckopt {

StreamedHistories::StreamedHistories(std::size_t capacity)
    : series_(timeseries_text(capacity)), patches_(patches_text(capacity * kPatchRowsPerSample)) {
  // Texts and samples are allocated here, on the caller's thread, inside its heap: the
  // side thread allocates nothing (its own arena would be fresh 4 kB pages).
  samples_.reserve(capacity);
  first_ = samples_.data();
  thread_.emplace([this] { format(); });
}

StreamedHistories::~StreamedHistories() {
  try {
    stop();
  } catch (...) {  // the side thread's failure (out of memory): finish was not reached
  }
}

void StreamedHistories::add(const Observation& o) {
  if (overflowed_ || samples_.size() == samples_.capacity()) {
    overflowed_ = true;
    return;
  }
  samples_.push_back(o);
  if (samples_.size() % kBatch != 0) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    published_ = samples_.size();
  }
  more_.notify_one();
}

void StreamedHistories::format() {
  std::size_t done = 0;
  for (;;) {
    std::size_t ready = 0;
    bool finished = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      more_.wait(lock, [&] { return published_ > done || finished_; });
      ready = published_;
      finished = finished_;
    }
    for (; done < ready; ++done) {
      add_timeseries_row(first_[done], series_);
      add_patches_rows(first_[done], patches_);
    }
    if (finished) return;
  }
}

void StreamedHistories::stop() {
  if (!thread_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    published_ = samples_.size();
    finished_ = true;
  }
  more_.notify_one();
  thread_->join();
  thread_.reset();
}

HistoriesCsv StreamedHistories::finish(const SimulationResult& r) {
  stop();
  if (overflowed_ || samples_.size() != r.samples.size()) return {timeseries_csv(r), patches_csv(r)};
  return {series_.take(), patches_.take()};
}

}  // namespace truckopt
