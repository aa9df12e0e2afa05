#include "cli/sensitivity_command.hpp"

#include <unistd.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/failure.hpp"
#include "cli/progress.hpp"
#include "cli/study_run.hpp"
#include "input/study.hpp"
#include "mpi_evaluation.hpp"
#include "output/csv_text.hpp"
#include "output/evaluation_db.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "sensitivity.hpp"

namespace truckopt {
namespace {

struct Metric {
  std::string name, unit;
  std::function<double(const Outcome&)> value;  // NaN when the design failed there
};

std::vector<Metric> metrics_of(const Study& s, const Outcome& first) {
  std::vector<Metric> m;
  for (std::size_t i = 0; i < s.setup->scenarios.size(); ++i) {
    const std::string sc = s.setup->scenarios[i].name;
    const auto ok = [i](const Outcome& o) { return i < o.scenarios.size() && o.scenarios[i].status == RunStatus::ok; };
    m.push_back({sc + ": wear work", "J", [=](const Outcome& o) { return ok(o) ? o.scenarios[i].total_wear_work : NAN; }});
    m.push_back({sc + ": peak lateral normal force", "N",
                 [=](const Outcome& o) { return ok(o) ? o.scenarios[i].peak_flange_force : NAN; }});
  }
  if (first.critical_speed)
    m.push_back({"critical speed", "m/s", [](const Outcome& o) {
                   return o.critical_speed && o.critical_speed->status != CriticalSpeed::Status::unstable_at_lowest_speed
                              ? o.critical_speed->speed
                              : NAN;
                 }});
  return m;
}

std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string(); }

}  // namespace

int run_sensitivity(const StudyArgs& a) {
  if (MpiSession::rank() != 0) return serve_study(a.study, a.overrides, study_kind(a.study));
  Study s;
  try {
    s = read_study(a.study, a.overrides, study_kind(a.study));
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const SensitivityOptions& o = s.sensitivity;
    const int k = static_cast<int>(s.setup->space.size());
    MorrisDesign morris;
    SobolDesign sobol;
    if (o.method == "morris") morris = morris_design(k, o.trajectories, o.levels, static_cast<std::uint64_t>(o.seed));
    else sobol = saltelli_design(k, o.samples, static_cast<std::uint64_t>(o.seed));
    const std::vector<std::vector<double>>& points = o.method == "morris" ? morris.points : sobol.points;

    const StudyRun run(s, "sensitivity", a);  // from here on, leaving releases the other ranks
    const RunDirectory& dir = run.dir;
    const CachedProblem& cached = run.cached;
    EvaluationProgress log(points.size(), std::cerr, isatty(STDERR_FILENO));
    const std::vector<Evaluation> runs = cached.batch_fitness(
        points,
        [&](std::size_t, const Evaluation& e) { log.evaluation(e.fitness[0], failure_reason(e.outcome, run.scenario_names)); });
    log.finish();

    const std::vector<Metric> metrics = metrics_of(s, runs.front().outcome);
    const auto& vars = s.setup->space.variables();
    std::string csv = o.method == "morris" ? "metric,unit,variable,mu,mu_star,sigma\n"
                                           : "metric,unit,variable,first,first_low95,first_high95,total,total_low95,total_high95\n";
    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name + ": sensitivity";
    j["method"] = o.method;
    j["evaluations"] = {{"designs", points.size()}, {"computed", cached.computed()}, {"reused", cached.reused()}};
    std::string script = "set terminal pngcairo size 900,540 noenhanced\nset datafile separator ','\nset grid\n";
    std::vector<std::string> figures;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      std::vector<double> f;
      std::size_t failed = 0;
      for (const Evaluation& e : runs) {
        f.push_back(metrics[m].value(e.outcome));
        failed += !std::isfinite(f.back());
      }
      nlohmann::json per = nlohmann::json::array();
      std::string block = fmt::format("$m{} << EOD\n", m);
      if (o.method == "morris") {
        const MorrisIndices r = morris_indices(morris, f);
        for (int i = 0; i < k; ++i) {
          csv += fmt::format("{},{},{},{},{},{}\n", csv_field(metrics[m].name), metrics[m].unit, vars[i].name,
                             number(r.mu[i]), number(r.mu_star[i]), number(r.sigma[i]));
          per.push_back({{"variable", vars[i].name}, {"mu", r.mu[i]}, {"mu_star", r.mu_star[i]}, {"sigma", r.sigma[i]}});
          block += fmt::format("{},{},{}\n", number(r.mu_star[i]), number(r.sigma[i]), vars[i].name);
        }
        script += block + "EOD\n" +
                  fmt::format("set output 'morris-{0}.png.part'\nset title '{1}'\nset xlabel 'mu* ({2} per unit "
                              "range)'\nset ylabel 'sigma ({2} per unit range)'\nunset key\nset offsets graph 0.05, "
                              "graph 0.15, graph 0.1, graph 0.05\nplot $m{0} using 1:2 with points pt 7 ps 1.5, "
                              "$m{0} using 1:2:3 with labels offset 1.5,0.6 left\nunset output\n",
                              m, metrics[m].name, metrics[m].unit);
        figures.push_back(fmt::format("morris-{}.png", m));
      } else {
        const SobolIndices r = sobol_indices(sobol, f, o.bootstrap, static_cast<std::uint64_t>(o.seed));
        for (int i = 0; i < k; ++i) {
          csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_field(metrics[m].name), metrics[m].unit, vars[i].name,
                             number(r.first[i]), number(r.first_low[i]), number(r.first_high[i]), number(r.total[i]),
                             number(r.total_low[i]), number(r.total_high[i]));
          per.push_back({{"variable", vars[i].name}, {"first", r.first[i]}, {"first_95", {r.first_low[i], r.first_high[i]}},
                         {"total", r.total[i]}, {"total_95", {r.total_low[i], r.total_high[i]}}});
          block += fmt::format("{},{},{},{},{},{},{},{}\n", i, number(r.first[i]), number(r.first_low[i]),
                               number(r.first_high[i]), number(r.total[i]), number(r.total_low[i]),
                               number(r.total_high[i]), vars[i].name);
        }
        script += block + "EOD\n" +
                  fmt::format("set output 'sobol-{0}.png.part'\nset title '{1}'\nset ylabel 'Sobol index'\nset "
                              "yrange [-0.05:1.05]\nset xrange [-0.5:{2}.5]\nset key below\nset boxwidth 0.35\nset "
                              "style fill solid 0.6\nplot $m{0} using ($1-0.18):2:xtic(8) with boxes title 'first "
                              "order', '' using ($1-0.18):2:3:4 with yerrorbars lc black pt 0 notitle, '' using "
                              "($1+0.18):5 with boxes title 'total', '' using ($1+0.18):5:6:7 with yerrorbars lc black "
                              "pt 0 title '95 % interval (bootstrap)'\nunset output\nset yrange [*:*]\nset xrange "
                              "[*:*]\n",
                              m, metrics[m].name, k - 1);
        figures.push_back(fmt::format("sobol-{}.png", m));
      }
      j["metrics"].push_back({{"metric", metrics[m].name}, {"unit", metrics[m].unit}, {"failed_designs", failed},
                              {"indices", per}});
    }
    dir.write("sensitivity.csv", csv);
    dir.write("summary.json", j.dump(2) + "\n");
    if (!a.no_figures) dir.draw(script, figures);
    write_html_report(dir.path());
    std::cout << fmt::format("{}: {} sensitivity of {} metrics to {} variables ({} designs, {} computed); results in {}\n",
                             s.name, o.method, metrics.size(), k, points.size(), cached.computed(), dir.path());
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
