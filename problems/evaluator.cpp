#include "evaluator.hpp"

#include <algorithm>
#include <chrono>

#include "parallel.hpp"

namespace truckopt {

namespace {

ScenarioResult run_one(const VehicleParams& p, const Scenario& s) {
  const auto start = std::chrono::steady_clock::now();
  ScenarioResult r;
  try {
    const FreightCar car = s.make_car(p);
    Workspace ws = car.make_workspace();
    // The summary alone: observed at the integrator's steps, not on the output grid.
    SimulationOptions metrics_only = s.simulation;
    metrics_only.output_grid = false;
    const CurvingRun run = run_curving(car, car.centred_equilibrium(ws), metrics_only);
    r.status = run.simulation.status;
    r.message = run.simulation.message;
    r.curving = run.curving;
    for (const WheelsetCurving& w : run.curving.wheelsets)
      r.sustained_l_over_v = std::max(r.sustained_l_over_v, w.sustained_l_over_v);
  } catch (const std::exception& e) {  // a design the model refuses (non-physical values)
    r.status = RunStatus::integrator_failure;
    r.message = e.what();
  }
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

std::vector<std::vector<ScenarioResult>> evaluate(const std::vector<VehicleParams>& designs,
                                                  const std::vector<Scenario>& scenarios,
                                                  int threads) {
  std::vector<std::vector<ScenarioResult>> out(designs.size(),
                                               std::vector<ScenarioResult>(scenarios.size()));
  // Each (design, scenario) run owns its slot; run_one reports failures as statuses.
  parallel_for(designs.size() * scenarios.size(), threads, [&](std::size_t j) {
    const std::size_t d = j / scenarios.size(), s = j % scenarios.size();
    out[d][s] = run_one(designs[d], scenarios[s]);
  });
  return out;
}

}  // namespace truckopt
