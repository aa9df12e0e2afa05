#include "analysis/simulation.hpp"

#include <chrono>
#include <cmath>

#include "integrators/bdf.hpp"

namespace truckopt {

const char* to_string(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::adaptive: return "adaptive";
    case IntegratorKind::bdf: return "bdf";
    case IntegratorKind::rk4: return "rk4";
    case IntegratorKind::rk4_thesis: return "rk4-thesis";
  }
  return "unknown";
}

bool parse_integrator(const std::string& name, IntegratorKind& out) {
  for (IntegratorKind k : {IntegratorKind::adaptive, IntegratorKind::bdf, IntegratorKind::rk4,
                           IntegratorKind::rk4_thesis})
    if (name == to_string(k)) {
      out = k;
      return true;
    }
  return false;
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::wheel_lift: return "wheel lift";
    case RunStatus::left_contact_table: return "left the contact table";
    case RunStatus::not_finite: return "non-finite state";
    case RunStatus::integrator_failure: return "integrator failure";
  }
  return "unknown";
}

bool needs_fixed_step(IntegratorKind k, const VehicleParams& p) {
  return (k == IntegratorKind::adaptive || k == IntegratorKind::bdf) && p.rail_lateral_stiffness > 0.0 &&
         p.rail_lateral_damping == 0.0;
}

bool StiffOptions::IsValid(std::string* why) const {
  if (relative_tolerance > 0 && displacement_tolerance > 0 && rate_tolerance > 0 && max_step > 0 &&
      max_order >= 1 && max_order <= 5)
    return true;
  if (why) *why = "stiff integrator tolerances and maximum step must be positive, its order 1 to 5";
  return false;
}

bool SimulationOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(duration > 0.0)) return fail("duration must be positive");
  if (!(output_interval > 0.0)) return fail("output interval must be positive");
  if (!(rk4_step > 0.0 && thesis_off_flange_step > 0.0 && thesis_on_flange_step > 0.0))
    return fail("RK4 steps must be positive");
  return adaptive.IsValid(why) && stiff.IsValid(why);
}

namespace {

RunStatus from_model(ModelStatus s) {
  switch (s) {
    case ModelStatus::ok: return RunStatus::ok;
    case ModelStatus::wheel_lift: return RunStatus::wheel_lift;
    case ModelStatus::left_contact_table: return RunStatus::left_contact_table;
    case ModelStatus::not_finite: return RunStatus::not_finite;
  }
  return RunStatus::integrator_failure;
}

std::string describe(RunStatus s, const Workspace& ws, double t) {
  std::string m = std::string(to_string(s)) + " at t = " + std::to_string(t) + " s";
  if (ws.failed_wheelset >= 0) m += " (wheelset " + std::to_string(ws.failed_wheelset + 1) + ")";
  return m;
}

// Samples the output grid points in (t0, t1] with `state_at`, stopping on failure.
template <class StateAt>
bool sample(const FreightCar& car, long& next, double dt, double t0, double t1, StateAt state_at,
            Workspace& ws, SimulationResult& r) {
  for (;; ++next) {
    const double t = next * dt;
    if (t > t1 + 1e-12 * std::max(1.0, t1)) return true;
    if (t <= t0) continue;
    Observation o;
    if (!observe(car, t, state_at(std::min(t, t1)), ws, o)) return false;
    r.samples.push_back(o);
  }
}

// The stiff integrator's view of the car.
struct StiffSystem {
  const FreightCar* car;
  Workspace* ws;
  Workspace* ws_events;  // the friction events evaluate the derivatives on their own
  static bool rhs(double t, const double* x, double* dx, void* user) {
    auto& s = *static_cast<StiffSystem*>(user);
    State xs = Eigen::Map<const State>(x), dxs;
    if (!s.car->derivatives(t, xs, dxs, *s.ws)) return false;
    Eigen::Map<State> out(dx);
    out = dxs;
    return true;
  }
  static bool events(double t, const double* x, double* out, void* user) {
    auto& s = *static_cast<StiffSystem*>(user);
    return s.car->event_margins(t, Eigen::Map<const State>(x), *s.ws_events, out);
  }
};

BdfOptions bdf_options(const StiffOptions& o) {
  using namespace layout;
  BdfOptions b;
  b.relative_tolerance = o.relative_tolerance;
  b.max_step = o.max_step;
  b.max_order = o.max_order;
  b.absolute_tolerance.assign(kStateCount, o.displacement_tolerance);
  auto rates = [&](int base, std::initializer_list<int> offsets) {
    for (int k : offsets) b.absolute_tolerance[static_cast<std::size_t>(base + k)] = o.rate_tolerance;
  };
  for (int base : kWheelsetBase) rates(base, {kWsLateralRate, kWsYawRate, kWsSpinRate});
  for (int base : kTruckBase) rates(base, {kTrLateralRate, kTrYawRate, kTrWarpRate});
  rates(kCarbodyBase, {kCbLateralRate, kCbRollRate, kCbYawRate});
  return b;
}

}  // namespace

SimulationResult simulate(const FreightCar& car, const State& initial,
                          const SimulationOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult r;
  std::string why;
  if (!opt.IsValid(&why)) {
    r.status = RunStatus::integrator_failure;
    r.message = why;
    return r;
  }
  const VehicleParams& vp = car.params();
  if (needs_fixed_step(opt.integrator, vp)) {
    // Quasi-static rails make the rail deflection an algebraic function of the state that
    // jumps where the contact jumps (tread to throat); error control cannot step across
    // it. The thesis integrated this variant with fixed-step RK4.
    r.status = RunStatus::integrator_failure;
    r.message = "quasi-static rails (zero rail damping) need the rk4 or rk4-thesis integrator";
    return r;
  }
  Workspace ws_step, ws_obs;
  ws_obs.warm_start_contact = true;  // samples a few ms apart: fewer contact passes
  auto rhs = [&](double t, const State& x, State& dx) { return car.derivatives(t, x, dx, ws_step); };
  auto fail = [&](RunStatus s, const Workspace& ws, double t) {
    r.status = s;
    r.message = describe(s, ws, t);
  };
  const long n_samples_hint = static_cast<long>(opt.duration / opt.output_interval) + 2;
  r.samples.reserve(static_cast<std::size_t>(n_samples_hint));
  Observation o0;
  if (!observe(car, 0.0, initial, ws_obs, o0)) {
    fail(from_model(ws_obs.status), ws_obs, 0.0);
    return r;
  }
  r.samples.push_back(o0);
  long next = 1;
  const double T = opt.duration, dt_out = opt.output_interval;
  State x = initial;
  double t = 0.0;

  if (opt.integrator == IntegratorKind::adaptive) {
    DormandPrince<State> dp(opt.adaptive);
    if (!dp.start(rhs, 0.0, initial, r.stats)) {
      fail(from_model(ws_step.status), ws_step, 0.0);
      return r;
    }
    while (dp.t() < T) {
      const StepResult s = dp.step(rhs, T, r.stats);
      if (s != StepResult::ok) {
        fail(s == StepResult::rhs_failed ? from_model(ws_step.status) : RunStatus::integrator_failure,
             ws_step, dp.t());
        if (s == StepResult::step_too_small) r.message += ": step size below minimum";
        break;
      }
      if (!sample(car, next, dt_out, dp.t_old(), dp.t(),
                  [&](double tt) { return dp.dense(tt); }, ws_obs, r)) {
        fail(from_model(ws_obs.status), ws_obs, next * dt_out);
        break;
      }
    }
    t = dp.t();
    x = dp.x();
  } else if (opt.integrator == IntegratorKind::bdf) {
    Workspace ws_events;
    StiffSystem system{&car, &ws_step, &ws_events};
    Bdf bdf(kStateCount, bdf_options(opt.stiff));
    bdf.set_rhs(&StiffSystem::rhs, &system);
    if (opt.stiff.events) bdf.set_roots(car.event_count(), &StiffSystem::events);
    std::vector<double> stops;
    if (opt.stiff.events) stops = car.track_section_times(T);
    stops.push_back(T);
    if (!bdf.start(0.0, initial.data())) {
      fail(RunStatus::integrator_failure, ws_step, 0.0);
      return r;
    }
    std::size_t stop = 0;
    while (bdf.t() < T) {
      while (stops[stop] <= bdf.t()) ++stop;
      const Bdf::Outcome s = bdf.step(stops[stop]);
      if (s == Bdf::Outcome::failed) {
        // CVODE gives up after repeated right-hand-side failures: say what the model saw.
        fail(ws_step.status != ModelStatus::ok ? from_model(ws_step.status)
                                               : RunStatus::integrator_failure,
             ws_step, bdf.t());
        if (r.status == RunStatus::integrator_failure) r.message += std::string(": ") + bdf.message();
        break;
      }
      if (!sample(car, next, dt_out, bdf.t_old(), bdf.t(),
                  [&](double tt) {
                    State xs;
                    bdf.dense(tt, xs.data());
                    return xs;
                  },
                  ws_obs, r)) {
        fail(from_model(ws_obs.status), ws_obs, next * dt_out);
        break;
      }
      // A flange contact beginning or ending moves the contact point across the table's
      // jump, and a friction element sticking or slipping changes its slope from
      // breakout/band to zero: the solution's derivatives jump (or its Jacobian does), so
      // the BDF history and Jacobian are discarded. At a track
      // section boundary only the superelevation's second derivative jumps (a step of
      // about 0.02 m/s^2 in the bodies' lateral forcing on the baseline): the step ends
      // exactly there and the history is kept, error control lowering the order if it
      // must (restarting there too cost 40 % more steps and no accuracy, model/README.md).
      if (s == Bdf::Outcome::root && bdf.t() < T) {
        ++r.stats.restarts;
        if (!bdf.start(bdf.t(), bdf.x())) {
          fail(RunStatus::integrator_failure, ws_step, bdf.t());
          break;
        }
      }
    }
    t = bdf.t();
    x = Eigen::Map<const State>(bdf.x());
    bdf.add_stats(r.stats);
  } else {
    State f;
    ++r.stats.rhs_evaluations;
    if (!rhs(0.0, x, f)) {
      fail(from_model(ws_step.status), ws_step, 0.0);
      return r;
    }
    long step_index = 0;
    while (t < T * (1.0 - 1e-12)) {
      double h = opt.rk4_step;
      if (opt.integrator == IntegratorKind::rk4_thesis)
        h = car.any_wheel_on_flange(x) ? opt.thesis_on_flange_step : opt.thesis_off_flange_step;
      h = std::min(h, T - t);
      const State x0 = x, f0 = f;
      const double t0 = t;
      if (rk4_step(rhs, t0, x, f0, h, r.stats) != StepResult::ok) {
        fail(from_model(ws_step.status), ws_step, t0);
        break;
      }
      ++step_index;
      // Accumulate time as t0 + h, but snap to the exact grid for the plain fixed step.
      t = (opt.integrator == IntegratorKind::rk4) ? std::min(T, step_index * opt.rk4_step) : t0 + h;
      ++r.stats.rhs_evaluations;
      if (!rhs(t, x, f)) {
        fail(from_model(ws_step.status), ws_step, t);
        break;
      }
      const double hh = t - t0;
      if (!sample(car, next, dt_out, t0, t,
                  [&](double tt) { return hermite_interpolate(x0, f0, x, f, hh, (tt - t0) / hh); },
                  ws_obs, r)) {
        fail(from_model(ws_obs.status), ws_obs, next * dt_out);
        break;
      }
    }
  }
  r.sim_time = r.status == RunStatus::ok ? T : t;
  r.final_state = x;
  r.normal_force_nonconverged = ws_step.normal_force_nonconverged + ws_obs.normal_force_nonconverged;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace truckopt
