#include "cli/sweep_command.hpp"
#include "cli/sweep_plots.hpp"
#include "output/csv_text.hpp"
#include "cli/progress.hpp"
#include "input/format_keys.hpp"
#include "cli/failure.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "input/input_limits.hpp"
#include "input/case_source.hpp"
#include "input/catalog.hpp"
#include "channels.hpp"
#include "input/case_reader.hpp"
#include "input/case_writer.hpp"
#include "curving.hpp"
#include "curving_metrics.hpp"
#include "parallel.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"
#include "analysis/simulation.hpp"
#include "input/study.hpp"
#include "input/yaml_section.hpp"

namespace truckopt {

std::string SweepPoint::label() const {
  std::string s;
  for (const auto& [key, value] : settings) {
    const auto dot = key.rfind('.');
    s += (s.empty() ? "" : "; ") + (dot == std::string::npos ? key : key.substr(dot + 1)) + "=" + value;
  }
  return s.empty() ? "base" : s;
}

namespace {

// A catalog name, or a case file in the sweep file's folder.
bool case_exists(const std::string& name, const std::string& sweep_file) {
  return is_catalog_name(name) || std::filesystem::is_regular_file(resolve_path(case_directory(sweep_file), name));
}

std::string catalog_names() {
  std::string n;
  for (const CatalogEntry& e : catalog()) n += std::string(n.empty() ? "" : ", ") + e.name;
  return n;
}

// Values of one swept key: a list, or {from, to, count, unit}.
std::vector<std::string> read_values(Section& grid, const std::string& key) {
  const YAML::Node v = grid.raw(key);
  std::vector<std::string> out;
  if (v.IsSequence()) {
    for (const YAML::Node& x : v) {
      if (!x.IsScalar()) grid.fail(key, x, "expected a list of values");
      out.push_back(x.Scalar());
    }
  } else if (v.IsMap()) {
    Section r(v, grid.full(key), grid.source());
    r.expect(format_section_keys("sweep", "values"));
    const double from = r.quantity("from", dim::none, Bound::any);
    const double to = r.quantity("to", dim::none, Bound::any);
    if (!r.has("count")) r.fail("count", v, "missing");
    const int n = r.whole_number_or("count", 2, 1000, 0);
    const std::string unit = r.text_or("unit", "");
    r.finish();
    for (int k = 0; k < n; ++k) {
      const double x = from + (to - from) * k / (n - 1);
      out.push_back(fmt::format("{:.6g}", x) + (unit.empty() ? "" : " " + unit));
    }
  } else {
    grid.fail(key, v, "expected a list of values or {from, to, count, unit}");
  }
  if (out.empty()) grid.fail(key, v, "expected at least one value");
  return out;
}

// A name or a list of names under `key`, each one `known` accepts.
template <class Known>
std::vector<std::string> names(Section& section, const std::string& key, Known known, const std::string& what) {
  const YAML::Node v = section.raw(key);
  std::vector<YAML::Node> nodes;
  if (v.IsSequence())
    for (const YAML::Node& c : v) nodes.push_back(c);
  else
    nodes.push_back(v);
  std::vector<std::string> out;
  for (const YAML::Node& c : nodes) {
    if (!c.IsScalar() || !known(c.Scalar())) section.fail(key, c, what);
    out.push_back(c.Scalar());
  }
  return out;
}

bool listed(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// The leading number of a value as written ("150 ft" -> 150), if it has one.
struct PointResult {
  RunStatus status = RunStatus::ok;
  std::string message;
  CurvingSummary curving;
  std::vector<Observation> kept;  // samples, when time histories are kept
  double sim_time = 0.0, wall_time = 0.0;
};


}  // namespace


std::optional<double> leading_number(const std::string& text) {
  std::istringstream in(text);
  double x;
  if (in >> x) return x;
  return std::nullopt;
}

Sweep read_sweep(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node doc = load_yaml_file(path);
  for (const std::string& o : overrides) apply_override(doc, o, path);
  Section root(doc, "", path);
  root.expect(format_section_keys("sweep", ""));  // the first unknown key is the error
  Sweep s;
  s.source = path;
  s.name = root.text("name");
  s.base = root.text_or("base", "baseline");
  if (root.has("base") && !case_exists(s.base, path))
    root.fail("base", doc["base"], "expected a catalog case (" + catalog_names() + ") or a case file");
  if (root.has("set")) {
    const YAML::Node set = root.raw("set");
    if (!set.IsMap()) root.fail("set", set, "expected a mapping of key: value");
    const Section keys(set, root.full("set"), root.source());  // refuses a key that is not plain text
    for (const auto& kv : set) {
      if (!kv.second.IsScalar()) root.fail("set", kv.second, "expected a value");
      s.fixed.push_back(kv.first.as<std::string>() + "=" + kv.second.Scalar());
      s.written_at[kv.first.Scalar()] = where(path, kv.second) + ": key 'set." + kv.first.Scalar() + "'";
    }
  }
  const bool grid = root.has("grid"), list = root.has("list");
  if (grid == list) throw ConfigError(where(path, doc) + ": expected one of 'grid' or 'list'");
  Section values = root.child(grid ? "grid" : "list");
  std::vector<std::vector<std::string>> columns;
  for (const std::string& key : values.keys()) {
    s.keys.push_back(key);
    s.written_at[key] = where(path, doc[grid ? "grid" : "list"][key]) + ": key '" + values.full(key) + "'";
    columns.push_back(read_values(values, key));
    if (key == "base")
      for (std::size_t i = 0; i < columns.back().size(); ++i)
        if (!case_exists(columns.back()[i], path))
          values.fail(key, doc[grid ? "grid" : "list"][key][i],
                      "expected a catalog case (" + catalog_names() + ") or a case file");
  }
  if (s.keys.empty()) root.fail(grid ? "grid" : "list", doc[grid ? "grid" : "list"], "expected at least one key");
  // The number of points is known before any is made: refuse a sweep past the limit here
  // (a grid of four 1000-value ranges is 10^12 points).
  {
    double points = grid ? 1.0 : static_cast<double>(columns[0].size());
    if (grid)
      for (const auto& column : columns) points *= static_cast<double>(column.size());
    if (points > static_cast<double>(kMaxSweepPoints))
      root.fail(grid ? "grid" : "list", doc[grid ? "grid" : "list"],
                fmt::format("{:.3g} points, more than the limit of {} a study (a fixed limit: split the sweep into "
                            "several studies)",
                            points, kMaxSweepPoints));
  }
  if (grid) {
    std::vector<std::size_t> at(columns.size(), 0);
    for (;;) {
      SweepPoint p;
      for (std::size_t k = 0; k < columns.size(); ++k) p.settings.push_back({s.keys[k], columns[k][at[k]]});
      s.points.push_back(p);
      std::size_t k = columns.size();
      while (k-- > 0) {
        if (++at[k] < columns[k].size()) break;
        at[k] = 0;
      }
      if (k == static_cast<std::size_t>(-1)) break;
    }
  } else {
    for (std::size_t k = 1; k < columns.size(); ++k)
      if (columns[k].size() != columns[0].size())
        values.fail(s.keys[k], doc["list"][s.keys[k]],
                    fmt::format("expected {} values, as many as '{}' has", columns[0].size(), s.keys[0]));
    for (std::size_t i = 0; i < columns[0].size(); ++i) {
      SweepPoint p;
      for (std::size_t k = 0; k < columns.size(); ++k) p.settings.push_back({s.keys[k], columns[k][i]});
      s.points.push_back(p);
    }
  }
  if (root.has("keep"))
    s.keep = names(root, "keep", [](const std::string& c) { return find_channel(c) != nullptr; },
                   "unknown channel (known: " + channel_names() + ")");
  if (root.has("plots")) {
    const YAML::Node plots = root.raw("plots");
    if (!plots.IsSequence()) root.fail("plots", plots, "expected a list of plots");
    for (std::size_t i = 0; i < plots.size(); ++i) {
      Section p(plots[i], fmt::format("plots[{}]", i), path);
      p.expect(format_section_keys("sweep", "plots[]"));
      SweepPlot plot;
      if (p.has("history")) {
        plot.history = names(p, "history", [&](const std::string& c) { return listed(s.keep, c); },
                             "expected a channel listed under 'keep'");
      } else if (p.has("loop")) {
        plot.loop = names(p, "loop", [&](const std::string& c) { return listed(s.keep, c); },
                          "expected a channel listed under 'keep'");
        if (plot.loop.size() != 2) p.fail("loop", plots[i]["loop"], "expected two channels: x, then y");
      } else {
        plot.x = p.text("x");
        if (!listed(s.keys, plot.x)) p.fail("x", plots[i]["x"], "expected a swept key");
        plot.y = names(p, "y", [](const std::string& c) { return listed(curving_metric_columns(), c); },
                       "unknown metric (e.g. ws1_peak_flange_force_N, total_wear_work_J)");
      }
      p.finish();
      s.plots.push_back(plot);
    }
  }
  s.threads = root.whole_number_or("threads", 1, kMaxThreads, 1);
  root.finish();
  return s;
}

namespace {

// Every point's case, read before anything runs so that a bad value stops the study.
std::vector<CurveEntryCase> point_cases(const Sweep& s) {
  std::vector<CurveEntryCase> cases;
  ContactTableCache contacts;  // most points share a contact
  for (const SweepPoint& p : s.points) {
    std::string base = s.base;
    for (const auto& [key, value] : p.settings)
      if (key == "base") base = value;
    const std::string folder = case_directory(s.source);  // where the sweep's paths start
    const CaseDocument base_doc = load_case_document(base, folder);
    YAML::Node doc = YAML::Clone(base_doc.root);
    const std::string source = s.source + " [" + p.label() + "]";
    const auto set = [&](const std::string& key, const std::string& value) {
      apply_override(doc, key + "=" + value, source);
      anchor_override_paths(doc, key, folder);
    };
    for (const std::string& o : s.fixed) set(o.substr(0, o.find('=')), o.substr(o.find('=') + 1));
    for (const auto& [key, value] : p.settings)
      if (key != "base") set(key, value);
    try {
      cases.push_back(read_case_in(doc, source, case_directory(base_doc.source), &contacts));
    } catch (const ConfigError& e) {
      const auto at = s.written_at.find(e.key());  // a value the study set or swept
      if (at == s.written_at.end()) throw;
      throw ConfigError(at->second + " (point " + p.label() + "): " + e.reason(), e.key(), e.reason());
    }
  }
  return cases;
}

std::string points_csv(const Sweep& s, const std::vector<PointResult>& results) {
  std::string out = "point";
  for (const std::string& k : s.keys) out += "," + csv_field(k) + "," + csv_field(k + " (number)");
  out += ",status";
  for (const std::string& m : curving_metric_columns()) out += "," + m;
  out += "\n";
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    out += std::to_string(i + 1);
    for (const auto& [key, value] : s.points[i].settings) {
      const auto x = leading_number(value);
      out += "," + csv_field(value) + "," + (x ? fmt::format("{:.10g}", *x) : std::string());
    }
    const PointResult& r = results[i];
    out += "," + std::string(r.status == RunStatus::ok ? "ok" : to_string(r.status));
    for (const CurvingMetricColumn& m : curving_metrics())
      out += fmt::format(",{:.10g}", m.value(r.curving));
    out += "\n";
  }
  return out;
}

// One kept channel of every point on a common time grid (empty past a point's end).
std::string history_csv(const Sweep& s, const std::vector<PointResult>& results,
                        const Channel& c) {
  double end = 0.0, dt = 1e300;
  for (const PointResult& r : results)
    if (r.kept.size() > 1) {
      end = std::max(end, r.kept.back().time);
      dt = std::min(dt, r.kept[1].time - r.kept[0].time);
    }
  std::string out = "time_s";
  for (const SweepPoint& p : s.points) out += "," + csv_field(p.label());
  out += "\n";
  if (!(dt < 1e300)) return out;
  const long n = std::lround(end / dt);
  for (long k = 0; k <= n; ++k) {
    const double t = k * dt;
    out += fmt::format("{:.6g}", t);
    for (const PointResult& r : results)
      out += r.kept.empty() || t > r.kept.back().time + 1e-9
                 ? std::string(",")
                 : fmt::format(",{:.8g}", channel_at(r.kept, c, t));
    out += "\n";
  }
  return out;
}

}  // namespace

int run_sweep(const StudyArgs& args) {
  Sweep s;
  std::vector<CurveEntryCase> cases;
  try {
    s = read_sweep(args.study, args.overrides);
    cases = point_cases(s);
  } catch (const ConfigError& e) {
    return report_failure(e);  // exit 2
  } catch (const std::exception& e) {  // a case's contact table from a bad profile file
    std::cerr << "truckopt: " << args.study << ": " << user_message(e) << "\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<PointResult> results(s.points.size());
  std::atomic<std::size_t> finished{0};
  parallel_for(s.points.size(), s.threads, [&](std::size_t i) {
    const CurveEntryCase& c = cases[i];
    const FreightCar car = c.make_car();
    Workspace ws = car.make_workspace();
    const State x0 = c.initial ? *c.initial : car.centred_equilibrium(ws);
    CurvingRun run = run_curving(car, x0, c.simulation);
    SimulationResult& r = run.simulation;
    PointResult& out = results[i];
    out.status = r.status;
    out.message = r.message;
    out.curving = run.curving;
    out.sim_time = r.sim_time;
    out.wall_time = r.wall_time;
    if (!s.keep.empty()) out.kept = std::move(r.samples);
    const std::size_t done = ++finished;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << fmt::format("truckopt: point {}/{} ({}): {}; {} of {} done, {:.1f} s{}\n", i + 1, s.points.size(),
                             s.points[i].label(), r.status == RunStatus::ok ? "ok" : r.message, done, s.points.size(), t,
                             time_left(done, s.points.size(), t));
  });
  try {
    RunDirectory dir(args.out, "study");
    dir.write("version.txt", tool_version() + "\n");
    dir.write("points.csv", points_csv(s, results));
    for (const std::string& k : s.keep)
      dir.write("history-" + k + ".csv", history_csv(s, results, *find_channel(k)));
    nlohmann::json j;
    j["tool"] = tool_version();
    j["study"] = s.name;
    j["base"] = s.base;
    j["threads"] = s.threads;
    j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      nlohmann::json p;
      p["label"] = s.points[i].label();
      for (const auto& [key, value] : s.points[i].settings) p["settings"][key] = value;
      p["status"] = results[i].status == RunStatus::ok ? std::string("ok") : results[i].message;
      p["sim_time_s"] = results[i].sim_time;
      for (const CurvingMetricColumn& m : curving_metrics())
        p["metrics"][m.column] = m.value(results[i].curving);
      j["points"].push_back(p);
    }
    dir.write("summary.json", j.dump(2) + "\n");
    for (std::size_t i = 0; i < cases.size(); ++i)
      dir.write(fmt::format("point-{}.yaml", i + 1), resolved_yaml(cases[i], dir.path()));
    if (!args.no_figures && !s.plots.empty()) {
      std::vector<std::string> figures;
      SweepPlotData data;
      for (const PointResult& r : results) {
        data.stopped.push_back(r.status != RunStatus::ok);
        std::vector<double> m;
        for (const CurvingMetricColumn& c : curving_metrics()) m.push_back(c.value(r.curving));
        data.metrics.push_back(m);
      }
      const std::string script = sweep_plots_script(s, data, figures);
      dir.draw(script, figures);
    }
    write_html_report(dir.path());
    std::cout << fmt::format("{}: {} points", s.name, s.points.size()) << "\n  results in "
              << dir.path() << "\n";
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  for (const PointResult& r : results)
    if (r.status != RunStatus::ok) return 1;
  return 0;
}

}  // namespace truckopt
