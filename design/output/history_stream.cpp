#include "output/history_stream.hpp"

#include "output/history_rows.hpp"
#include "output/report.hpp"

namespace truckopt {

StreamedHistories::StreamedHistories(std::size_t samples)
    : ring_(kRing),
      series_(timeseries_text(samples)),
      patches_(patches_text(samples * kPatchRowsPerSample / 2)) {
  // Texts and ring are allocated here, on the caller's thread, in its heap: the side thread
  // allocates only if a text outgrows its room (its own arena would be fresh 4 kB pages).
  // One and a half patches a wheel are given room (the elastic baseline has 1.2): a text
  // that outgrows it is copied once.
  thread_.emplace([this] { format(); });
}

StreamedHistories::~StreamedHistories() {
  try {
    stop();
  } catch (...) {  // the side thread's failure (out of memory): finish was not reached
  }
}

void StreamedHistories::add(const Observation& o) {
  if (added_ == room_until_) {  // the ring is full as last seen: publish and wait for room
    std::unique_lock<std::mutex> lock(mutex_);
    published_ = added_;
    more_.notify_one();
    room_.wait(lock, [&] { return formatted_ + kRing > added_ || broken_; });
    if (broken_) return;  // finish reports the side thread's failure
    room_until_ = formatted_ + kRing;
  }
  ring_[added_ % kRing] = o;
  if (++added_ % kBatch != 0) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    published_ = added_;
  }
  more_.notify_one();
}

void StreamedHistories::format() {
  try {
    format_rows();
    if (folder_) {
      folder_->write("timeseries.csv", series_.take());
      folder_->write("patches.csv", patches_.take());
    }
  } catch (...) {  // out of memory: the run's thread must not wait for room any longer
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      broken_ = true;
    }
    room_.notify_one();
    throw;  // to finish, through SideThread::join
  }
}

void StreamedHistories::format_rows() {
  std::size_t done = 0;
  for (;;) {
    std::size_t ready = 0;
    bool finished = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      formatted_ = done;
      room_.notify_one();
      more_.wait(lock, [&] { return published_ > done || finished_; });
      ready = published_;
      finished = finished_;
    }
    for (; done < ready; ++done) {
      add_timeseries_row(ring_[done % kRing], series_);
      add_patches_rows(ring_[done % kRing], patches_);
    }
    if (finished) return;
  }
}

void StreamedHistories::end_run(std::optional<RunDirectory> dir) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    published_ = added_;
    finished_ = true;
    folder_ = std::move(dir);
  }
  more_.notify_one();
}

void StreamedHistories::stop() {
  if (!thread_) return;
  if (!finished_) end_run(std::nullopt);  // finished_ is the run's thread's to set
  written();
}

void StreamedHistories::written() {
  if (!thread_) return;
  thread_->join();
  thread_.reset();
  folder_.reset();  // and with it the copy's hold on the folder's lock
}

HistoriesCsv StreamedHistories::finish(const SimulationResult& r) {
  stop();
  if (added_ != r.samples.size()) return {timeseries_csv(r), patches_csv(r)};
  return {series_.take(), patches_.take()};
}

void StreamedHistories::write_to(const RunDirectory& dir, const SimulationResult& r) {
  if (thread_ && added_ == r.samples.size()) return end_run(dir);
  const HistoriesCsv texts = finish(r);
  dir.write("timeseries.csv", texts.timeseries);
  dir.write("patches.csv", texts.patches);
}

}  // namespace truckopt
