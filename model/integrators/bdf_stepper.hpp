// The stiff integrator (Bdf, over CVODE) as a Stepper: it steps to a list of stop times
// (where the right-hand side is known to change piece) and restarts at the roots of the
// event functions `bool events(double t, const State& x, double* out)` (where the
// solution's derivatives jump), so that no BDF history spans a discontinuity. Rhs and
// events are held by reference; State is a fixed-size Eigen vector of n doubles.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "bdf.hpp"
#include "stepper.hpp"

namespace truckopt {

template <class State, class Rhs, class Events>
class BdfStepper final : public Stepper<State> {
 public:
  using Outcome = typename Stepper<State>::Outcome;
  // event_count 0: no events. `stops` sorted; the last is the end of the run.
  BdfStepper(const BdfOptions& options, Rhs& rhs, Events& events, int event_count,
             std::vector<double> stops)
      : bdf_(static_cast<int>(State::RowsAtCompileTime), options), rhs_(rhs), events_(events),
        stops_(std::move(stops)) {
    bdf_.set_rhs(&BdfStepper::rhs_callback, this);
    if (event_count > 0) bdf_.set_roots(event_count, &BdfStepper::events_callback);
  }

  Outcome start(double t, const State& x, IntegratorStats& /*stats*/) override {
    return bdf_.start(t, x.data()) ? Outcome::ok : Outcome::failed;
  }
  Outcome step(double t_end, IntegratorStats& stats) override {
    // A root ends a step at a jump of the solution's derivatives (or of its Jacobian): the
    // history and Jacobian are discarded there, before the next step.
    if (restart_) {
      restart_ = false;
      ++stats.restarts;
      if (!bdf_.start(bdf_.t(), bdf_.x())) {
        restart_failed_ = true;
        return Outcome::failed;
      }
    }
    while (stop_ + 1 < stops_.size() && stops_[stop_] <= bdf_.t()) ++stop_;
    const double t_stop = std::min(stops_[stop_], t_end);
    const Bdf::Outcome s = bdf_.step(t_stop);
    if (s == Bdf::Outcome::failed) return Outcome::failed;
    restart_ = s == Bdf::Outcome::root;
    return Outcome::ok;
  }
  State dense(double t) const override {
    State x;
    bdf_.dense(t, x.data());
    return x;
  }
  double t() const override { return bdf_.t(); }
  double t_old() const override { return bdf_.t_old(); }
  State x() const override { return Eigen::Map<const State>(bdf_.x()); }
  const char* message() const override { return restart_failed_ ? "" : bdf_.message(); }
  void finish(IntegratorStats& stats) const override { bdf_.add_stats(stats); }

 private:
  static bool rhs_callback(double t, const double* x, double* dx, void* user) {
    auto& s = *static_cast<BdfStepper*>(user);
    State xs = Eigen::Map<const State>(x), dxs;
    if (!s.rhs_(t, xs, dxs)) return false;
    Eigen::Map<State> out(dx);
    out = dxs;
    return true;
  }
  static bool events_callback(double t, const double* x, double* out, void* user) {
    auto& s = *static_cast<BdfStepper*>(user);
    return s.events_(t, Eigen::Map<const State>(x), out);
  }

  Bdf bdf_;
  Rhs& rhs_;
  Events& events_;
  std::vector<double> stops_;
  std::size_t stop_ = 0;
  bool restart_ = false, restart_failed_ = false;
};

}  // namespace truckopt
