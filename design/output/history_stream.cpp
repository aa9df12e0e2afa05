#include "output/history_stream.hpp"

#include <utility>

#include "output/history_rows.hpp"
#include "output/report.hpp"

namespace truckopt {

StreamedHistories::StreamedHistories(RunDirectory folder)
    : folder_(std::move(folder)), ring_(kRing), series_(timeseries_text(0)), patches_(patches_text(0)) {
  // Texts and ring are allocated here, on the caller's thread, in its heap: the side thread
  // allocates only if the samples it formats at once outgrow a text's room (a ring's worth
  // when it has fallen behind), in its own arena where the process has several (fresh 4 kB
  // pages; simulate keeps one, simulate_command.cpp).
  series_.reserve(2 * kSpill);
  patches_.reserve(2 * kSpill);
  thread_.emplace([this] { format(); });
}

StreamedHistories::~StreamedHistories() {
  if (!thread_) return;
  if (!finished_) end_run(false);  // finished_ is the run's thread's to set
  try {
    written();
  } catch (...) {  // the side thread's failure (out of memory, a full disk): write was not reached
  }
}

void StreamedHistories::add(const Observation& o) {
  if (added_ == room_until_) {  // the ring is full as last seen: publish and wait for room
    std::unique_lock<std::mutex> lock(mutex_);
    published_ = added_;
    more_.notify_one();
    room_.wait(lock, [&] { return formatted_ + kRing > added_ || broken_; });
    if (broken_) return;  // written() reports the side thread's failure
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
    series_file_.emplace(folder_.file("timeseries.csv"));
    patches_file_.emplace(folder_.file("patches.csv"));
    if (format_rows()) {
      spill(true);
      series_file_->commit();
      patches_file_->commit();
    }
    series_file_.reset();  // a file not put in place is discarded
    patches_file_.reset();
  } catch (...) {  // the run's thread must not wait for room any longer
    series_file_.reset();
    patches_file_.reset();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      broken_ = true;
    }
    room_.notify_one();
    throw;  // to written(), through SideThread::join
  }
}

bool StreamedHistories::format_rows() {
  std::size_t done = 0;
  for (;;) {
    std::size_t ready = 0;
    bool finished = false, keep = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      formatted_ = done;
      room_.notify_one();
      more_.wait(lock, [&] { return published_ > done || finished_; });
      ready = published_;
      finished = finished_;
      keep = keep_;
    }
    if (finished && !keep) return false;  // the files are dropped: their rest is not needed
    for (; done < ready; ++done) {
      add_timeseries_row(ring_[done % kRing], series_);
      add_patches_rows(ring_[done % kRing], patches_);
    }
    if (finished) return keep;
    spill(false);
  }
}

void StreamedHistories::spill(bool all) {
  for (auto [text, file] : {std::pair{&series_, &*series_file_}, std::pair{&patches_, &*patches_file_}}) {
    if (!all && text->text().size() < kSpill) continue;
    file->append(text->text());
    text->clear();
  }
}

void StreamedHistories::end_run(bool keep) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    published_ = added_;
    finished_ = true;
    keep_ = keep;
  }
  more_.notify_one();
}

void StreamedHistories::write(const SimulationResult& r) {
  if (added_ == r.samples.size()) return end_run(true);
  end_run(false);
  written();
  folder_.write("timeseries.csv", timeseries_csv(r));
  folder_.write("patches.csv", patches_csv(r));
}

void StreamedHistories::written() {
  if (!thread_) return;
  thread_->join();
  thread_.reset();
}

}  // namespace truckopt
