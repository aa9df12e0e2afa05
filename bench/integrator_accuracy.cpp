// The speed issue's two tables, measured in one run: each integrator on the baseline curve
// entry against a converged reference (RK4 at 1e-5 s), with its speed-up over the thesis's
// method (RK4 at 0.75 ms). Errors are relative, per wheelset, in peak flange force, peak
// angle of attack and wear work; the worst wheelset is reported.
//
//   truckopt_integrator_accuracy [--case baseline] [--reference-step 1e-5] [--repeats 5]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "curving.hpp"
#include "analysis/simulation.hpp"

namespace {

using namespace truckopt;

struct Method {
  std::string name;
  SimulationOptions options;
};

struct Measured {
  SimulationResult run;
  CurvingSummary curving;
  double seconds = 0.0;  // fastest of the repeats
};

Measured measure(const FreightCar& car, const State& x0, const SimulationOptions& o, int repeats) {
  Measured m;
  m.seconds = 1e300;
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    CurvingRun r = run_curving(car, x0, o);
    m.seconds = std::min(m.seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    m.run = std::move(r.simulation);
    m.curving = r.curving;
  }
  return m;
}

double relative(double value, double reference) {
  return std::abs(value - reference) / std::max(std::abs(reference), 1e-300);
}

}  // namespace

int main(int argc, char** argv) {
  double reference_step = 1e-5;
  int repeats = 5;
  std::string name = "baseline";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--case")) name = argv[i + 1];
    else if (!std::strcmp(argv[i], "--reference-step")) reference_step = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[i + 1]);
  }
  const CurveEntryCase c = read_case(parse_yaml(catalog_yaml(name), name), name);
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  const State x0 = car.centred_equilibrium(ws);

  std::vector<Method> methods;
  auto add = [&](std::string name, auto edit) {
    SimulationOptions o = c.simulation;
    edit(o);
    methods.push_back({std::move(name), o});
  };
  add("rk4 0.75 ms (thesis)", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::rk4;
    o.rk4_step = 0.75e-3;
  });
  add("rk4-thesis 1/0.25 ms", [](SimulationOptions& o) { o.integrator = IntegratorKind::rk4_thesis; });
  add("adaptive DP5(4) 1e-6", [](SimulationOptions& o) { o.integrator = IntegratorKind::adaptive; });
  add("adaptive DP5(4) 1e-4", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::adaptive;
    o.adaptive.relative_tolerance = 1e-4;
    o.adaptive.absolute_tolerance = 1e-7;
  });
  add("bdf (case tolerances)", [](SimulationOptions& o) { o.integrator = IntegratorKind::bdf; });
  add("bdf, orders up to 5", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::bdf;
    o.stiff.max_order = 5;
  });
  add("bdf, no events", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::bdf;
    o.stiff.events = false;
  });
  add("bdf, tolerances x10", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::bdf;
    o.stiff.relative_tolerance *= 10;
    o.stiff.displacement_tolerance *= 10;
    o.stiff.rate_tolerance *= 10;
  });
  add("bdf, tolerances /10", [](SimulationOptions& o) {
    o.integrator = IntegratorKind::bdf;
    o.stiff.relative_tolerance /= 10;
    o.stiff.displacement_tolerance /= 10;
    o.stiff.rate_tolerance /= 10;
  });

  SimulationOptions ro = c.simulation;
  ro.integrator = IntegratorKind::rk4;
  ro.rk4_step = reference_step;
  // Sampled every 1 ms, so that the errors include what a coarser output grid misses.
  ro.output_interval = std::min(ro.output_interval, 1e-3);
  const Measured ref = measure(car, x0, ro, 1);
  if (ref.run.status != RunStatus::ok) {
    std::fprintf(stderr, "reference run failed: %s\n", ref.run.message.c_str());
    return 1;
  }
  std::printf("Catalog case '%s' (%g s, output every %g ms); reference RK4 at %g s, output "
              "every %g ms: %.1f s, %ld rhs.\n\n",
              name.c_str(), c.simulation.duration, c.simulation.output_interval * 1e3, reference_step,
              ro.output_interval * 1e3, ref.seconds, ref.run.stats.rhs_evaluations);
  std::printf("| method | wall (ms) | speed-up | rhs | steps | restarts | peak flange force | peak AoA | wear work |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  double thesis_seconds = 0.0;
  std::vector<Measured> results;
  for (const Method& m : methods) {
    const Measured r = measure(car, x0, m.options, repeats);
    if (thesis_seconds == 0.0) thesis_seconds = r.seconds;
    double e[3] = {0, 0, 0};
    for (int i = 0; i < kWheelsetCount; ++i) {
      const WheelsetCurving& a = r.curving.wheelsets[i];
      const WheelsetCurving& b = ref.curving.wheelsets[i];
      e[0] = std::max(e[0], relative(a.peak_flange_force, b.peak_flange_force));
      e[1] = std::max(e[1], relative(a.peak_angle_of_attack, b.peak_angle_of_attack));
      e[2] = std::max(e[2], relative(a.wear_work, b.wear_work));
    }
    if (r.run.status != RunStatus::ok)
      std::printf("| %s | failed: %s |\n", m.name.c_str(), r.run.message.c_str());
    else
      std::printf("| %s | %.1f | %.1f | %ld | %ld | %ld | %.3f %% | %.3f %% | %.3f %% |\n",
                  m.name.c_str(), r.seconds * 1e3, thesis_seconds / r.seconds,
                  r.run.stats.rhs_evaluations, r.run.stats.accepted_steps, r.run.stats.restarts,
                  100 * e[0], 100 * e[1], 100 * e[2]);
    results.push_back(r);
  }
  std::printf("\nPer wheelset, relative to the reference (%%):\n\n| method | wheelset | peak flange force | peak AoA | wear work |\n|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < methods.size(); ++k)
    for (int i = 0; i < kWheelsetCount; ++i) {
      const WheelsetCurving& a = results[k].curving.wheelsets[i];
      const WheelsetCurving& b = ref.curving.wheelsets[i];
      std::printf("| %s | %d | %+.3f | %+.3f | %+.3f |\n", methods[k].name.c_str(), i + 1,
                  100 * (a.peak_flange_force / b.peak_flange_force - 1),
                  100 * (a.peak_angle_of_attack / b.peak_angle_of_attack - 1),
                  100 * (a.wear_work / b.wear_work - 1));
    }
  std::printf("\nReference values: ");
  for (int i = 0; i < kWheelsetCount; ++i) {
    const WheelsetCurving& b = ref.curving.wheelsets[i];
    std::printf("ws%d %.1f N, %.4f mrad, %.1f J%s", i + 1, b.peak_flange_force,
                1e3 * b.peak_angle_of_attack, b.wear_work, i + 1 < kWheelsetCount ? "; " : ".\n");
  }
  return 0;
}
