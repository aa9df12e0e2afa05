// What a long run says while it runs: evaluations done, their rate and the time left. On a
// terminal one status line rewritten in place (at most ten times a second), with a line of
// its own for each failed design and its reason; into a file or pipe, one plain line per
// evaluation, so a log reads the same afterwards. Thread-safe: batches report from their
// workers.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>
#include <vector>

namespace truckopt {

// "45 s", "3 min 20 s", "2 h 05 min".
std::string format_duration(double seconds);
// " (about 3 min 20 s left)" from `done` of `total` in `elapsed` seconds, "" when unknown.
std::string time_left(std::size_t done, std::size_t total, double elapsed);
// The first failed scenario of an evaluation and its reason ("scenario 'sharp': left the
// contact table at 2.31 s"), "" when every run succeeded.
struct Outcome;
std::string failure_reason(const Outcome& outcome, const std::vector<std::string>& scenario_names);

class EvaluationProgress {
 public:
  // `total`: evaluations expected at most (0: not known); `terminal`: whether `out` is one.
  EvaluationProgress(std::size_t total, std::ostream& out, bool terminal);
  // One finished evaluation of objective `f`; `failure` its reason when it failed (its f
  // is then the failure value, left out of the best and the plots).
  void evaluation(double f, const std::string& failure);
  // Ends a terminal's status line.
  void finish();
  // evaluation,objective,best,elapsed_s,status: the best among designs that did not fail.
  std::string history_csv() const;
  double best() const;

 private:
  void draw_status(double elapsed);
  std::size_t total_;
  std::ostream& out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  mutable std::mutex mutex_;
  std::size_t n_ = 0, failed_ = 0;
  double best_ = 1e300;
  std::string history_;
};

}  // namespace truckopt
