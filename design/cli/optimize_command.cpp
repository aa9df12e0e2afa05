#include "cli/interrupt.hpp"
#include "cli/failure.hpp"
#include "cli/optimize_command.hpp"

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

// Prints a line per evaluation to stderr.
class Progress : public Problem {
 public:
  explicit Progress(const Problem& inner) : inner_(inner), start_(std::chrono::steady_clock::now()) {}
  std::vector<double> fitness(const std::vector<double>& x) const override {
    std::vector<double> f = inner_.fitness(x);
    report(f);
    return f;
  }
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished) const override {
    return inner_.batch_fitness(xs, [&](std::size_t i, const Evaluation& e) {
      report(e.fitness);
      if (finished) finished(i, e);
    });
  }
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override { return inner_.get_bounds(); }
  std::size_t get_nic() const override { return inner_.get_nic(); }
  std::string history_csv() const { return "evaluation,objective,best,elapsed_s\n" + history_; }

 private:
  void report(const std::vector<double>& f) const {
    std::lock_guard<std::mutex> lock(mutex_);
    ++n_;
    best_ = std::min(best_, f[0]);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::cerr << fmt::format("truckopt: evaluation {}: {:.6g} (best {:.6g}), {:.1f} s\n", n_, f[0], best_, t);
    history_ += fmt::format("{},{:.10g},{:.10g},{:.3f}\n", n_, f[0], best_, t);
  }
  const Problem& inner_;
  std::chrono::steady_clock::time_point start_;
  mutable std::string history_;
  mutable std::mutex mutex_;
  mutable int n_ = 0;
  mutable double best_ = 1e300;
};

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

const char* kPlots = R"(set terminal pngcairo size 900,540
set datafile separator ','
set grid
set key outside right
set output 'convergence.png.part'
set xlabel 'evaluation'
set ylabel 'objective (baseline design = its metric 1)'
plot 'history.csv' every ::1 using 1:2 with points pt 7 ps 0.7 title 'evaluated', '' every ::1 using 1:3 with lines lw 2 title 'best so far'
unset output
set output 'before_after.png.part'
set multiplot layout 2,1
set xlabel 'time (s)'
set ylabel 'lead flange force (kN)'
plot 'before_after.csv' every ::1 using 1:($2/1000) with lines lw 1.5 title 'baseline', '' every ::1 using 1:($3/1000) with lines lw 1.5 title 'optimised'
set ylabel 'lead wear number (N)'
plot 'before_after.csv' every ::1 using 1:6 with lines lw 1.5 title 'baseline', '' every ::1 using 1:7 with lines lw 1.5 title 'optimised'
unset multiplot
unset output
)";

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
    const auto problem = make_curving_problem(s.setup, s.constrained);
    const MpiProblem spread(*problem, s.setup->threads);  // from here on, leaving releases the other ranks
    RunDirectory dir(a.out, "optimize", a.resume ? FolderUse::resume : FolderUse::fresh);
    const auto db = open_evaluations(dir.path(), a.resume, s.identity);
    resume_on_interrupt(resume_command("optimize", a, dir.path()));
    CachedProblem cached(spread, db);
    const Progress progress(cached);
    const std::vector<double> x0 = s.setup->space.baseline_unit();
    const double baseline = cached.fitness(x0)[0];
    IpoptOptions io;
    io.max_iterations = s.solver.max_evaluations;  // for Ipopt: iterations, each 2n + 1 runs
    io.difference_step = 1e-3;  // in the unit box: 0.1 % of each variable's range
    const OptimizeResult r = s.ipopt ? minimize_ipopt(progress, x0, io) : minimize_nlopt(progress, x0, s.solver);
    const std::vector<double> values = s.setup->space.values(r.x);
    dir.write("best.yaml", design_yaml(s, values, "The optimised design of study '" + s.name + "' on its first scenario.",
                                      dir.path()));
    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name;
    j["solver"] = {{"algorithm", s.ipopt ? "ipopt" : to_string(s.solver.algorithm)}, {"status", r.status.message},
                   {"max_evaluations", s.solver.max_evaluations}, {"seed", s.solver.seed}};
    j["baseline_objective"] = baseline;
    j["best_objective"] = r.f;
    j["best_feasible"] = r.feasible;
    j["evaluations"] = {{"computed", cached.computed()}, {"reused", cached.reused()}};
    nlohmann::json best = nlohmann::json::object();
    for (std::size_t i = 0; i < values.size(); ++i) best[s.setup->space.variables()[i].name] = values[i];
    j["best_design"] = best;
    // The best design's own numbers per scenario, as `truckopt simulate best.yaml` gives
    // them for the first scenario: its outcome, as evaluated (the solvers return a point
    // they evaluated, so this is the database's record, not a new run).
    const std::optional<Evaluation> recorded = db->find(r.x);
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
    dir.write("summary.json", j.dump(2) + "\n");
    dir.write("history.csv", progress.history_csv());
    dir.write("before_after.csv", before_after_csv(s, s.setup->space.apply(s.setup->base, r.x)));
    if (!a.no_figures) dir.draw(kPlots, {"convergence.png", "before_after.png"});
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
