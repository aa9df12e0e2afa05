// An optimiser's curve entry (observed at the integrator's steps) of every elastic catalog
// car on curves of 2 to 6 degrees: the fastest of `--repeats` runs of each, its right-hand
// sides and steps, and its curving metrics to nine digits, so that two builds' tables can
// be set side by side. One case's step count moves with round-off by up to a fifth either
// way; the sums over the thirty are what a change to the model's cost is judged by.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "curving.hpp"
#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "input/yaml_document.hpp"

using namespace truckopt;

int main(int argc, char** argv) {
  int repeats = 5;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
  std::printf("| car | curve | ms | rhs | steps | Jacobians | rejected | status | peak flange force (N) | wear work (J) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  double total_ms = 0.0;
  long total_rhs = 0;
  for (const char* name : {"baseline", "radial", "loaded", "worn", "radial_friction"})
    for (const char* curve : {"2 deg", "2.5 deg", "3 deg", "4 deg", "5 deg", "6 deg"}) {
      YAML::Node doc = parse_yaml(catalog_yaml(name), name);
      apply_override(doc, std::string("track.degree_of_curve=") + curve, name);
      const CurveEntryCase c = read_case(doc, name);
      SimulationOptions o = c.simulation;
      o.output_grid = false;
      const FreightCar car = c.make_car();
      Workspace ws = car.make_workspace();
      const State initial = car.centred_equilibrium(ws);
      double best = 1e300;
      CurvingRun r;
      for (int k = 0; k < repeats; ++k) {
        const auto start = std::chrono::steady_clock::now();
        r = run_curving(car, initial, o);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 1e3);
      }
      double flange = 0.0, wear = 0.0;
      for (const WheelsetCurving& w : r.curving.wheelsets) flange = std::max(flange, w.peak_flange_force), wear += w.wear_work;
      std::printf("| %s | %s | %.2f | %ld | %ld | %ld | %ld | %s | %.9g | %.9g |\n", name, curve, best,
                  r.simulation.stats.rhs_evaluations, r.simulation.stats.accepted_steps, r.simulation.stats.jacobians,
                  r.simulation.stats.rejected_steps, to_string(r.simulation.status), flange, wear);
      total_ms += best;
      total_rhs += r.simulation.stats.rhs_evaluations;
    }
  std::printf("| all | | %.1f | %ld | | | | | | |\n", total_ms, total_rhs);
}
