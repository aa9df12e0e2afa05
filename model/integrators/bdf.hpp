// A stiff integrator: SUNDIALS CVODE's variable-order BDF (orders 1-5) with a modified
// Newton iteration on an LU factorisation of I - gamma J (in the states its known rows
// leave, newton_system.hpp), J by difference quotients and both reused over many steps,
// plus CVODE's root finding for events. Like the explicit integrators it knows nothing of
// the physics: it sees a right-hand side over n doubles, n root functions, stop times at
// which the caller restarts it, and which states' derivatives are other states.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "integrators.hpp"

namespace truckopt {

struct BdfOptions {
  double relative_tolerance = 1e-4;
  std::vector<double> absolute_tolerance;  // per state (SI units); size n
  double initial_step = 0.0;               // s, after every (re)start; 0: CVODE's estimate
  double max_step = 0.01;                  // s
  int max_order = 5;
  // CVODE's Newton settings, from measurements on the baseline curve entry (bench/README):
  // with CVODE's defaults (3, 0.3, 51) a run needed 20 % more right-hand sides, most of
  // them for Jacobians re-formed after Newton failures in flange contact.
  int max_newton_iterations = 5;        // per step before the step counts as failed
  double gamma_change_for_setup = 0.6;  // relative change of h*beta that re-factorises
  int steps_per_jacobian = 200;         // at most, between Jacobians
  // (q, v): state q's derivative is exactly state v's value (a position and its rate).
  // Their rows of the Jacobian are then known, and the Newton system is solved in the
  // other states (newton_system.hpp).
  std::vector<std::pair<int, int>> kinematic_pairs;
};

class Bdf {
 public:
  // f(t, x, dxdt, user): false if x lies outside the model's domain (CVODE then retries
  // with a shorter step). g(t, x, out, user): the root functions, out[0..roots-1]; false
  // ends the integration (failed).
  using Rhs = bool (*)(double t, const double* x, double* dxdt, void* user);
  using Roots = bool (*)(double t, const double* x, double* out, void* user);

  Bdf(int n, BdfOptions options);
  ~Bdf();
  Bdf(const Bdf&) = delete;
  Bdf& operator=(const Bdf&) = delete;

  void set_rhs(Rhs f, void* user) { rhs_ = f, user_ = user; }
  void set_roots(int count, Roots g) { root_count_ = count, roots_ = g; }

  // Starts (or, after a discontinuity, restarts at order 1 with a fresh Jacobian) from
  // (t, x).
  bool start(double t, const double* x);

  enum class Outcome { step, root, stop, failed };
  // One internal step, never past t_stop: `step` (an ordinary step), `stop` (reached
  // t_stop exactly), `root` (a root function changed sign; t() is the root, x() the state
  // there, roots_found() says which), or `failed` (message() says why).
  Outcome step(double t_stop);

  // State at t_old() <= t <= t() from the interpolating polynomial.
  void dense(double t, double* x) const;
  double t() const { return t_; }
  double t_old() const { return t_old_; }
  const double* x() const;
  const std::vector<int>& roots_found() const { return roots_found_; }
  const char* message() const { return message_.c_str(); }

  // Counts since construction, over all restarts; rhs evaluations include the Jacobian's.
  void add_stats(IntegratorStats& stats) const;

 private:
  struct Sundials;  // CVODE's objects, kept out of this header
  struct Counters {
    long rhs = 0, steps = 0, rejected = 0, jacobians = 0, event_evaluations = 0;
    Counters operator+(const Counters& o) const {
      return {rhs + o.rhs, steps + o.steps, rejected + o.rejected, jacobians + o.jacobians,
              event_evaluations + o.event_evaluations};
    }
  };
  Counters current() const;  // CVODE's counters since the last (re)start

  int n_;
  BdfOptions opt_;
  std::unique_ptr<Sundials> s_;
  Rhs rhs_ = nullptr;
  Roots roots_ = nullptr;
  void* user_ = nullptr;
  int root_count_ = 0;
  double t_ = 0.0, t_old_ = 0.0;
  std::vector<int> roots_found_;
  std::string message_;
  Counters done_;  // over the restarts before the current one
  long jacobian_rhs_ = 0;  // rhs calls of our Jacobians since the last restart
  long jacobians_ = 0;     // our Jacobians since the last restart
  double smallest_ = 0.0, largest_ = 0.0;

  friend struct BdfCallbacks;
};

}  // namespace truckopt
