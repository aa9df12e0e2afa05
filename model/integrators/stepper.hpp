// One interface over the integrators, so that a simulation is one loop whichever steps it:
//
//   start(t0, x0); while (!reached(T)) { step(T); sample (t_old(), t()] with dense(); }
//
// A stepper knows only a right-hand side `bool rhs(double t, const State& x, State& dxdt)`
// (integrators.hpp), held by reference: the caller keeps it alive. The fixed-step RK4 and
// Dormand-Prince steppers are here; the stiff one, over CVODE, is in bdf_stepper.hpp.
#pragma once

#include <algorithm>

#include "integrators.hpp"

namespace truckopt {

template <class State>
class Stepper {
 public:
  enum class Outcome {
    ok,          // started, or one step taken
    rhs_failed,  // the right-hand side refused a state the step needed (its owner knows why)
    failed,      // the integrator gave up (message() says why, if it can); the
                 // right-hand side may have refused states on the way
  };
  virtual ~Stepper() = default;
  // Starts at (t, x); a stepper that needs f(t, x) evaluates it here.
  virtual Outcome start(double t, const State& x, IntegratorStats& stats) = 0;
  // One step from t(), never past t_end. On rhs_failed or failed, t() and x() are where
  // the stepper stopped.
  virtual Outcome step(double t_end, IntegratorStats& stats) = 0;
  // Whether t() has reached t_end (a fixed step allows for the round-off of its time sum).
  virtual bool reached(double t_end) const { return !(t() < t_end); }
  // State at t_old() <= t <= t() from the last step.
  virtual State dense(double t) const = 0;
  virtual double t() const = 0;
  virtual double t_old() const = 0;
  virtual State x() const = 0;
  virtual const char* message() const { return ""; }
  // Adds counts kept by the integrator itself to `stats` (once, at the end).
  virtual void finish(IntegratorStats& /*stats*/) const {}
};

// Classical RK4 (rk4_step) with a step size chosen per step by `step_size(x)`, cut to end
// exactly at t_end; dense output by cubic Hermite interpolation. With grid_step > 0 the
// time after step n is n grid_step (the plain fixed step, free of the time sum's
// round-off); otherwise t_old + h.
template <class State, class Rhs, class StepSize>
class Rk4Stepper final : public Stepper<State> {
 public:
  using Outcome = typename Stepper<State>::Outcome;
  Rk4Stepper(Rhs& rhs, StepSize step_size, double grid_step)
      : rhs_(rhs), step_size_(step_size), grid_step_(grid_step) {}

  Outcome start(double t, const State& x, IntegratorStats& stats) override {
    t_ = t_old_ = t;
    x_ = x;
    ++stats.rhs_evaluations;
    return rhs_(t_, x_, f_) ? Outcome::ok : Outcome::rhs_failed;
  }
  Outcome step(double t_end, IntegratorStats& stats) override {
    const double h = std::min(step_size_(x_), t_end - t_);
    x_old_ = x_;
    f_old_ = f_;
    const double t0 = t_;
    if (rk4_step(rhs_, t0, x_, f_old_, h, stats) != StepResult::ok) return Outcome::rhs_failed;
    ++step_index_;
    t_old_ = t0;
    t_ = grid_step_ > 0.0 ? std::min(t_end, step_index_ * grid_step_) : t0 + h;
    ++stats.rhs_evaluations;
    if (!rhs_(t_, x_, f_)) return Outcome::rhs_failed;
    return Outcome::ok;
  }
  bool reached(double t_end) const override { return !(t_ < t_end * (1.0 - 1e-12)); }
  State dense(double t) const override {
    const double h = t_ - t_old_;
    return hermite_interpolate(x_old_, f_old_, x_, f_, h, (t - t_old_) / h);
  }
  double t() const override { return t_; }
  double t_old() const override { return t_old_; }
  State x() const override { return x_; }

 private:
  Rhs& rhs_;
  StepSize step_size_;
  double grid_step_;
  long step_index_ = 0;
  double t_ = 0.0, t_old_ = 0.0;
  State x_, f_, x_old_, f_old_;
};

// Dormand-Prince 5(4) with its own dense output (DormandPrince).
template <class State, class Rhs>
class DormandPrinceStepper final : public Stepper<State> {
 public:
  using Outcome = typename Stepper<State>::Outcome;
  DormandPrinceStepper(Rhs& rhs, const AdaptiveOptions& options) : rhs_(rhs), dp_(options) {}

  Outcome start(double t, const State& x, IntegratorStats& stats) override {
    return dp_.start(rhs_, t, x, stats) ? Outcome::ok : Outcome::rhs_failed;
  }
  Outcome step(double t_end, IntegratorStats& stats) override {
    switch (dp_.step(rhs_, t_end, stats)) {
      case StepResult::ok: return Outcome::ok;
      case StepResult::rhs_failed: return Outcome::rhs_failed;
      case StepResult::step_too_small: break;
    }
    return Outcome::failed;
  }
  State dense(double t) const override { return dp_.dense(t); }
  double t() const override { return dp_.t(); }
  double t_old() const override { return dp_.t_old(); }
  State x() const override { return dp_.x(); }
  const char* message() const override { return "step size below minimum"; }

 private:
  Rhs& rhs_;
  DormandPrince<State> dp_;
};

}  // namespace truckopt
