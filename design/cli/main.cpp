// truckopt: the command people run.
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "input/case_source.hpp"
#include "input/catalog.hpp"
#include "input/reference_pages.hpp"
#include "input/key_suggestion.hpp"
#include "cli/failure.hpp"
#include "cli/number_option.hpp"
#include "cli/compare_command.hpp"
#include "cli/evaluate_command.hpp"
#include "cli/contact_command.hpp"
#include "output/html_report.hpp"
#include "mpi_evaluation.hpp"
#include "cli/calibrate_command.hpp"
#include "cli/optimize_command.hpp"
#include "cli/pareto_command.hpp"
#include "cli/stability_command.hpp"
#include "input/case_reader.hpp"
#include "output/run_directory.hpp"
#include "output/report.hpp"
#include "cli/sensitivity_command.hpp"
#include "cli/simulate_command.hpp"
#include "cli/regime_command.hpp"
#include "cli/sweep_command.hpp"
#include "cli/synth_command.hpp"

namespace {

// The main heap grows once by 32 MB, and its 2 MB-aligned part is given to transparent huge
// pages where the kernel grants them on request (the madvise mode, Debian's default). On
// a virtual machine a page fault costs about 9 us: a `truckopt simulate` faulted 1,656
// times, 593 with huge pages, and took 7-11 % less time (paired runs, two sets of 21
// pairs). With huge pages off, or another allocator (the sanitizers'), nothing changes.
// The heap's part below the advised range is taken by one block that is never touched
// (virtual memory only), so that allocations start in the huge pages. Before, the first
// 1.9 MB of them were 4 kB pages, 470 faults of a simulate's 850 (bench/README.md, seventh
// pass).
void back_heap_with_huge_pages() {
  constexpr std::size_t kReserve = 32u << 20, kHuge = 2u << 20, kDefaultTopPad = 128u << 10;
  mallopt(M_TOP_PAD, kReserve);
  constexpr std::size_t kGrow = 1u << 20;  // more than the initial heap holds: it grows by kReserve
  void* grow = std::malloc(kGrow);
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(grow);
  // Above the grown block's end, where malloc has written the rest of the heap's header
  // (a 2 MB range with a page in use before the advice stays in 4 kB pages).
  const std::uintptr_t lo = (start + kGrow + 64 + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t hi = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  const bool advised = grow && hi > lo && madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) == 0;
  std::free(grow);
  if (advised) {
    static void* unaligned_head = nullptr;  // kept, so that it is never counted as a leak
    unaligned_head = std::malloc(lo - start);
    if (reinterpret_cast<std::uintptr_t>(unaligned_head) != start) {  // not where the freed block was: the heap is not as assumed
      std::free(unaligned_head);
      unaligned_head = nullptr;
    }
  }
  mallopt(M_TOP_PAD, kDefaultTopPad);
}

// Each command adds itself and its options to the program's command line and returns how
// to run it with what the parse leaves in its arguments (kept alive by the closure).
using Run = std::function<int()>;

Run simulate_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::SimulateArgs>();
  CLI::App* c = app.add_subcommand("simulate", "Run a curve entry (with no FILE: the embedded thesis baseline)");
  c->add_option("file", a->file, "case YAML (default: the embedded baseline)");
  c->add_option("--set", a->overrides, "override a key, e.g. --set run.speed='40 ft/s'")->take_all();
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  c->add_option("--integrator", a->integrator, "the case's (bdf in the catalog's baseline), bdf, adaptive, rk4 or rk4-thesis");
  truckopt::add_number_option(c, "--dt", a->dt, "RK4 step, e.g. '0.75 ms' (rk4: throughout; rk4-thesis: the "
                              "off-flange step, on-flange a quarter of it)",
                              "a time step (s, ms)", truckopt::dim::time);
  c->add_flag("--no-figures", a->no_figures, "skip the gnuplot figures");
  return [a] { return truckopt::run_simulate(*a); };
}

Run regime_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::RegimeArgs>();
  CLI::App* c = app.add_subcommand(
      "regime", "A car through a named test regime (hunting, constant-curving, spiral-negotiation, twist-roll, "
                "yaw-sway, dynamic-curving, or all), judged against the FRA's limits");
  c->add_option("name", a->name, "the regime, or all")->required();
  c->add_option("file", a->file, "case YAML (default: the embedded baseline)");
  c->add_option("--set", a->overrides, "override a key of the case")->take_all();
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  c->add_option("--class", a->track_class, "FRA track class 1-5 of the perturbations and speeds (default 4)");
  c->add_option("--seed", a->seed, "seed of the hunting regime's random track (default 1)");
  c->add_option("--threads", a->threads, "runs at once, at most the cores (default 2)");
  return [a] { return truckopt::run_regime(*a); };
}

Run contact_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::ContactArgs>();
  CLI::App* c = app.add_subcommand("contact", "Wheel/rail contact geometry from profiles: the table, conicity and plots");
  c->add_option("--wheel", a->wheel, "wheel profile (.prw SIMPACK or .csv y_m,z_m)")->required();
  c->add_option("--rail", a->rail, "rail profile (.prr SIMPACK or .csv y_m,z_m)")->required();
  c->add_option("--preset", a->preset, "placement defaults: na-freight (default) or manchester");
  truckopt::add_case_number_option(c, "--gauge", a->gauge, "track gauge, e.g. '56.5 in' (a bare number is m)", "contact.placement", "track_gauge");
  truckopt::add_case_number_option(c, "--gauge-depth", a->gauge_depth,
                                   "depth below the top of rail where gauge is measured, e.g. '14 mm'", "contact.placement",
                                   "gauge_depth");
  truckopt::add_case_number_option(c, "--cant", a->cant, "rail cant, rad (1:40 = 0.025)", "contact.placement", "rail_cant");
  truckopt::add_case_number_option(c, "--back-to-back", a->back_to_back, "distance between flange backs, e.g. '53 in'",
                                   "contact.placement", "back_to_back");
  truckopt::add_case_number_option(c, "--tape-distance", a->tape_distance, "flange back to tape circle, e.g. '70 mm'",
                                   "contact.placement", "tape_circle_distance");
  truckopt::add_case_number_option(c, "--radius", a->radius, "nominal rolling radius at the tape circle, e.g. '18 in'",
                                   "contact.placement", "nominal_rolling_radius");
  c->add_option("--rail-gauge-side", a->rail_gauge_side, "side of the rail file's y facing the gauge: negative (default) or positive");
  truckopt::add_number_option(c, "--wheel-flange-back", a->wheel_flange_back,
                              "flange back in the wheel file's y, e.g. '-70 mm' (default: the profile's end beyond the flange)",
                              "a position (m, mm, in)", truckopt::dim::length);
  truckopt::add_case_number_option(c, "--half-range", a->half_range, "table half range (default 25 mm)", "contact.grid",
                                   "table_half_range");
  truckopt::add_case_number_option(c, "--step", a->step, "table step (default 0.05 mm)", "contact.grid", "table_step");
  truckopt::add_number_option(c, "--wheel-load", a->wheel_load,
                              "static load on each wheel for elastic_patches.csv, e.g. '35 klbf' (default 100 kN: between a "
                              "loaded 286k car's 159 kN and an empty car's 28 kN; the patches and their normal "
                              "stiffness depend on the load)",
                              "a force (N, kN, lbf)", truckopt::dim::force);
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  c->add_flag("--no-figures", a->no_figures, "skip the gnuplot figures");
  return [a] { return truckopt::run_contact(*a); };
}

Run stability_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::StabilityArgs>();
  CLI::App* c = app.add_subcommand("stability", "Linear and nonlinear critical speed on tangent track (no FILE: the baseline)");
  c->add_option("file", a->file, "case YAML (default: the embedded baseline)");
  c->add_option("--set", a->overrides, "override a key")->take_all();
  c->add_option("--method", a->method, "linear (default), nonlinear or both");
  c->add_option("--speeds", a->speeds, "a:b:n, speeds scanned and searched, e.g. '10 mph:130 mph:12' (default 5:60:12, m/s)");
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  c->add_flag("--no-figures", a->no_figures, "skip the gnuplot figures");
  return [a] { return truckopt::run_stability(*a); };
}

// optimize, pareto, study, sensitivity and calibrate: a study YAML and the same options.
template <int (*run_study)(const truckopt::StudyArgs&)>
Run study_command(CLI::App& app, const char* name, const char* what, bool resumable) {
  auto a = std::make_shared<truckopt::StudyArgs>();
  CLI::App* c = app.add_subcommand(name, what);
  c->add_option("study", a->study, "study YAML")->required();
  c->add_option("--set", a->overrides, "override a key of the study")->take_all();
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  if (resumable) c->add_flag("--resume", a->resume, "answer finished evaluations from the folder's evaluations.db");
  c->add_flag("--no-figures", a->no_figures, "skip the gnuplot figures");
  return [a] { return run_study(*a); };
}

Run synth_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::SynthArgs>();
  CLI::App* c = app.add_subcommand("synth", "Reference traces from the model itself, with seeded noise (for testing calibration)");
  c->add_option("file", a->file, "case YAML (default: the embedded baseline)");
  c->add_option("--set", a->overrides, "override a key of the case")->take_all();
  c->add_option("--channels", a->channels, "output channels, e.g. ws1_aoa truck1_warp")->required()->delimiter(',');
  truckopt::add_number_option(c, "--noise", a->noise,
                              "Gaussian noise, standard deviation as a fraction of each channel's RMS (default 0.02)",
                              "a fraction in [0, 1)");
  c->add_option("--seed", a->seed, "random seed (default 1)");
  truckopt::add_number_option(c, "--every", a->every, "sample interval (default 10 ms)", "a sample interval (s, ms)",
                              truckopt::dim::time);
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  return [a] { return truckopt::run_synth(*a); };
}

Run evaluate_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::EvaluateArgs>();
  CLI::App* c = app.add_subcommand(
      "evaluate", "One design of a study as JSON, for an optimiser that runs a program per design (Dakota, OpenMDAO)");
  c->add_option("study", a->study, "study YAML (optimize or pareto)")->required();
  c->add_option("--params", a->params, "the design: JSON of variables by name, SI or with units")->required();
  c->add_option("--set", a->overrides, "override a key of the study")->take_all();
  c->add_option("--out", a->out, "the answer's JSON file (default: stdout)");
  return [a] { return truckopt::run_evaluate(*a); };
}

Run compare_command(CLI::App& app) {
  auto a = std::make_shared<truckopt::CompareArgs>();
  CLI::App* c = app.add_subcommand(
      "compare", "Several simulate runs side by side: key numbers and the lead wheelset's histories overlaid");
  c->add_option("runs", a->runs, "simulate run folders, two or more")->required();
  c->add_option("--out", a->out, "output folder (default: a new folder under runs/)");
  c->add_flag("--no-figures", a->no_figures, "skip the gnuplot figures");
  return [a] { return truckopt::run_compare(*a); };
}

Run report_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("report", "Write report.html in a run folder (every command does at its end)");
  c->add_option("run", *folder, "run folder")->required();
  return [folder] { return truckopt::run_report(*folder); };
}

Run reference_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("reference", "Print the reference page of an input format (Markdown)");
  c->add_option("format", *name, "case, study, sweep, calibration or files")->required();
  return [name] {
    const auto& names = truckopt::reference_page_names();
    if (std::find(names.begin(), names.end(), *name) == names.end()) {
      std::cerr << "truckopt: no reference page '" << *name << "'" << truckopt::did_you_mean(*name, names)
                << " (expected case, study, sweep, calibration or files)\n";
      return 2;
    }
    std::cout << truckopt::reference_page(*name);
    return 0;
  };
}

Run catalog_command(CLI::App& app) {
  auto entry = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("catalog", "List the embedded cases, or print one");
  c->add_option("name", *entry, "case to print, its paths made absolute so the copy runs anywhere; any command "
                                "that takes a case file also takes the name");
  return [entry] {
    if (entry->empty()) {
      // The name and what it is, so a first user can choose without printing each.
      std::size_t width = 0;
      for (const auto& e : truckopt::catalog()) width = std::max(width, std::string(e.name).size());
      for (const auto& e : truckopt::catalog())
        std::cout << e.name << std::string(width + 2 - std::string(e.name).size(), ' ')
                  << truckopt::catalog_description(e.name) << "\n";
      return 0;
    }
    if (!truckopt::is_catalog_name(*entry)) {
      std::vector<std::string> names;
      for (const auto& e : truckopt::catalog()) names.push_back(e.name);
      std::cerr << "truckopt: no catalog case '" << *entry << "'" << truckopt::did_you_mean(*entry, names)
                << "; `truckopt catalog` lists them\n";
      return 2;
    }
    std::cout << truckopt::catalog_text_to_copy(*entry);
    return 0;
  };
}

// The commands, in the order --help lists them.
struct Command {
  const char* name;
  Run (*define)(CLI::App&);
};
constexpr Command kCommands[] = {
    {"simulate", simulate_command},
    {"regime", regime_command},
    {"contact", contact_command},
    {"stability", stability_command},
    {"optimize", [](CLI::App& app) {
       return study_command<truckopt::run_optimize>(app, "optimize", "Search a truck design over a scenario set", true);
     }},
    {"pareto", [](CLI::App& app) {
       return study_command<truckopt::run_pareto>(
           app, "pareto", "The front of a trade-off (critical speed against curving) over a design space", true);
     }},
    {"study", [](CLI::App& app) {
       return study_command<truckopt::run_sweep>(
           app, "study", "A parameter sweep: a case over a list or grid of settings, in parallel", false);
     }},
    {"sensitivity", [](CLI::App& app) {
       return study_command<truckopt::run_sensitivity>(
           app, "sensitivity", "Which design variables matter: Morris screening or Sobol indices over a study's space", true);
     }},
    {"calibrate", [](CLI::App& app) {
       return study_command<truckopt::run_calibrate>(
           app, "calibrate", "Fit friction (or any) parameters to reference traces with Ceres", false);
     }},
    {"synth", synth_command},
    {"evaluate", evaluate_command},
    {"compare", compare_command},
    {"report", report_command},
    {"reference", reference_command},
    {"catalog", catalog_command},
};

// Runs the command the user asked for; every exception it lets out reaches main's one handler.
// A command named first on the line is the only one built (building all fifteen, with their
// option validators, took 0.3 ms of every run); anything else (--help, --version, a word
// that is no command) sees them all.
int run(int argc, char** argv) {
  CLI::App app{"truckopt: freight-car curving simulation and suspension design"};
  app.require_subcommand(1);
  app.set_version_flag("--version", truckopt::tool_version());
  const std::string first = argc > 1 ? argv[1] : "";
  const bool named = std::any_of(std::begin(kCommands), std::end(kCommands),
                                 [&](const Command& c) { return first == c.name; });
  std::vector<std::pair<const CLI::App*, Run>> runs;
  for (const Command& c : kCommands)
    if (!named || first == c.name) {
      Run r = c.define(app);
      runs.emplace_back(app.get_subcommand(c.name), std::move(r));
    }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A word that is no command: CLI11 says only that a command is required.
    if (!named && argc > 1 && argv[1][0] != '-') {
      std::vector<std::string> commands;
      std::string list;
      for (const Command& c : kCommands) {
        commands.push_back(c.name);
        list += (list.empty() ? "" : ", ") + commands.back();
      }
      std::cerr << "truckopt: '" << argv[1] << "' is not a command" << truckopt::did_you_mean(argv[1], commands)
                << " (expected one of " << list << ")\n";
      return 2;
    }
    // One line naming the option, as every other input error.
    std::cerr << "truckopt: " << e.what() << "\n";
    return 2;
  }
  for (const auto& [command, r] : runs)
    if (*command) return r();
  return 2;  // not reached: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
  // Freed blocks stay with the process, large ones too: a page given back to the kernel is
  // faulted in afresh when the next run's buffers need it, and on a virtual machine those
  // faults were a sixth of a whole `truckopt simulate` (2,800 of them; 1,900 with this).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  back_heap_with_huge_pages();
  truckopt::install_terminate_handler();
  try {
    const truckopt::MpiSession mpi(argc, argv);  // only under mpirun
    return run(argc, argv);
  } catch (const std::exception& e) {
    // Input errors exit 2, run failures (out of memory among them) 1, each one line.
    return truckopt::report_failure(e);
  } catch (...) {
    std::cerr << "truckopt: internal error: an unexpected failure ended the run\n";
    return 1;
  }
}
