#include "cli/evaluate_command.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/failure.hpp"
#include "input/config_error.hpp"
#include "input/input_limits.hpp"
#include "input/key_suggestion.hpp"
#include "input/study.hpp"
#include "input/units.hpp"
#include "output/run_directory.hpp"  // tool_version

namespace truckopt {
namespace {

using nlohmann::json;

// The design values in SI, in the design space's order: the file's, else the base's.
std::vector<double> read_params(const std::string& path, const DesignSpace& space) {
  json j;
  try {
    j = json::parse(read_input_file(path, kMaxYamlFileBytes, "a JSON file"));
  } catch (const json::exception& e) {
    throw ConfigError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) throw ConfigError(path + ": expected an object of design variables by name");
  std::vector<double> values;
  for (const DesignVariable& v : space.variables()) values.push_back(v.baseline);
  std::vector<std::string> names;
  for (const DesignVariable& v : space.variables()) names.push_back(v.name);
  for (const auto& [name, value] : j.items()) {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end())
      throw ConfigError(path + ": key '" + name + "': not a design variable of the study" + did_you_mean(name, names));
    const DesignVariable& v = space.variables()[static_cast<std::size_t>(at - names.begin())];
    double x = NAN;
    if (value.is_number()) x = value.get<double>();
    else if (value.is_string()) {
      try {
        x = parse_quantity(value.get<std::string>(), v.parameter->dimension);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(path + ": key '" + name + "': " + e.what() + " (expected " + describe(v.parameter->dimension) + ")");
      }
    } else {
      throw ConfigError(path + ": key '" + name + "': expected a number (SI) or a string with a unit");
    }
    if (!(x >= v.lower && x <= v.upper))
      throw ConfigError(path + ": key '" + name + "': " + fmt::format("{:.17g}", x) + " is outside the study's bounds [" +
                        fmt::format("{:.6g}, {:.6g}", v.lower, v.upper) + "] (SI)");
    values[static_cast<std::size_t>(at - names.begin())] = x;
  }
  return values;
}

json answer(const Study& s, const std::vector<double>& values, const std::vector<double>& f, const Outcome& o) {
  const CurvingProblemSetup& setup = *s.setup;
  json j;
  j["tool"] = tool_version();
  j["study"] = s.name;
  json design = json::object(), units = json::object();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const DesignVariable& v = setup.space.variables()[i];
    design[v.name] = values[i];
    units[v.name] = v.parameter ? si_unit(v.parameter->dimension) : "";
  }
  j["design"] = design;
  j["design_units"] = units;
  j["fitness"] = f;
  const std::size_t nobj = setup.objectives.empty() ? 1 : setup.objectives.size();
  json objectives = json::object();
  if (setup.objectives.empty()) objectives["objective"] = f[0];
  else
    for (std::size_t k = 0; k < nobj; ++k) objectives[column_name(setup.objectives[k])] = reported(setup.objectives[k], f[k]);
  j["objectives"] = objectives;
  j["constraints"] = std::vector<double>(f.begin() + static_cast<long>(std::min(nobj, f.size())), f.end());
  json scenarios = json::array();
  for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
    const ScenarioOutcome& r = o.scenarios[i];
    scenarios.push_back({{"scenario", setup.scenarios[i].name}, {"status", to_string(r.status)}, {"message", r.message},
                         {"peak_flange_force_N", r.peak_flange_force}, {"total_wear_work_J", r.total_wear_work},
                         {"sustained_l_over_v", r.sustained_l_over_v}});
  }
  j["scenarios"] = scenarios;
  if (o.critical_speed)
    j["critical_speed"] = {{"speed_m_s", o.critical_speed->speed}, {"status", to_string(o.critical_speed->status)},
                           {"frequency_Hz", o.critical_speed->frequency}, {"mode", o.critical_speed->mode}};
  if (o.sustained_l_over_v) j["sustained_l_over_v"] = *o.sustained_l_over_v;
  if (o.critical_speed_margin) j["critical_speed_margin"] = *o.critical_speed_margin;
  if (o.l_over_v_margin) j["l_over_v_margin"] = *o.l_over_v_margin;
  return j;
}

}  // namespace

int run_evaluate(const EvaluateArgs& a) {
  Study s;
  std::vector<double> values;
  try {
    s = read_study(a.study, a.overrides, study_kind(a.study));
    values = read_params(a.params, s.setup->space);
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
  try {
    const auto problem = make_curving_problem(s.setup, s.constrained);
    Outcome outcome;
    // The car at exactly these values: the optimiser's record of a design holds the
    // values its unit point maps to, which print and read back unchanged.
    const std::vector<double> f = problem->vehicle_fitness(s.setup->space.with_values(s.setup->base, values), outcome);
    const std::string text = answer(s, values, f, outcome).dump(2) + "\n";
    if (a.out.empty()) {
      std::cout << text;
      return 0;
    }
    const std::string part = a.out + ".part";
    {
      std::ofstream out(part, std::ios::binary);
      out << text;
      if (!out.flush()) throw std::runtime_error(part + ": cannot write");
    }
    if (std::rename(part.c_str(), a.out.c_str()) != 0) throw std::runtime_error(a.out + ": cannot rename into place");
    return 0;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
