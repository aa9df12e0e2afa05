// The curving metrics of an optimiser's evaluation, observed at the integrator's own steps
// (SimulationOptions::output_grid false), against the same run observed on a 1 ms output
// grid: the catalog's cars on 2.5 and 5 degree curves. Issue 19 asks for 0.1 %. Prints the
// largest relative difference over the four wheelsets and each run's time.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "curving.hpp"
#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "input/yaml_document.hpp"

using namespace truckopt;

namespace {

struct Timed {
  CurvingSummary curving;
  double ms;
};

Timed run(const CurveEntryCase& c, const SimulationOptions& o) {
  const FreightCar car = c.make_car();
  Workspace ws = car.make_workspace();
  const auto start = std::chrono::steady_clock::now();
  const CurvingRun r = run_curving(car, car.centred_equilibrium(ws), o);
  return {r.curving, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 1e3};
}

double worst(const CurvingSummary& a, const CurvingSummary& b, double WheelsetCurving::*metric) {
  double e = 0.0;
  for (int i = 0; i < kWheelsetCount; ++i)
    if (b.wheelsets[i].*metric > 0.0) e = std::max(e, std::abs(a.wheelsets[i].*metric / (b.wheelsets[i].*metric) - 1));
  return 100 * e;
}

}  // namespace

int main() {
  std::printf("| car | curve | 1 ms grid (ms) | steps (ms) | speed-up | peak flange force | wear work | peak AoA | sustained L/V |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"baseline", "radial", "loaded", "worn"})
    for (const char* curve : {"2.5 deg", "5 deg"}) {
      YAML::Node doc = parse_yaml(catalog_yaml(name), name);
      apply_override(doc, std::string("track.degree_of_curve=") + curve, name);
      const CurveEntryCase c = read_case(doc, name);
      SimulationOptions fine = c.simulation, steps = c.simulation;
      fine.output_interval = 1e-3;
      steps.output_grid = false;
      const Timed ref = run(c, fine), fast = run(c, steps);
      std::printf("| %s | %s | %.1f | %.1f | %.1f | %.4f %% | %.4f %% | %.4f %% | %.4f %% |\n", name, curve, ref.ms,
                  fast.ms, ref.ms / fast.ms, worst(fast.curving, ref.curving, &WheelsetCurving::peak_flange_force),
                  worst(fast.curving, ref.curving, &WheelsetCurving::wear_work),
                  worst(fast.curving, ref.curving, &WheelsetCurving::peak_angle_of_attack),
                  worst(fast.curving, ref.curving, &WheelsetCurving::sustained_l_over_v));
    }
}
