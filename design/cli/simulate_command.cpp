#include "cli/simulate_command.hpp"
#include "cli/failure.hpp"

#include <malloc.h>

#include <iostream>

#include <fmt/format.h>

#include "input/input_limits.hpp"
#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "input/case_writer.hpp"
#include "curving.hpp"
#include "output/history_stream.hpp"
#include "output/side_thread.hpp"
#include "output/report.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "analysis/simulation.hpp"

namespace truckopt {

int run_simulate(const SimulateArgs& args) {
  CurveEntryCase c;
  try {
    const std::string source = args.file.empty() ? "<embedded baseline>" : args.file;
    c = read_case_from_cli(args.file, args.overrides);
    if (!args.integrator.empty() &&
        !parse_integrator(args.integrator, c.simulation.integrator))
      throw ConfigError("--integrator '" + args.integrator +
                        "': expected bdf, adaptive, rk4 or rk4-thesis");
    if (args.dt) {
      if (!(*args.dt > 0.0)) throw ConfigError("--dt must be a positive number of seconds");
      if (c.simulation.integrator == IntegratorKind::adaptive ||
          c.simulation.integrator == IntegratorKind::bdf)
        throw ConfigError("--dt applies to --integrator rk4 or rk4-thesis");
      c.simulation.rk4_step = *args.dt;
      c.simulation.thesis_off_flange_step = *args.dt;
      c.simulation.thesis_on_flange_step = 0.25 * *args.dt;
      check_run_size(c, source + ": --dt");
    }
    std::string why;
    if (!c.simulation.IsValid(&why)) throw ConfigError(source + ": run: " + why);
    if (needs_fixed_step(c.simulation.integrator, c.vehicle))
      throw ConfigError(source + ": key 'vehicle.wheel_rail.rail_lateral_damping': zero "
                        "(quasi-static rails) needs run.integrator rk4 or rk4-thesis");
  } catch (const ConfigError& e) {
    return report_failure(e);  // exit 2
  }

  try {
    // One run, and the side threads below: they allocate from the main thread's heap
    // (huge-page backed, main.cpp) rather than each from an arena of 4 kB pages of its own,
    // 0.2-0.8 ms (3 %) of a default simulate (bench/README.md, eleventh pass). Not for the
    // worker pools of the studies: one arena made a front's threads wait on it (1.7 %).
    mallopt(M_ARENA_MAX, 1);
    const FreightCar car = c.make_car();
    if (!c.initial) {
      Workspace ws = car.make_workspace();
      c.initial = car.centred_equilibrium(ws);
    }
    // The folder before the run, as the other commands make theirs: one in use is refused
    // before the run, not after it. What only the case decides is written while it runs.
    RunDirectory dir(args.out, "simulate");
    SideThread configuration([&] {
      dir.write("config.resolved.yaml", resolved_yaml(c, dir.path()));
      dir.write("version.txt", tool_version() + "\n");
    });
    StreamedHistories histories(dir);
    const CurvingRun run =
        run_curving(car, *c.initial, c.simulation, [&](const Observation& o) { histories.add(o); });
    const SimulationResult& r = run.simulation;
    const CurvingSummary& s = run.curving;
    configuration.join();
    histories.write(r);  // the rest of the two histories, while this thread writes the summary
    dir.write("summary.json", summary_json(c, r, s));
    if (!args.no_figures) write_figures(dir, c, r);

    std::cout << fmt::format("{}: {} after {:.3f} s simulated ({:.3f} s wall, {} rhs evaluations)\n",
                             c.name, r.status == RunStatus::ok ? "ok" : r.message, r.sim_time,
                             r.wall_time, r.stats.rhs_evaluations);
    for (int i = 0; i < kWheelsetCount; ++i) {
      const WheelsetCurving& w = s.wheelsets[i];
      std::cout << fmt::format(
          "  wheelset {}: peak flange force {:8.1f} N, peak AoA {:7.3f} mrad, peak L/V {:5.3f}, "
          "wear work {:9.1f} J\n",
          i + 1, w.peak_flange_force, 1000 * w.peak_angle_of_attack, w.peak_l_over_v, w.wear_work);
    }
    histories.written();
    write_html_report(dir.path());
    std::cout << "  results in " << dir.path() << "\n";
    return r.status == RunStatus::ok ? 0 : 1;
  } catch (const std::exception& e) {  // contact tables built from files, output folders
    return report_command_failure(e);
  }
}

}  // namespace truckopt
