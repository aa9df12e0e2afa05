#include "cli/failure.hpp"
#include "cli/optimize_command.hpp"
#include "cli/progress.hpp"
#include "cli/study_run.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "curving_problem.hpp"
#include "output/evaluation_db.hpp"
#include "ipopt_solver.hpp"
#include "mpi_evaluation.hpp"
#include "nlopt_solver.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "input/study.hpp"

namespace truckopt {
namespace {

// Reports each evaluation (cli/progress.hpp), a failed one with its reason.
class Progress : public Problem {
 public:
  Progress(const Problem& inner, std::vector<std::string> scenario_names, std::size_t total)
      : inner_(inner), names_(std::move(scenario_names)), log_(total, std::cerr, isatty(STDERR_FILENO)) {}
  std::vector<double> fitness(const std::vector<double>& x) const override {
    Outcome outcome;
    return fitness(x, outcome);
  }
  std::vector<double> fitness(const std::vector<double>& x, Outcome& outcome) const override {
    std::vector<double> f = inner_.fitness(x, outcome);
    log_.evaluation(f[0], failure_reason(outcome, names_));
    return f;
  }
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished) const override {
    return inner_.batch_fitness(xs, [&](std::size_t i, const Evaluation& e) {
      log_.evaluation(e.fitness[0], failure_reason(e.outcome, names_));
      if (finished) finished(i, e);
    });
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override { return inner_.get_bounds(); }
  std::size_t get_nic() const override { return inner_.get_nic(); }
  EvaluationProgress& log() const { return log_; }

 private:
  const Problem& inner_;
  std::vector<std::string> names_;
  mutable EvaluationProgress log_;
};

// What the solver's stop means ("nlopt code 4" said nothing).
std::string solver_status_text(const SolverStatus& st, bool ipopt) {
  if (ipopt) return st.message;
  switch (st.code) {
    case 1: return "converged (NLopt success, code 1)";
    case 2: return "reached the objective's stop value (code 2)";
    case 3: return "converged: the objective changed less than its tolerance (code 3)";
    case 4: return "converged: the design moved less than its tolerance (code 4)";
    case 5: return "stopped at the evaluation limit, solver.max_evaluations (code 5)";
    case 6: return "stopped at the time limit (code 6)";
    default: return st.message;
  }
}

// Lead wheelset of the baseline and the best design on the first scenario, over time: the
// one run optimize repeats, as time histories are not part of an evaluation's outcome.
std::string before_after_csv(const Study& s, const VehicleParams& best) {
  const Scenario& sc = s.setup->scenarios.front();
  auto run = [&](const VehicleParams& p) {
    const FreightCar car = sc.make_car(p);
    Workspace ws = car.make_workspace();
    return simulate(car, car.centred_equilibrium(ws), sc.simulation);
  };
  const SimulationResult a = run(s.setup->base), b = run(best);
  std::string out = "time_s,baseline_flange_force_N,best_flange_force_N,baseline_aoa_rad,best_aoa_rad,"
                    "baseline_wear_number_N,best_wear_number_N\n";
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
    const WheelsetObservation &wa = a.samples[k].wheelset[0], &wb = b.samples[k].wheelset[0];
    out += fmt::format("{:.4f},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", a.samples[k].time,
                       std::max(wa.left.flange_force, wa.right.flange_force),
                       std::max(wb.left.flange_force, wb.right.flange_force), wa.angle_of_attack,
                       wb.angle_of_attack, wa.wear_number, wb.wear_number);
  }
  return out;
}

const char* kBeforeAfter = R"(
set output 'before_after.png.part'
set multiplot layout 2,1
set xlabel 'time (s)'
set ylabel 'wheelset 1 lateral normal force (kN)'
plot 'before_after.csv' every ::1 using 1:($2/1000) with lines lw 1.5 title 'baseline', '' every ::1 using 1:($3/1000) with lines lw 1.5 title 'optimised'
set ylabel 'wheelset 1 wear number (N)'
plot 'before_after.csv' every ::1 using 1:6 with lines lw 1.5 title 'baseline', '' every ::1 using 1:7 with lines lw 1.5 title 'optimised'
unset multiplot
unset output
)";

// The convergence of designs that ran: a failed design's score (the failure value) would
// set the scale and flatten the progress, so failures are marked along the top instead.
std::string plots(double baseline, bool any_failed) {
  std::string failed = any_failed ? ", '' every ::1 using 1:(strcol(5) eq \"failed\" ? ymax : NaN) with points pt 2 ps 1 lc "
                                    "rgb '#c00000' title 'failed (reason in the log and evaluations.db)'"
                                  : "";
  return fmt::format(R"(set terminal pngcairo size 900,540
set datafile separator ','
set grid
set key below
stats 'history.csv' every ::1 using (strcol(5) eq "ok" ? $2 : NaN) nooutput
ymax = STATS_max + 0.05 * (STATS_max - STATS_min + 1e-9)
set yrange [*:ymax]
set output 'convergence.png.part'
set xlabel 'evaluation'
set ylabel 'objective (the base design scores {:.4g})'
plot 'history.csv' every ::1 using 1:(strcol(5) eq "ok" ? $2 : NaN) with points pt 7 ps 0.7 title 'evaluated', '' every ::1 using 1:3 with steps lw 2 title 'best so far'{}
unset output
)", baseline, failed) + "set yrange [*:*]\n" + kBeforeAfter;
}

}  // namespace

int run_optimize(const OptimizeArgs& a) {
  if (MpiSession::rank() != 0) return serve_study(a.study, a.overrides, StudyKind::optimize);
  Study s;
  try {
    s = read_study(a.study, a.overrides, StudyKind::optimize);
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const StudyRun run(s, "optimize", a);  // from here on, leaving releases the other ranks
    const RunDirectory& dir = run.dir;
    const CachedProblem& cached = run.cached;
    const std::size_t n = s.setup->space.size();
    const std::size_t total = 1 + static_cast<std::size_t>(s.solver.max_evaluations) * (s.ipopt ? 2 * n + 1 : 1);
    const Progress progress(cached, run.scenario_names, total);
    const std::vector<double> x0 = s.setup->space.baseline_unit();
    const double baseline = progress.fitness(x0)[0];
    IpoptOptions io;
    io.max_iterations = s.solver.max_evaluations;  // for Ipopt: iterations, each 2n + 1 runs
    io.difference_step = 1e-3;  // in the unit box: 0.1 % of each variable's range
    const OptimizeResult r = s.ipopt ? minimize_ipopt(progress, x0, io) : minimize_nlopt(progress, x0, s.solver);
    progress.log().finish();
    const std::vector<double> values = s.setup->space.values(r.x);
    dir.write("best.yaml", design_yaml(s, values, "The optimised design of study '" + s.name + "' on its first scenario.",
                                      dir.path()));
    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name;
    j["solver"] = {{"algorithm", s.ipopt ? "ipopt" : to_string(s.solver.algorithm)}, {"status", solver_status_text(r.status, s.ipopt)},
                   {"max_evaluations", s.solver.max_evaluations}, {"seed", s.solver.seed}};
    j["baseline_objective"] = baseline;
    j["best_objective"] = r.f;
    j["best_feasible"] = r.feasible;
    j["evaluations"] = {{"computed", cached.computed()}, {"reused", cached.reused()}};
    nlohmann::json best = nlohmann::json::object();
    nlohmann::json units = nlohmann::json::object();
    for (std::size_t i = 0; i < values.size(); ++i) {
      const DesignVariable& v = s.setup->space.variables()[i];
      best[v.name] = values[i];
      units[v.name] = v.parameter ? si_unit(v.parameter->dimension) : "";
    }
    j["best_design"] = best;
    j["best_design_units"] = units;
    // The best design's own numbers per scenario, as `truckopt simulate best.yaml` gives
    // them for the first scenario: its outcome, as evaluated (the solvers return a point
    // they evaluated, so this is the database's record, not a new run).
    const std::optional<Evaluation> recorded = run.db->find(r.x);
    const Outcome best_outcome = recorded ? recorded->outcome : cached.evaluation(r.x).outcome;
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t i = 0; i < best_outcome.scenarios.size(); ++i) {
      const ScenarioOutcome& o = best_outcome.scenarios[i];
      per.push_back({{"scenario", s.setup->scenarios[i].name},
                     {"status", o.status == RunStatus::ok ? std::string("ok") : o.message},
                     {"peak_flange_force_N", o.peak_flange_force},
                     {"total_wear_work_J", o.total_wear_work}});
    }
    j["best_scenarios"] = per;
    // What the design is judged by beside its objective: its critical speed and how far it
    // stands from each limit the study sets (a margin g <= 0 holds the limit).
    if (best_outcome.critical_speed) {
      const CriticalSpeedOutcome& c = *best_outcome.critical_speed;
      j["best_critical_speed"] = {{"speed_m_s", c.speed}, {"speed_mph", c.speed / kMph},
                                  {"status", to_string(c.status)}, {"frequency_Hz", c.frequency}, {"mode", c.mode}};
    }
    nlohmann::json margins = nlohmann::json::object();
    if (best_outcome.critical_speed_margin)
      margins["critical_speed"] = {{"g", *best_outcome.critical_speed_margin},
                                   {"target_m_s", s.setup->target_speed},
                                   {"holds", *best_outcome.critical_speed_margin <= 0}};
    if (best_outcome.l_over_v_margin)
      margins["l_over_v"] = {{"g", *best_outcome.l_over_v_margin},
                             {"limit", s.setup->l_over_v_limit},
                             {"sustained_l_over_v", best_outcome.sustained_l_over_v.value_or(0.0)},
                             {"holds", *best_outcome.l_over_v_margin <= 0}};
    if (!margins.empty()) j["best_margins"] = margins;
    dir.write("summary.json", j.dump(2) + "\n");
    dir.write("history.csv", progress.log().history_csv());
    dir.write("before_after.csv", before_after_csv(s, s.setup->space.apply(s.setup->base, r.x)));
    if (!a.no_figures)
      dir.draw(plots(baseline, progress.log().history_csv().find(",failed\n") != std::string::npos),
               {"convergence.png", "before_after.png"});
    write_html_report(dir.path());
    std::cout << fmt::format("{}: objective {:.6g} -> {:.6g} ({} evaluations computed, {} reused); "
                             "results in {}\n",
                             s.name, baseline, r.f, cached.computed(), cached.reused(), dir.path());
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
