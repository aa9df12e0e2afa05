#include "cli/failure.hpp"
#include "cli/pareto_command.hpp"
#include "cli/progress.hpp"
#include "cli/study_run.hpp"

#include <chrono>
#include <iostream>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "input/case_reader.hpp"
#include "output/evaluation_db.hpp"
#include "mpi_evaluation.hpp"
#include "pagmo_solver.hpp"
#include "parallel.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "input/study.hpp"

namespace truckopt {
namespace {

// A compared car's outcome in one line for summary.json: each scenario's status, wear
// work and peak flange force, then the critical speed and the sustained L/V where computed.
std::string outcome_text(const Study& s, const Outcome& o) {
  std::string text;
  for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
    const ScenarioOutcome& r = o.scenarios[i];
    text += (i ? "; " : "") + s.setup->scenarios[i].name + ": " +
            (r.status == RunStatus::ok ? std::string("ok") : r.message) + ", wear work " +
            std::to_string(r.total_wear_work) + " J, peak flange force " + std::to_string(r.peak_flange_force) + " N";
  }
  if (o.critical_speed) text += "; critical speed " + std::to_string(o.critical_speed->speed) + " m/s";
  if (o.sustained_l_over_v) text += "; sustained L/V " + std::to_string(*o.sustained_l_over_v);
  return text;
}

nlohmann::json objectives_json(const Study& s, const std::vector<double>& f) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < s.setup->objectives.size(); ++k)
    j[column_name(s.setup->objectives[k])] = reported(s.setup->objectives[k], f[k]);
  return j;
}

nlohmann::json design_json(const Study& s, const std::vector<double>& unit, const std::vector<double>& f) {
  nlohmann::json values = nlohmann::json::object();
  const std::vector<double> v = s.setup->space.values(unit);
  for (std::size_t i = 0; i < v.size(); ++i) values[s.setup->space.variables()[i].name] = v[i];
  return {{"design", values}, {"objectives", objectives_json(s, f)}};
}

// Named points (base design, compared cars, knee, extremes) in the first two objectives,
// for the front plot.
std::string points_header(const Study& s) {
  return "design," + column_name(s.setup->objectives[0]) + "," + column_name(s.setup->objectives[1]) + "\n";
}
std::string point_row(const Study& s, const std::string& name, const std::vector<double>& f) {
  return fmt::format("{},{:.10g},{:.10g}\n", name, reported(s.setup->objectives[0], f[0]),
                     reported(s.setup->objectives[1], f[1]));
}

// A design variable's column: its name and SI unit, as the other columns carry theirs
// ("k_S_N_per_m", "k_B_Nm").
std::string design_column(const DesignVariable& v) {
  const std::string si = v.parameter ? si_unit(v.parameter->dimension) : "";
  std::string suffix;
  for (char c : si) suffix += c == '/' ? std::string("_per_") : c == '*' || c == '^' ? std::string() : std::string(1, c);
  return suffix.empty() ? v.name : v.name + "_" + suffix;
}

std::string front_csv(const Study& s, const ParetoFront& front) {
  std::string out;
  for (const DesignVariable& v : s.setup->space.variables()) out += design_column(v) + ",";
  for (std::size_t k = 0; k < s.setup->objectives.size(); ++k)
    out += column_name(s.setup->objectives[k]) + (k + 1 < s.setup->objectives.size() ? "," : "\n");
  std::vector<std::size_t> order(front.f.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return front.f[a] < front.f[b]; });
  for (std::size_t i : order) {
    for (double v : s.setup->space.values(front.x[i])) out += fmt::format("{:.10g},", v);
    for (std::size_t k = 0; k < front.f[i].size(); ++k)
      out += fmt::format("{:.10g}{}", reported(s.setup->objectives[k], front.f[i][k]),
                         k + 1 < front.f[i].size() ? "," : "\n");
  }
  return out;
}

// How a curving objective combines its scenarios, for its axis.
std::string combined(const CurvingProblemSetup& setup) {
  const std::size_t n = setup.scenarios.size();
  if (n == 1) return "";
  switch (setup.aggregate) {
    case Aggregate::weighted_sum: return fmt::format("weighted sum over {} scenarios; ", n);
    case Aggregate::mean: return fmt::format("mean over {} scenarios; ", n);
    case Aggregate::worst_case: return fmt::format("worst of {} scenarios; ", n);
    case Aggregate::percentile: return fmt::format("{:g}th percentile of {} scenarios; ", setup.percentile, n);
    case Aggregate::ks: return fmt::format("smooth maximum of {} scenarios; ", n);
  }
  return "";
}

// The first two objectives against each other, the baseline and the named designs marked.
// A curving axis says what its number is: each scenario's metric divided by the base
// design's, combined over the scenarios, so the base design scores the sum of the weights
// (2 for two scenarios summed), not 1.
std::string plot_script(const Study& s, const std::vector<double>& baseline, const std::string& named_labels) {
  const auto& o = s.setup->objectives;
  auto label = [&](std::size_t k) {
    const TradeoffObjective t = o[k];
    if (t == TradeoffObjective::critical_speed) return std::string("critical speed (m/s)");
    return fmt::format("{} relative to the base design\\n({}the base design scores {:.3g})",
                       t == TradeoffObjective::wear_work ? "wear work" : "peak flange force", combined(*s.setup),
                       reported(t, baseline[k]));
  };
  const std::size_t nv = s.setup->space.size();
  const std::size_t cx = nv + 1, cy = nv + 2;  // gnuplot columns of the first two objectives
  // Left: the front among the base design and the compared cars; right: the front alone,
  // whose spread may be small beside them.
  return fmt::format(R"(set terminal pngcairo size 1300,560 noenhanced
set datafile separator ','
set grid
set output 'front.png.part'
set format x '%.6g'
set format y '%.6g'
set multiplot layout 1,2 title "{0}"
set xlabel "{1}"
set ylabel "{2}"
set key below
set offsets graph 0.08, graph 0.08, graph 0.12, graph 0.12
plot 'front.csv' every ::1 using {3}:{4} with points pt 7 ps 0.8 title 'non-dominated designs', \
     'baseline.csv' every ::1 using 2:3 with points pt 5 ps 1.8 lc rgb 'red' title 'base design', \
     'marked.csv' every ::1 using 2:3 with points pt 9 ps 2 lc rgb 'black' title 'compared cars', \
     '' every ::1 using 2:3:1 with labels center offset 0,1.1 notitle
set title 'the front'
set offsets graph 0.08, graph 0.08, graph 0.1, graph 0.05
{5}plot 'front.csv' every ::1 using {3}:{4} with linespoints pt 7 ps 0.8 lw 1 title 'non-dominated designs', \
     'named.csv' every ::1 using 2:3 with points pt 6 ps 2.5 lw 2 lc rgb 'black' title 'knee and extremes'
unset label
unset multiplot
unset output
set terminal pngcairo size 900,540 noenhanced
set output 'hypervolume.png.part'
set title 'hypervolume of the front against the reference point'
set xlabel 'generation'
set ylabel 'hypervolume'
unset key
plot 'generations.csv' every ::1 using 1:3 with linespoints pt 7 ps 0.6 lw 2
unset output
)",
                     s.name, label(0), label(1), cx, cy, named_labels);
}

// The named designs' labels on the front alone, each running inward from the front's ends
// (left-aligned in the first third of its first objective's span, right-aligned in the
// last) so that the end ones stay inside the panel. They are set as labels, not plotted
// from named.csv by thirds: gnuplot 5.4 crashes on a `with labels` plot none of whose
// points is defined, as two of the thirds were on a front of one design.
std::string named_labels(const Study& s, const ParetoFront& front,
                         const std::vector<std::pair<std::string, std::size_t>>& named) {
  const TradeoffObjective ox = s.setup->objectives[0], oy = s.setup->objectives[1];
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::vector<double>& f : front.f) {
    lo = std::min(lo, reported(ox, f[0]));
    hi = std::max(hi, reported(ox, f[0]));
  }
  const double third = (hi - lo) / 3.0;
  std::string out;
  for (const auto& [name, i] : named) {
    const double x = reported(ox, front.f[i][0]), y = reported(oy, front.f[i][1]);
    const char* place = x < lo + third ? "left offset -1,1.5" : x > hi - third ? "right offset 1,1.5" : "center offset 0,1.5";
    std::string text;
    for (char c : name) text += c == '"' ? std::string("\\\"") : std::string(1, c);
    out += fmt::format("set label \"{}\" at first {:.10g}, first {:.10g} {}\n", text, x, y, place);
  }
  return out;
}

}  // namespace

int run_pareto(const ParetoArgs& a) {
  if (MpiSession::rank() != 0) return serve_study(a.study, a.overrides, StudyKind::pareto);
  Study s;
  try {
    s = read_study(a.study, a.overrides, StudyKind::pareto);
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const StudyRun run(s, "pareto", a);  // from here on, leaving releases the other ranks
    const RunDirectory& dir = run.dir;
    const CachedProblem& cached = run.cached;
    const std::vector<double> baseline = cached.fitness(s.setup->space.baseline_unit());

    nlohmann::json marked = nlohmann::json::array();
    std::string marked_csv = points_header(s);
    for (const auto& [name, car] : s.marked) {
      Outcome outcome;
      const std::vector<double> f = run.problem->vehicle_fitness(car, outcome);
      marked.push_back({{"name", name}, {"objectives", objectives_json(s, f)}, {"details", outcome_text(s, outcome)}});
      marked_csv += point_row(s, name, f);
    }

    std::string generations = "generation,evaluations,hypervolume\n";
    const ParetoFront front = pareto_front(cached, s.pareto, s.reference, [&](unsigned g, double hv, long n) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cerr << fmt::format("truckopt: generation {}/{}: hypervolume {:.6g}, {} evaluations, {:.1f} s{}\n", g,
                               s.pareto.generations, hv, n, t, time_left(g, s.pareto.generations, t));
      generations += fmt::format("{},{},{:.10g}\n", g, n, hv);
    });
    if (front.f.empty()) throw std::runtime_error("pareto: no design was evaluated");

    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name;
    j["algorithm"] = {{"name", to_string(s.pareto.algorithm)}, {"population", s.pareto.population},
                      {"generations", s.pareto.generations}, {"seed", s.pareto.seed},
                      {"constraint_penalty", s.pareto.penalty}};
    j["reference_point"] = objectives_json(s, s.reference);
    j["hypervolume"] = front.hypervolume.back();
    j["hypervolume_per_generation"] = front.hypervolume;
    j["hypervolume_units"] = "of the minimised objectives: -critical speed in m/s, curving metrics / baseline";
    j["evaluations"] = {{"asked", front.evaluations}, {"computed", cached.computed()},
                        {"reused", cached.reused()}, {"mpi_ranks", MpiSession::size()},
                        {"threads_per_rank", usable_threads(s.setup->threads)}};
    j["front_size"] = front.f.size();
    j["marked"] = marked;
    j["baseline"] = design_json(s, s.setup->space.baseline_unit(), baseline);
    const std::size_t kn = knee(front.f);
    j["knee"] = design_json(s, front.x[kn], front.f[kn]);
    dir.write("knee.yaml", design_yaml(s, s.setup->space.values(front.x[kn]),
                                       "The knee of the front of study '" + s.name + "' on its first scenario.",
                                       dir.path()));
    // The knee and the extremes, a design that is two of them labelled once with both names.
    std::vector<std::pair<std::string, std::size_t>> named_points{{"knee", kn}};
    nlohmann::json extremes = nlohmann::json::object();
    for (std::size_t k = 0; k < s.setup->objectives.size(); ++k) {
      const std::string name = "best_" + to_string(s.setup->objectives[k]);
      const std::size_t i = extreme(front.f, k);
      extremes[name] = design_json(s, front.x[i], front.f[i]);
      dir.write(name + ".yaml", design_yaml(s, s.setup->space.values(front.x[i]),
                                            "The design of the front of study '" + s.name + "' with the " +
                                                (s.setup->objectives[k] == TradeoffObjective::critical_speed
                                                     ? std::string("highest critical speed")
                                                     : "lowest " + to_string(s.setup->objectives[k])) +
                                                ", on its first scenario.",
                                            dir.path()));
      const std::string label = s.setup->objectives[k] == TradeoffObjective::critical_speed
                                    ? std::string("highest critical speed")
                                    : "lowest " + std::string(s.setup->objectives[k] == TradeoffObjective::wear_work
                                                                  ? "wear work"
                                                                  : "peak flange force");
      auto same = std::find_if(named_points.begin(), named_points.end(), [&](const auto& p) { return p.second == i; });
      if (same != named_points.end()) same->first += " = " + label;
      else named_points.push_back({label, i});
    }
    std::string named = points_header(s);
    for (const auto& [label, i] : named_points) named += point_row(s, label, front.f[i]);
    j["extremes"] = extremes;
    j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    dir.write("front.csv", front_csv(s, front));
    dir.write("generations.csv", generations);
    dir.write("named.csv", named);
    dir.write("baseline.csv", points_header(s) + point_row(s, "base design", baseline));
    dir.write("marked.csv", marked_csv);
    dir.write("summary.json", j.dump(2) + "\n");
    if (!a.no_figures)
      dir.draw(plot_script(s, baseline, named_labels(s, front, named_points)), {"front.png", "hypervolume.png"});
    write_html_report(dir.path());
    std::cout << fmt::format("{}: {} non-dominated designs, hypervolume {:.6g} ({} evaluations computed, {} reused, "
                             "{} rank(s)); results in {}\n",
                             s.name, front.f.size(), front.hypervolume.back(), cached.computed(), cached.reused(),
                             MpiSession::size(), dir.path());
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
