#include "input/format_keys.hpp"

#include <fmt/format.h>

#include "calibration.hpp"
#include "input/input_limits.hpp"
#include "nlopt_solver.hpp"
#include "pagmo_solver.hpp"

namespace truckopt {

const std::vector<FormatKey>& format_keys() {
  static const std::vector<FormatKey> keys = [] {
    const NloptOptions nlopt;
    const MultiObjectiveOptions pareto;
    const CalibrationOptions fit;
    const std::string required = "", absent = "—";
    return std::vector<FormatKey>{
        // Optimisation and Pareto studies (design/input/study.cpp).
        {"study", "", "", "name", "text", "study", "the study's title in reports"},
        {"study", "", "", "base", "catalog name or case file", required,
         "the car and the first scenario's track; a file relative to the study file"},
        {"study", "", "", "design", "list", required, "the design variables (design[] below)"},
        {"study", "", "", "scenarios", "list", required, "the runs each design is judged on (scenarios[] below)"},
        {"study", "", "", "l_over_v", "mapping", absent, "a limit on the 50 ms sustained wheel L/V (l_over_v below)"},
        {"study", "", "", "threads", "whole number", "1", "designs (or one design's scenarios) run at once, at most the cores the process may use"},
        {"study", "", "optimize", "objective", "mapping", "wear_work, weighted_sum", "what is minimised (objective below)"},
        {"study", "", "optimize", "critical_speed", "mapping", absent, "a critical speed target (critical_speed below)"},
        {"study", "", "optimize", "solver", "mapping", "bobyqa", "the NLopt or Ipopt method (solver below)"},
        {"study", "", "pareto", "objectives", "list of critical_speed, wear_work, peak_flange_force", required,
         "two or three objectives traded against each other"},
        {"study", "", "pareto", "aggregate", "weighted_sum, mean, worst_case, percentile or ks", "weighted_sum",
         "how a curving objective combines the scenarios (each divided by the base design's)"},
        {"study", "", "pareto", "percentile", "number (percent)", "required with aggregate: percentile",
         "the percentile, the scenarios' weights read as probabilities"},
        {"study", "", "pareto", "marked", "list of {name, base}", absent, "cars of other cases evaluated and marked"},
        {"study", "", "pareto", "pareto", "mapping", "nsga2", "the pagmo method (pareto below)"},
        {"study", "", "", "sensitivity", "mapping", "morris", "how truckopt sensitivity samples the design space (sensitivity below)"},
        {"study", "design[]", "", "name", "text", required, "the variable's name in results"},
        {"study", "design[]", "", "path", "case key of a vehicle parameter", required,
         "e.g. vehicle.interaxle.shear_stiffness"},
        {"study", "design[]", "", "lower", "the parameter's dimension", required, "lower bound, in its domain"},
        {"study", "design[]", "", "upper", "the parameter's dimension", required, "upper bound"},
        {"study", "design[]", "", "scale", "linear or log", "linear", "how the solver sees the range"},
        {"study", "scenarios[]", "", "name", "text", "scenario N", "the scenario's name in results"},
        {"study", "scenarios[]", "", "base", "catalog name or case file", "the study's base",
         "take this scenario's track, speed and contact from another case (the car stays the study's)"},
        {"study", "scenarios[]", "", "set", "mapping of case key: value", absent,
         "overrides, as --set; a path relative to the study file"},
        {"study", "scenarios[]", "", "weight", "number", "1", "the scenario's weight in the aggregate"},
        {"study", "objective", "optimize", "metric", "wear_work or peak_flange_force", "wear_work",
         "the curving metric, each scenario's divided by the base design's"},
        {"study", "objective", "optimize", "aggregate", "weighted_sum, mean, worst_case, percentile or ks",
         "weighted_sum", "how the scenarios combine"},
        {"study", "objective", "optimize", "percentile", "number (percent)", "required with aggregate: percentile",
         "the percentile, the weights read as probabilities"},
        {"study", "objective", "optimize", "ks_rho", "number", "50", "the KS smooth maximum's sharpness"},
        {"study", "critical_speed", "optimize", "target", "speed (m/s, mph, km/h)", required,
         "the critical speed the design must reach"},
        {"study", "critical_speed", "optimize", "treatment", "penalty or constraint", "penalty",
         "penalty: weight ((v_t - v_c)/v_t)^2 added; constraint: for methods that take one"},
        {"study", "critical_speed", "optimize", "weight", "number", "10", "the penalty's weight"},
        {"study", "l_over_v", "", "limit", "number", required, "the 50 ms sustained wheel L/V must stay below"},
        {"study", "l_over_v", "", "treatment", "penalty or constraint", "penalty", "as for critical_speed"},
        {"study", "l_over_v", "", "weight", "number", "10", "of the penalty (L/V / limit - 1)^2 above the limit"},
        {"study", "solver", "optimize", "algorithm", "bobyqa, cobyla, sbplx, direct-l, crs2, isres, mlsl or ipopt",
         to_string(nlopt.algorithm), "the method (README: which for which problem)"},
        {"study", "solver", "optimize", "max_evaluations", "whole number", std::to_string(nlopt.max_evaluations),
         "evaluations at most (Ipopt: iterations, each 2n + 1 runs)"},
        {"study", "solver", "optimize", "seed", "whole number", std::to_string(nlopt.seed), "of the stochastic methods"},
        {"study", "pareto", "pareto", "algorithm", "nsga2, moead or nspso", to_string(pareto.algorithm), "the method"},
        {"study", "pareto", "pareto", "population", "whole number", std::to_string(pareto.population),
         "designs a generation (NSGA-II: a multiple of 4, at least 8)"},
        {"study", "pareto", "pareto", "generations", "whole number", std::to_string(pareto.generations), "generations"},
        {"study", "pareto", "pareto", "seed", "whole number", std::to_string(pareto.seed), "the random seed"},
        {"study", "pareto", "pareto", "penalty", "number", fmt::format("{:g}", pareto.penalty),
         "an L/V limit's penalty, added to every objective as penalty max(0, g)^2"},
        {"study", "pareto", "pareto", "reference", "mapping: objective: value", required,
         "the hypervolume's reference point, one value per objective (a speed for critical_speed)"},
        {"study", "sensitivity", "", "method", "morris or sobol", "morris",
         "Morris screening (mu*, sigma) or Sobol indices (first order, total)"},
        {"study", "sensitivity", "", "trajectories", "whole number", "10", "Morris: trajectories, each k + 1 designs"},
        {"study", "sensitivity", "", "levels", "even whole number", "4", "Morris: grid levels of each variable"},
        {"study", "sensitivity", "", "samples", "whole number", "128", "Sobol: N, costing N (k + 2) designs"},
        {"study", "sensitivity", "", "bootstrap", "whole number", "500", "Sobol: resamples for the 95 % intervals"},
        {"study", "sensitivity", "", "seed", "whole number", "1", "of the sampling"},
        {"study", "marked[]", "pareto", "name", "text", "its base", "the car's label"},
        {"study", "marked[]", "pareto", "base", "catalog name or case file", required, "the car"},

        // Parameter sweeps (design/cli/sweep_command.cpp).
        {"sweep", "", "", "name", "text", required, "the study's title"},
        {"sweep", "", "", "base", "catalog name or case file", "baseline", "the case every point starts from"},
        {"sweep", "", "", "set", "mapping of case key: value", absent, "overrides of every point"},
        {"sweep", "", "", "grid", "mapping of case key: values", "one of grid or list",
         "every combination of the keys' values"},
        {"sweep", "", "", "list", "mapping of case key: values", "one of grid or list",
         "the keys' values zipped: point i takes each key's value i"},
        {"sweep", "", "", "keep", "list of channels", absent, "channels whose time histories are kept (history-NAME.csv)"},
        {"sweep", "", "", "plots", "list", absent, "figures (plots[] below)"},
        {"sweep", "", "", "threads", "whole number", "1", "points run at once, at most the cores the process may use"},
        {"sweep", "values", "", "from", "number", required, "a range's first value, in `unit`"},
        {"sweep", "values", "", "to", "number", required, "its last value"},
        {"sweep", "values", "", "count", "whole number (2 to 1000)", required, "how many, evenly spaced"},
        {"sweep", "values", "", "unit", "unit", "none (SI)", "written after each value"},
        {"sweep", "plots[]", "", "x", "a swept key", "one of x, history or loop", "metrics against this key"},
        {"sweep", "plots[]", "", "y", "list of metric columns", "with x", "e.g. ws1_peak_flange_force_N"},
        {"sweep", "plots[]", "", "history", "list of kept channels", "one of x, history or loop",
         "every point's time history, overlaid"},
        {"sweep", "plots[]", "", "loop", "two kept channels", "one of x, history or loop",
         "the second against the first (a friction element's loop)"},

        // Calibrations (design/cli/calibrate_command.cpp).
        {"calibration", "", "", "name", "text", "calibration", "the study's title"},
        {"calibration", "", "", "base", "catalog name or case file", required, "the car to calibrate"},
        {"calibration", "", "", "parameters", "list", required, "the parameters fitted (parameters[] below)"},
        {"calibration", "", "", "scenarios", "list", required, "runs with reference traces (scenarios[] below)"},
        {"calibration", "", "", "fit", "mapping", "huber", "the least-squares settings (fit below)"},
        {"calibration", "", "", "threads", "whole number", "1", "scenarios run at once"},
        {"calibration", "parameters[]", "", "name", "text", required, "the parameter's name in results"},
        {"calibration", "parameters[]", "", "path", "case key of a vehicle parameter", required, "what is fitted"},
        {"calibration", "parameters[]", "", "lower", "the parameter's dimension", required, "lower bound"},
        {"calibration", "parameters[]", "", "upper", "the parameter's dimension", required, "upper bound"},
        {"calibration", "parameters[]", "", "scale", "linear or log", "log when lower > 0", "the fit's coordinate"},
        {"calibration", "parameters[]", "", "start", "the parameter's dimension", "the base case's value",
         "where the fit starts"},
        {"calibration", "parameters[]", "", "truth", "the parameter's dimension", absent,
         "a synthetic study's known value, reported beside the fit"},
        {"calibration", "scenarios[]", "", "name", "text", "scenario N", "the scenario's name"},
        {"calibration", "scenarios[]", "", "base", "catalog name or case file", "the calibration's base",
         "take the track, speed and contact from another case"},
        {"calibration", "scenarios[]", "", "set", "mapping of case key: value", absent, "overrides, as --set"},
        {"calibration", "scenarios[]", "", "trace", "trace CSV file", required,
         "the measured channels, relative to the calibration file (reference: trace)"},
        {"calibration", "scenarios[]", "", "sigma", "mapping of channel: value", "each channel's RMS",
         "each channel's noise standard deviation, in its unit"},
        {"calibration", "fit", "", "loss", "none, huber or cauchy", "huber", "the robust loss"},
        {"calibration", "fit", "", "loss_scale", "number (sigmas)", fmt::format("{:g}", fit.loss_scale),
         "residuals beyond it are down-weighted"},
        {"calibration", "fit", "", "max_iterations", "whole number", std::to_string(fit.max_iterations),
         "Ceres iterations at most"},
        {"calibration", "fit", "", "relative_step", "number", fmt::format("{:g}", fit.relative_step),
         "central differences' step, relative to the value"},
        {"calibration", "fit", "", "undetermined_factor", "number", fmt::format("{:g}", fit.undetermined_factor),
         "a parameter whose 95 % interval spans more than this factor either way is reported undetermined"},
    };
  }();
  return keys;
}

std::vector<std::string> format_section_keys(const std::string& format, const std::string& section,
                                             const std::string& kind) {
  std::vector<std::string> out;
  for (const FormatKey& k : format_keys())
    if (format == k.format && section == k.section && (kind.empty() || !*k.only || kind == k.only))
      out.push_back(k.key);
  return out;
}

}  // namespace truckopt
