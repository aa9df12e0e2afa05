#include "cli/progress.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "outcome.hpp"

namespace truckopt {

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min", s / 3600, (s % 3600) / 60);
}

std::string time_left(std::size_t done, std::size_t total, double elapsed) {
  if (total == 0 || done == 0 || done >= total || !(elapsed > 0)) return "";
  const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
  return left < 1 ? "" : " (about " + format_duration(left) + " left)";
}

std::string failure_reason(const Outcome& outcome, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < outcome.scenarios.size(); ++i)
    if (outcome.scenarios[i].status != RunStatus::ok)
      return "scenario '" + (i < names.size() ? names[i] : std::to_string(i + 1)) + "': " +
             (outcome.scenarios[i].message.empty() ? std::string(to_string(outcome.scenarios[i].status))
                                                   : outcome.scenarios[i].message);
  return "";
}

EvaluationProgress::EvaluationProgress(std::size_t total, std::ostream& out, bool terminal)
    : total_(total), out_(out), terminal_(terminal), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void EvaluationProgress::evaluation(double f, const std::string& failure) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++n_;
  const auto now = std::chrono::steady_clock::now();
  const double t = std::chrono::duration<double>(now - start_).count();
  if (failure.empty()) best_ = std::min(best_, f);
  else ++failed_;
  history_ += fmt::format("{},{:.10g},{},{:.3f},{}\n", n_, f, best_ < 1e300 ? fmt::format("{:.10g}", best_) : "",
                          t, failure.empty() ? "ok" : "failed");
  const std::string of = total_ ? fmt::format("/{}", total_) : "";
  if (terminal_) {
    if (!failure.empty())
      out_ << "\r\033[K" << fmt::format("truckopt: evaluation {}{} failed ({}), scored {:.6g}\n", n_, of, failure, f);
    if (!failure.empty() || now - last_draw_ > std::chrono::milliseconds(100) || n_ == total_) {
      last_draw_ = now;
      draw_status(t);
    }
  } else {
    const std::string best = best_ < 1e300 ? fmt::format("best {:.6g}", best_) : "no design without a failure yet";
    const std::string value = failure.empty() ? fmt::format("{:.6g}", f)
                                              : fmt::format("failed ({}), scored {:.6g}", failure, f);
    out_ << fmt::format("truckopt: evaluation {}{}: {} ({}), {:.1f} s{}\n", n_, of, value, best, t,
                        time_left(n_, total_, t));
  }
  out_.flush();
}

void EvaluationProgress::draw_status(double t) {
  const std::string of = total_ ? fmt::format(" of at most {}", total_) : "";
  out_ << "\r\033[K"
       << fmt::format("truckopt: {} evaluations{}, {:.2g}/s, {}{}{}", n_, of, n_ / std::max(t, 1e-9),
                      best_ < 1e300 ? fmt::format("best {:.6g}", best_) : "no design without a failure yet",
                      failed_ ? fmt::format(", {} failed", failed_) : "", time_left(n_, total_, t));
}

void EvaluationProgress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && n_ > 0) out_ << "\n";
  out_.flush();
}

std::string EvaluationProgress::history_csv() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return "evaluation,objective,best,elapsed_s,status\n" + history_;
}

double EvaluationProgress::best() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return best_;
}

}  // namespace truckopt
