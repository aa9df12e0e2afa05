// Time integrators for first-order systems dx/dt = f(t, x), kept apart from the physics
// (the Drake pattern): they know nothing of wheelsets, only of a right-hand side
//
//   bool rhs(double t, const State& x, State& dxdt);
//
// that returns false when x lies outside the domain where f is defined (a wheel off its
// contact table, a wheel lifting). An adaptive integrator then retries with a shorter
// step; a fixed-step one stops.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace truckopt {

struct IntegratorStats {
  long rhs_evaluations = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
  long restarts = 0;   // at events (stiff integrator)
  long jacobians = 0;  // Jacobians formed (stiff integrator), their rhs calls counted above
  long event_evaluations = 0;  // of the event functions (stiff integrator)
  double smallest_step = std::numeric_limits<double>::infinity();
  double largest_step = 0.0;
  void record_step(double h) {
    ++accepted_steps;
    smallest_step = std::min(smallest_step, h);
    largest_step = std::max(largest_step, h);
  }
};

enum class StepResult { ok, rhs_failed, step_too_small };

// The classical fourth-order Runge-Kutta step, exactly as MAIN PROGRAM FREIGHT runs it:
// k1 at t, k2 and k3 at t + h/2, k4 at t + h, x += h (k1 + 2 k2 + 2 k3 + k4) / 6.
// `k1` is f(t, x) on entry (the caller already has it); on return x is the new state.
template <class State, class Rhs>
StepResult rk4_step(Rhs& rhs, double t, State& x, const State& k1, double h,
                    IntegratorStats& stats) {
  State k2, k3, k4, xs;
  xs = x + 0.5 * h * k1;
  ++stats.rhs_evaluations;
  if (!rhs(t + 0.5 * h, xs, k2)) return StepResult::rhs_failed;
  xs = x + 0.5 * h * k2;
  ++stats.rhs_evaluations;
  if (!rhs(t + 0.5 * h, xs, k3)) return StepResult::rhs_failed;
  xs = x + h * k3;
  ++stats.rhs_evaluations;
  if (!rhs(t + h, xs, k4)) return StepResult::rhs_failed;
  x += (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
  stats.record_step(h);
  return StepResult::ok;
}

// Cubic Hermite interpolation between two points where state and slope are known; used
// to sample fixed-step solutions on an output grid.
template <class State>
State hermite_interpolate(const State& x0, const State& f0, const State& x1, const State& f1,
                          double h, double theta) {
  const double t2 = theta * theta, t3 = t2 * theta;
  return (2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + theta) * h * f0 + (-2 * t3 + 3 * t2) * x1 +
         (t3 - t2) * h * f1;
}

struct AdaptiveOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;  // applied to every state (SI units)
  double initial_step = 1e-4;        // s
  double min_step = 1e-7;            // s; below it the run fails rather than crawls
  double max_step = 0.01;            // s
  bool IsValid(std::string* why) const;
};

inline bool AdaptiveOptions::IsValid(std::string* why) const {
  if (relative_tolerance > 0 && absolute_tolerance > 0 && min_step > 0 &&
      initial_step >= min_step && max_step >= initial_step)
    return true;
  if (why) *why = "adaptive integrator options must be positive with min <= initial <= max step";
  return false;
}

// Dormand-Prince 5(4) with FSAL, a PI step-size controller and Hairer's fourth-order
// continuous extension (dense output), after DOPRI5 of Hairer, Norsett and Wanner,
// "Solving Ordinary Differential Equations I", 2nd ed., section II.5 and II.6.
template <class State>
class DormandPrince {
 public:
  explicit DormandPrince(AdaptiveOptions options) : opt_(options), h_(options.initial_step) {}

  // Starts at (t, x); evaluates f there.
  template <class Rhs>
  bool start(Rhs& rhs, double t, const State& x, IntegratorStats& stats) {
    t_ = t;
    x_ = x;
    ++stats.rhs_evaluations;
    return rhs(t_, x_, k1_);
  }

  // Takes one accepted step (retrying rejected ones), never past t_limit.
  template <class Rhs>
  StepResult step(Rhs& rhs, double t_limit, IntegratorStats& stats) {
    // Butcher tableau of Dormand and Prince (1980).
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                     a64 = 49.0 / 176, a65 = -5103.0 / 18656;
    constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                     a75 = -2187.0 / 6784, a76 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    for (;;) {
      double h = std::min(h_, opt_.max_step);
      bool last = false;
      if (t_ + h >= t_limit) {
        h = t_limit - t_;
        last = true;
      }
      if (h < opt_.min_step && !last) return StepResult::step_too_small;
      State xs;
      bool ok = true;
      xs = x_ + h * a21 * k1_;
      ok = ok && eval(rhs, t_ + c2 * h, xs, k2_, stats);
      if (ok) {
        xs = x_ + h * (a31 * k1_ + a32 * k2_);
        ok = eval(rhs, t_ + c3 * h, xs, k3_, stats);
      }
      if (ok) {
        xs = x_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
        ok = eval(rhs, t_ + c4 * h, xs, k4_, stats);
      }
      if (ok) {
        xs = x_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
        ok = eval(rhs, t_ + c5 * h, xs, k5_, stats);
      }
      if (ok) {
        xs = x_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
        ok = eval(rhs, t_ + h, xs, k6_, stats);
      }
      if (ok) {
        x_new_ = x_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
        ok = eval(rhs, t_ + h, x_new_, k7_, stats);
      }
      if (!ok) {  // the trial left the model's domain: shorten the step
        ++stats.rejected_steps;
        h_ = 0.25 * h;
        if (h_ < opt_.min_step) return StepResult::rhs_failed;
        continue;
      }
      const State err =
          h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
      double sum = 0.0;
      for (int i = 0; i < err.size(); ++i) {
        const double sc = opt_.absolute_tolerance +
                          opt_.relative_tolerance * std::max(std::abs(x_[i]), std::abs(x_new_[i]));
        const double r = err[i] / sc;
        sum += r * r;
      }
      const double e = std::sqrt(sum / double(err.size()));
      if (!std::isfinite(e)) {
        ++stats.rejected_steps;
        h_ = 0.25 * h;
        if (h_ < opt_.min_step) return StepResult::rhs_failed;
        continue;
      }
      if (e <= 1.0) {
        // PI controller (Hairer's beta = 0.04), factor limited to [0.2, 10].
        const double fac = 0.9 * std::pow(std::max(e, 1e-10), -0.2 + 0.75 * 0.04) *
                           std::pow(err_prev_, 0.04);
        err_prev_ = std::max(e, 1e-4);
        prepare_dense(h);
        t_old_ = t_;
        t_ += h;
        x_ = x_new_;
        k1_ = k7_;
        h_ = h * std::clamp(fac, 0.2, 10.0);
        if (last) h_ = std::max(h_, h);  // a clipped step says nothing about the scale
        stats.record_step(h);
        return StepResult::ok;
      }
      ++stats.rejected_steps;
      h_ = h * std::max(0.2, 0.9 * std::pow(e, -0.2));
      if (h_ < opt_.min_step) return StepResult::step_too_small;
    }
  }

  // State at t_old() <= t <= t() from the last accepted step.
  State dense(double t) const {
    const double h = t_ - t_old_;
    const double theta = h > 0 ? (t - t_old_) / h : 1.0;
    const double theta1 = 1.0 - theta;
    return r1_ + theta * (r2_ + theta1 * (r3_ + theta * (r4_ + theta1 * r5_)));
  }

  double t() const { return t_; }
  double t_old() const { return t_old_; }
  const State& x() const { return x_; }
  const State& slope() const { return k1_; }

 private:
  template <class Rhs>
  static bool eval(Rhs& rhs, double t, const State& x, State& k, IntegratorStats& stats) {
    ++stats.rhs_evaluations;
    return rhs(t, x, k) && k.allFinite();
  }
  void prepare_dense(double h) {
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    r1_ = x_;
    r2_ = x_new_ - x_;
    r3_ = h * k1_ - r2_;
    r4_ = r2_ - h * k7_ - r3_;
    r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
  }

  AdaptiveOptions opt_;
  double h_;
  double t_ = 0.0, t_old_ = 0.0;
  double err_prev_ = 1e-4;
  State x_, x_new_, k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  State r1_, r2_, r3_, r4_, r5_;
};

}  // namespace truckopt
