#include "cli/compare_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/failure.hpp"
#include "input/config_error.hpp"
#include "output/csv_text.hpp"
#include "output/html_report.hpp"
#include "output/run_directory.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Run {
  std::string folder, name;
  json summary;
};

Run read_run(const std::string& folder) {
  const fs::path summary = fs::path(folder) / "summary.json";
  std::ifstream in(summary);
  if (!in) throw ConfigError(folder + ": no summary.json (expected a run folder of truckopt simulate)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw ConfigError(summary.string() + ": not JSON (" + e.what() + ")");
  }
  if (!j.contains("wheelsets") || !j["wheelsets"].is_array() || !j.contains("case"))
    throw ConfigError(summary.string() + ": not a simulate run's summary (expected its case and wheelsets)");
  if (!fs::exists(fs::path(folder) / "timeseries.csv"))
    throw ConfigError(folder + ": no timeseries.csv (expected a run folder of truckopt simulate)");
  return {folder, j["case"].get<std::string>(), j};
}

double num(const json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN; }

// One row a quantity, one column a run; the quantity's unit in its name.
struct Row {
  std::string quantity;
  std::vector<std::string> values;
};

std::vector<Row> rows_of(const std::vector<Run>& runs) {
  std::vector<Row> rows;
  const auto add = [&](const std::string& q, const std::function<std::string(const json&)>& f) {
    Row r{q, {}};
    for (const Run& run : runs) r.values.push_back(f(run.summary));
    rows.push_back(r);
  };
  // A stopped run's reason is long: it is given with the run's name.
  add("status", [](const json& s) { return s.value("status", "") == "ok" ? std::string("ok") : std::string("stopped"); });
  add("speed (m/s)", [](const json& s) { return fmt::format("{:.3f}", num(s, "speed_mps")); });
  add("degree of curve (deg)", [](const json& s) { return fmt::format("{:.2f}", num(s["curve"], "degree_of_curve_deg")); });
  add("car: peak lateral normal force (kN)", [](const json& s) { return fmt::format("{:.3f}", num(s, "peak_flange_force_N") / 1000); });
  add("car: wear work (J)", [](const json& s) { return fmt::format("{:.1f}", num(s, "total_wear_work_J")); });
  for (int w = 0; w < 4; ++w) {
    const auto per = [w](const char* key, double factor, const char* format) {
      return [=](const json& s) {
        const json& ws = s["wheelsets"];
        return w < static_cast<int>(ws.size()) ? fmt::format(fmt::runtime(format), num(ws[w], key) * factor) : std::string();
      };
    };
    const std::string who = fmt::format("wheelset {}: ", w + 1);
    add(who + "peak lateral normal force (kN)", per("peak_flange_force_N", 1e-3, "{:.3f}"));
    add(who + "peak angle of attack (mrad)", per("peak_aoa_rad", 1e3, "{:.3f}"));
    add(who + "peak L/V", per("peak_lv", 1, "{:.3f}"));
    add(who + "wear work (J)", per("wear_work_J", 1, "{:.1f}"));
  }
  return rows;
}

// The lead wheelset of each run against distance, each run's timeseries.csv read in place.
std::string overlay_script(const std::vector<Run>& runs) {
  // A legend entry a run, its name cut to fit beside its number.
  const auto title = [&](std::size_t i) {
    std::string n = runs[i].name;
    if (n.size() > 90) n = n.substr(0, 87) + "...";
    for (char& c : n) if (c == '\'') c = ' ';
    return fmt::format("run {}: {}", i + 1, n);
  };
  std::string g = "max(a, b) = a > b ? a : b\nset terminal pngcairo size 900,900 noenhanced\nset datafile separator ','\n"
                  "set datafile columnheaders\nset grid\nset key below vertical left font ',9'\n"
                  "set xlabel 'distance travelled (m)'\nset output 'overlay.png.part'\nset multiplot layout 2,1\n";
  const auto plot = [&](const std::string& ylabel, const std::string& expr) {
    g += "set ylabel '" + ylabel + "'\nplot ";
    for (std::size_t i = 0; i < runs.size(); ++i)
      g += fmt::format("{}'{}' using 'distance_m':{} with lines lw 1.5 title '{}'", i ? ", " : "",
                       fs::absolute(fs::path(runs[i].folder) / "timeseries.csv").string(), expr, title(i));
    g += "\n";
  };
  // Columns by name, as timeseries.csv's header gives them (objectives/channels.hpp).
  plot("wheelset 1 lateral normal force (kN)",
       "(max(column('ws1_flange_force_left_N'), column('ws1_flange_force_right_N'))/1000)");
  plot("wheelset 1 angle of attack (mrad)", "(1000*column('ws1_aoa_rad'))");
  return g + "unset multiplot\nunset output\n";
}

}  // namespace

int run_compare(const CompareArgs& a) {
  std::vector<Run> runs;
  try {
    if (a.runs.size() < 2) throw ConfigError("compare: expected two or more run folders");
    for (const std::string& f : a.runs) runs.push_back(read_run(f));
  } catch (const ConfigError& e) {
    return report_failure(e);
  }
  try {
    const std::vector<Row> rows = rows_of(runs);
    RunDirectory dir(a.out, "compare");
    std::string csv = "quantity";
    for (std::size_t i = 0; i < runs.size(); ++i) csv += "," + csv_field(runs[i].folder);
    csv += "\n";
    std::size_t width = 0;
    for (const Row& r : rows) width = std::max(width, r.quantity.size());
    std::string table;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string status = runs[i].summary.value("status", "");
      table += fmt::format("  run {}: {} ({}){}\n", i + 1, runs[i].name, runs[i].folder,
                           status == "ok" ? "" : "; stopped: " + status);
    }
    table += fmt::format("  {:<{}}", "", width);
    for (std::size_t i = 0; i < runs.size(); ++i) table += fmt::format("{:>14}", fmt::format("run {}", i + 1));
    table += "\n";
    for (const Row& r : rows) {
      csv += csv_field(r.quantity);
      table += fmt::format("  {:<{}}", r.quantity, width);
      for (const std::string& v : r.values) {
        csv += "," + csv_field(v);
        table += fmt::format("{:>14}", v);
      }
      csv += "\n";
      table += "\n";
    }
    dir.write("compare.csv", csv);
    json summary = {{"study", fmt::format("{} runs compared", runs.size())}, {"runs", json::array()}};
    for (const Run& r : runs) summary["runs"].push_back({{"folder", r.folder}, {"case", r.name}, {"status", r.summary.value("status", "")}});
    dir.write("summary.json", summary.dump(2) + "\n");
    if (!a.no_figures) dir.draw(overlay_script(runs), {"overlay.png"});
    write_html_report(dir.path());
    std::cout << table << "  results in " << dir.path() << "\n";
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
