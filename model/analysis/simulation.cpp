#include "analysis/simulation.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "integrators/bdf_stepper.hpp"
#include "integrators/stepper.hpp"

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
    case RunStatus::flange_climb: return "flange climb";
    case RunStatus::off_profile: return "left the profile data";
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
    case ModelStatus::flange_climb: return RunStatus::flange_climb;
    case ModelStatus::off_profile: return RunStatus::off_profile;
  }
  return RunStatus::integrator_failure;
}

std::string describe(RunStatus s, const Workspace& ws, double t) {
  std::string m = std::string(to_string(s)) + " at t = " + std::to_string(t) + " s";
  if (ws.failed_wheelset >= 0) m += " (wheelset " + std::to_string(ws.failed_wheelset + 1) + ")";
  return m;
}

// An output sample joins the result, and is handed to the writer keeping pace with it.
void keep_sample(const Observation& o, SimulationResult& r, const ObservationSink& output_samples) {
  r.samples.push_back(o);
  if (output_samples) output_samples(o);
}

// Samples the output grid points in (t0, t1] with `state_at`, stopping on failure.
template <class StateAt>
bool sample(const FreightCar& car, long& next, double dt, double t0, double t1, StateAt state_at,
            Workspace& ws, SimulationResult& r, const ObservationSink& sink, const ObservationSink& output_samples) {
  for (;; ++next) {
    const double t = next * dt;
    if (t > t1 + 1e-12 * std::max(1.0, t1)) return true;
    if (t <= t0) continue;
    Observation o;
    if (!observe(car, t, state_at(std::min(t, t1)), ws, o)) return false;
    keep_sample(o, r, output_samples);
    if (sink) sink(o);
  }
}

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
  // Each position's derivative is its rate (equations_of_motion.cpp).
  auto pairs = [&](int base, std::initializer_list<std::pair<int, int>> offsets) {
    for (const auto& [q, v] : offsets) b.kinematic_pairs.emplace_back(base + q, base + v);
  };
  for (int base : kWheelsetBase) pairs(base, {{kWsLateral, kWsLateralRate}, {kWsYaw, kWsYawRate}});
  for (int base : kTruckBase)
    pairs(base, {{kTrLateral, kTrLateralRate}, {kTrYaw, kTrYawRate}, {kTrWarp, kTrWarpRate}});
  pairs(kCarbodyBase, {{kCbLateral, kCbLateralRate}, {kCbRoll, kCbRollRate}, {kCbYaw, kCbYawRate}});
  return b;
}

}  // namespace

SimulationResult simulate(const FreightCar& car, const State& initial,
                          const SimulationOptions& opt, const ObservationSink& sink,
                          const ObservationSink& output_samples) {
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
  Workspace ws_step = car.make_workspace(), ws_obs = car.make_workspace();
  Workspace ws_events = car.make_workspace();  // the friction events evaluate the derivatives on their own
  ws_obs.warm_start_contact = true;  // samples a few ms apart: fewer contact passes
  auto rhs = [&](double t, const State& x, State& dx) { return car.derivatives(t, x, dx, ws_step); };
  auto fail = [&](RunStatus s, const Workspace& ws, double t) {
    r.status = s;
    r.message = describe(s, ws, t);
  };
  if (opt.output_grid)  // the grid's points from t = 0, and the run's end between two of them
    r.samples.reserve(static_cast<std::size_t>(std::ceil(opt.duration / opt.output_interval)) + 2);
  Observation o0;
  if (!observe(car, 0.0, initial, ws_obs, o0)) {
    fail(from_model(ws_obs.status), ws_obs, 0.0);
    return r;
  }
  keep_sample(o0, r, output_samples);
  if (sink) sink(o0);
  long next = 1;
  const double T = opt.duration, dt_out = opt.output_interval;

  using Outcome = Stepper<State>::Outcome;
  auto events = [&](double t, const State& x, double* out) { return car.event_margins(t, x, ws_events, out); };
  auto fixed_step = [&](const State&) { return opt.rk4_step; };
  auto thesis_step = [&](const State& x) {
    return car.any_wheel_on_flange(x) ? opt.thesis_on_flange_step : opt.thesis_off_flange_step;
  };
  std::unique_ptr<Stepper<State>> stepper;
  switch (opt.integrator) {
    case IntegratorKind::adaptive:
      stepper = std::make_unique<DormandPrinceStepper<State, decltype(rhs)>>(rhs, opt.adaptive);
      break;
    case IntegratorKind::bdf: {
      std::vector<double> stops;
      if (opt.stiff.events) stops = car.track_section_times(T);
      stops.push_back(T);
      stepper = std::make_unique<BdfStepper<State, decltype(rhs), decltype(events)>>(
          bdf_options(opt.stiff), rhs, events, opt.stiff.events ? car.event_count() : 0, std::move(stops));
      break;
    }
    case IntegratorKind::rk4:
      stepper = std::make_unique<Rk4Stepper<State, decltype(rhs), decltype(fixed_step)>>(rhs, fixed_step, opt.rk4_step);
      break;
    case IntegratorKind::rk4_thesis:
      stepper = std::make_unique<Rk4Stepper<State, decltype(rhs), decltype(thesis_step)>>(rhs, thesis_step, 0.0);
      break;
  }
  // What a stepper's failure means for the run: the model's reason when the right-hand
  // side refused a state, otherwise the integrator's.
  auto step_failed = [&](Outcome s, double t) {
    if (s == Outcome::rhs_failed || ws_step.status != ModelStatus::ok) {
      fail(from_model(ws_step.status), ws_step, t);
      return;
    }
    fail(RunStatus::integrator_failure, ws_step, t);
    if (*stepper->message()) r.message += std::string(": ") + stepper->message();
  };
  const Outcome started = stepper->start(0.0, initial, r.stats);
  if (started != Outcome::ok) {
    step_failed(started, 0.0);
    return r;
  }
  while (!stepper->reached(T)) {
    const Outcome s = stepper->step(T, r.stats);
    if (s != Outcome::ok) {
      step_failed(s, stepper->t());
      break;
    }
    if (opt.output_grid && !sample(car, next, dt_out, stepper->t_old(), stepper->t(),
                                   [&](double tt) { return stepper->dense(tt); }, ws_obs, r, sink, output_samples)) {
      fail(from_model(ws_obs.status), ws_obs, next * dt_out);
      break;
    }
    // The step's end, unless a grid point fell on it: for the sink always, and as the last
    // sample when the run ends between grid points.
    const double t = stepper->t(), last = r.samples.back().time;
    const bool end = stepper->reached(T);
    if ((sink || end) && t > last + 1e-9 * std::max(1.0, t)) {
      Observation o;
      if (!observe(car, end ? T : t, stepper->x(), ws_obs, o)) {
        fail(from_model(ws_obs.status), ws_obs, t);
        break;
      }
      if (end) keep_sample(o, r, output_samples);
      if (sink) sink(o);
    }
  }
  stepper->finish(r.stats);
  const double t = stepper->t();
  const State x = stepper->x();
  r.sim_time = r.status == RunStatus::ok ? T : t;
  r.final_state = x;
  r.normal_force_nonconverged = ws_step.normal_force_nonconverged + ws_obs.normal_force_nonconverged;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace truckopt
