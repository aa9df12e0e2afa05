#include "cli/calibrate_command.hpp"
#include "cli/failure.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "calibration.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "input/input_limits.hpp"
#include "input/case_source.hpp"
#include "input/format_keys.hpp"
#include "input/study.hpp"
#include "input/trace_io.hpp"

namespace truckopt {
namespace {

struct CalibrationStudy {
  std::string name;
  YAML::Node base;
  std::string base_source;
  std::string folder;  // the study file's
  VehicleParams car;
  std::vector<DesignVariable> parameters;
  std::vector<double> start;
  std::vector<std::optional<double>> truth;  // known values of a synthetic study
  std::vector<CalibrationTarget> targets;
  std::vector<std::string> first_sets;
  CalibrationOptions options;
};

// A channel's RMS: the default sigma when neither the trace nor the study gives one.
double rms(const std::vector<double>& v) {
  double ss = 0.0;
  for (double x : v) ss += x * x;
  return std::sqrt(ss / static_cast<double>(v.size()));
}

CalibrationStudy read_calibration(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root_node = load_yaml_file(path);
  for (const std::string& o : overrides) apply_override(root_node, o, path);
  Section root(root_node, "", path);
  root.expect(format_section_keys("calibration", ""));  // the first unknown key is the error
  CalibrationStudy s;
  s.name = root.text_or("name", "calibration");
  const CaseDocument base = load_case_document(root.text("base"), case_directory(path));
  s.base_source = base.source;
  s.base = base.root;
  s.folder = case_directory(path);
  ContactTableCache contacts;  // the scenarios mostly share the base case's contact
  s.car = read_case(YAML::Clone(s.base), s.base_source, &contacts).vehicle;

  const YAML::Node list = root.raw("parameters");
  if (!list.IsSequence() || list.size() == 0) root.fail("parameters", list, "expected a list of parameters");
  std::vector<std::string> names, paths;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section v(list[i], "parameters[" + std::to_string(i) + "]", path);
    v.expect(format_section_keys("calibration", "parameters[]"));
    DesignVariable dv = read_design_variable(v, s.car, "linear");
    refuse_duplicate(v, "path", dv.path, paths, "parameter path");
    refuse_duplicate(v, "name", dv.name, names, "parameter");
    if (!v.has("scale")) dv.log_scale = dv.lower > 0;  // positive: in log space, so probes cannot cross zero
    std::string why;
    if (!dv.IsValid(&why)) v.fail("lower", v.raw("lower"), why);
    const double start = v.quantity_or("start", dv.parameter->dimension, Bound::any, dv.baseline);
    if (start < dv.lower || start > dv.upper) v.fail("start", v.raw("start"), "outside [lower, upper]");
    s.truth.push_back(v.optional_quantity("truth", dv.parameter->dimension, Bound::any));
    v.finish();
    s.parameters.push_back(dv);
    s.start.push_back(start);
  }

  const std::filesystem::path here = std::filesystem::path(path).parent_path();
  const YAML::Node scenarios = root.raw("scenarios");
  if (!scenarios.IsSequence() || scenarios.size() == 0)
    root.fail("scenarios", scenarios, "expected a list of scenarios, each with a trace");
  std::vector<std::string> scenario_names;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    Section sc(scenarios[i], "scenarios[" + std::to_string(i) + "]", path);
    sc.expect(format_section_keys("calibration", "scenarios[]"));
    std::vector<std::string> sets;
    const CurveEntryCase c = read_scenario_case(sc, s.base, s.base_source, path, sets, &contacts);
    if (i == 0) s.first_sets = sets;
    CalibrationTarget t;
    t.scenario = make_scenario(sc.text_or("name", "scenario " + std::to_string(i + 1)), c);
    refuse_duplicate(sc, "name", t.scenario.name, scenario_names, "scenario");
    const std::string file = sc.text("trace");
    const ReferenceTrace trace = read_trace((here / file).lexically_normal().string());
    // The model answers only within its run: a later reference time would be compared with
    // the last sample held, silently.
    if (!trace.by_distance && trace.abscissa.back() > c.simulation.duration * (1 + 1e-9))
      sc.fail("trace", sc.raw("trace"),
              fmt::format("{}: times up to {:.6g} s, beyond the run's duration of {:.6g} s (run.duration); "
                          "expected times from 0 to {:.6g} s",
                          trace.source, trace.abscissa.back(), c.simulation.duration, c.simulation.duration));
    t.by_distance = trace.by_distance;
    t.abscissa = trace.abscissa;
    t.values = trace.values;
    std::optional<Section> sigmas;
    if (sc.has("sigma")) sigmas.emplace(sc.child("sigma"));
    for (std::size_t k = 0; k < trace.channels.size(); ++k) {
      t.channels.push_back(find_channel(trace.channels[k]));
      const Dimension d = channel_dimension(t.channels.back()->unit);
      double sigma = trace.sigma[k].value_or(rms(trace.values[k]));
      if (sigmas && sigmas->has(trace.channels[k])) sigma = sigmas->quantity(trace.channels[k], d, kSigmaDomain);
      if (!(sigma > 0)) sc.fail("trace", sc.raw("trace"), "channel '" + trace.channels[k] + "' is zero throughout: give its sigma");
      t.sigma.push_back(sigma);
    }
    if (sigmas) sigmas->finish();
    sc.finish();
    s.targets.push_back(std::move(t));
  }

  if (root.has("fit")) {
    Section f = root.child("fit");
    f.expect(format_section_keys("calibration", "fit"));
    const std::string loss = f.text_or("loss", "huber");
    if (loss == "none") s.options.loss = RobustLoss::none;
    else if (loss == "huber") s.options.loss = RobustLoss::huber;
    else if (loss == "cauchy") s.options.loss = RobustLoss::cauchy;
    else f.fail("loss", f.raw("loss"), "expected none, huber or cauchy");
    s.options.loss_scale = f.quantity_or("loss_scale", dim::none, Bound::positive, s.options.loss_scale);
    s.options.max_iterations = f.whole_number_or("max_iterations", 1, kMaxIterations, s.options.max_iterations);
    s.options.relative_step = f.quantity_or("relative_step", dim::none, Bound::positive, s.options.relative_step);
    s.options.undetermined_factor = f.quantity_or("undetermined_factor", dim::none, Bound::positive, s.options.undetermined_factor);
    f.finish();
  }
  s.options.threads = root.whole_number_or("threads", 1, kMaxThreads, 1);
  root.finish();
  return s;
}

std::string fit_csv(const CalibrationTarget& t, const std::vector<std::vector<double>>& initial,
                    const std::vector<std::vector<double>>& fitted) {
  std::string out = t.by_distance ? "distance_m" : "time_s";
  for (const Channel* c : t.channels)
    out += "," + c->column("reference") + "," + c->column("initial") + "," + c->column("fitted");
  out += "\n";
  for (std::size_t i = 0; i < t.abscissa.size(); ++i) {
    out += fmt::format("{:.6f}", t.abscissa[i]);
    for (std::size_t c = 0; c < t.channels.size(); ++c)
      out += fmt::format(",{:.9e},{:.9e},{:.9e}", t.values[c][i], initial[c][i], fitted[c][i]);
    out += "\n";
  }
  return out;
}

// One figure per scenario: each channel, reference points against the starting and the
// fitted model.
std::string plot_script(const std::vector<CalibrationTarget>& targets) {
  std::string s = "set datafile separator ','\nset grid\nset key outside right\n";
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const CalibrationTarget& t = targets[k];
    s += fmt::format("set terminal pngcairo size 1000,{} noenhanced\nset output 'fit-{}.png.part'\n",
                     260 * t.channels.size() + 60, k + 1);
    s += fmt::format("set multiplot layout {},1 title \"{}\"\n", t.channels.size(), t.scenario.name);
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
      const int col = 2 + 3 * static_cast<int>(c);
      s += fmt::format("set xlabel '{}'\nset ylabel '{} ({})'\n", t.by_distance ? "distance (m)" : "time (s)",
                       t.channels[c]->name, t.channels[c]->unit.empty() ? "-" : t.channels[c]->unit);
      s += fmt::format("plot 'fit-{0}.csv' every ::1 using 1:{1} with points pt 7 ps 0.3 lc rgb 'gray40' title 'reference', "
                       "'' every ::1 using 1:{2} with lines lw 1.5 dt 2 lc rgb 'blue' title 'start', "
                       "'' every ::1 using 1:{3} with lines lw 2 lc rgb 'red' title 'fitted'\n",
                       k + 1, col, col + 1, col + 2);
    }
    s += "unset multiplot\nunset output\n";
  }
  return s;
}

}  // namespace

int run_calibrate(const CalibrateArgs& a) {
  CalibrationStudy s;
  try {
    s = read_calibration(a.study, a.overrides);
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const DesignSpace space(s.parameters);
    const CalibrationResult r = calibrate(s.car, space, s.targets, s.start, s.options);
    std::vector<double> fitted;
    for (const FittedParameter& p : r.parameters) fitted.push_back(p.fitted);

    RunDirectory dir(a.out, "calibrate");
    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name;
    nlohmann::json params = nlohmann::json::array();
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
      const FittedParameter& p = r.parameters[i];
      nlohmann::json q = {{"name", p.name}, {"path", s.parameters[i].path},
                          {"unit", describe(s.parameters[i].parameter->dimension)},
                          {"initial", p.initial}, {"fitted", p.fitted}, {"fitted_in", p.log_scale ? "log" : "linear"},
                          {"determined", p.determined}};
      q["standard_error"] = p.standard_error ? nlohmann::json(*p.standard_error) : nlohmann::json(nullptr);
      q["standard_error_is"] = p.log_scale ? "of ln(value): relative" : "absolute, SI";
      q["interval95"] = p.lower95 ? nlohmann::json::array({*p.lower95, *p.upper95}) : nlohmann::json(nullptr);
      if (!p.determined) q["why_undetermined"] = p.why_undetermined;
      if (s.truth[i]) {
        q["truth"] = *s.truth[i];
        q["truth_inside_interval95"] =
            p.lower95 ? nlohmann::json(*p.lower95 <= *s.truth[i] && *s.truth[i] <= *p.upper95) : nlohmann::json(nullptr);
      }
      params.push_back(q);
    }
    j["parameters"] = params;
    nlohmann::json corr = nlohmann::json::array();
    for (const auto& row : r.correlation) {
      nlohmann::json jr = nlohmann::json::array();
      for (double v : row) jr.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
      corr.push_back(jr);
    }
    j["correlation"] = corr;
    j["initial_cost"] = r.initial_cost;
    j["final_cost"] = r.final_cost;
    j["residual_variance"] = r.residual_variance;
    j["residuals"] = r.residuals;
    j["iterations"] = r.iterations;
    j["converged"] = r.converged;
    j["termination"] = r.termination;
    j["warnings"] = r.warnings;
    j["options"] = {{"loss", s.options.loss == RobustLoss::huber ? "huber" : s.options.loss == RobustLoss::cauchy ? "cauchy" : "none"},
                    {"loss_scale_sigmas", s.options.loss_scale}, {"relative_step", s.options.relative_step},
                    {"max_iterations", s.options.max_iterations}, {"threads", s.options.threads}};
    dir.write("ceres_report.txt", r.report);
    dir.write("calibrated.yaml", case_yaml(s.base, s.base_source, s.first_sets, s.folder, space, fitted,
                                           "The vehicle of calibration '" + s.name + "' with its fitted values.",
                                           dir.path()));
    for (std::size_t k = 0; k < s.targets.size(); ++k) {
      const auto initial = simulated_channels(space.with_values(s.car, s.start), s.targets[k]);
      const auto best = simulated_channels(space.with_values(s.car, fitted), s.targets[k]);
      dir.write(fmt::format("fit-{}.csv", k + 1), fit_csv(s.targets[k], initial, best));
    }
    dir.write("fit.json", j.dump(2) + "\n");
    if (!a.no_figures) {
      std::vector<std::string> figures;
      for (std::size_t k = 0; k < s.targets.size(); ++k) figures.push_back(fmt::format("fit-{}.png", k + 1));
      dir.draw(plot_script(s.targets), figures);
    }
    std::cout << fmt::format("{}: cost {:.6g} -> {:.6g} in {} iterations ({})\n", s.name, r.initial_cost, r.final_cost,
                             r.iterations, r.converged ? "converged" : r.termination);
    for (const FittedParameter& p : r.parameters)
      std::cout << (p.determined ? fmt::format("  {}: {:.6g} -> {:.6g}, 95 % [{:.6g}, {:.6g}]\n", p.name, p.initial,
                                               p.fitted, *p.lower95, *p.upper95)
                                 : fmt::format("  {}: {:.6g} -> {:.6g}, UNDETERMINED ({})\n", p.name, p.initial,
                                               p.fitted, p.why_undetermined));
    for (const std::string& w : r.warnings) std::cerr << "truckopt: warning: " << w << "\n";
    write_html_report(dir.path());
    std::cout << "  results in " << dir.path() << "\n";
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
