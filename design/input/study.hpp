// A design study YAML, as `truckopt optimize` and `truckopt pareto` read it: the base case,
// the design variables, the scenario set, the objective(s) and the solver. Both commands
// share everything but their last section (solver: or pareto:).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "input/case_reader.hpp"
#include "input/study_identity.hpp"
#include "curving_problem.hpp"
#include "nlopt_solver.hpp"
#include "pagmo_solver.hpp"
#include "input/yaml_section.hpp"

namespace truckopt {

enum class StudyKind { optimize, pareto };

// How `truckopt sensitivity` samples the study's design space (problems/sensitivity.hpp).
struct SensitivityOptions {
  std::string method = "morris";  // or sobol
  int trajectories = 10, levels = 4;  // Morris
  int samples = 128, bootstrap = 500;  // Sobol: N (a power of 2 keeps the sequence balanced)
  int seed = 1;
};

struct Study {
  std::string name;
  YAML::Node base;  // the base case document
  std::string base_source;  // its catalog name or path (case_source.hpp)
  std::string folder;       // the study file's, where its `set:` paths start
  std::vector<std::pair<std::string, std::vector<std::string>>> scenario_overrides;
  std::shared_ptr<CurvingProblemSetup> setup;
  bool constrained = false;
  // optimize: solver:
  NloptOptions solver;
  bool ipopt = false;  // solver.algorithm: ipopt
  // pareto: objectives: and pareto:
  MultiObjectiveOptions pareto;
  std::vector<double> reference;  // in the minimised objectives (critical speed as -v_c)
  // Cars to mark beside the front (e.g. the conventional truck), from other cases.
  std::vector<std::pair<std::string, VehicleParams>> marked;
  SensitivityOptions sensitivity;
  // What decides a fitness (study_identity.hpp): evaluations.db answers only this study.
  StudyIdentity identity;
};

// The pieces every study format shares (optimize, pareto, calibrate):
// A design variable {name, path, lower, upper, scale} on `base`'s vehicle; bounds outside
// the parameter's physical domain (vehicle_parameters.hpp) are refused.
DesignVariable read_design_variable(Section& v, const VehicleParams& base, const std::string& default_scale);
// A scenario's case: `base` (or the scenario's own `base:` case) with its `set:` overrides,
// which are also returned in `sets`. Contact tables come from `cache` (contact_source.hpp).
CurveEntryCase read_scenario_case(Section& sc, const YAML::Node& base, const std::string& base_source,
                                  const std::string& path, std::vector<std::string>& sets,
                                  ContactTableCache* cache = nullptr);
Scenario make_scenario(const std::string& name, const CurveEntryCase& c);
// Refuses `name` at `s`'s `key` when `seen` has it ("scenario 'wet' is given twice"), else
// adds it: two scenarios or design variables of one name would share their results.
void refuse_duplicate(Section& s, const std::string& key, const std::string& name,
                      std::vector<std::string>& seen, const std::string& what);
// `base` (read from `base_source`) with `overrides` (written in the folder `overrides_dir`)
// and `values` set on `space`'s variables, each with its SI unit, as case YAML to be
// written into `out_dir`: its paths lead there from that folder.
std::string case_yaml(const YAML::Node& base, const std::string& base_source, const std::vector<std::string>& overrides,
                      const std::string& overrides_dir, const DesignSpace& space, const std::vector<double>& values,
                      const std::string& comment, const std::string& out_dir);

// The kind of the study file at `path`: pareto when it names its objectives (a trade-off),
// else optimize; for the commands that take either (evaluate, sensitivity, the Python module).
StudyKind study_kind(const std::string& path);

// Throws ConfigError naming file, line and key.
Study read_study(const std::string& path, const std::vector<std::string>& overrides, StudyKind kind);

// The base case with the first scenario's overrides and the design's values (physical
// units, in the design space's order): ready for `truckopt simulate`.
std::string design_yaml(const Study& s, const std::vector<double>& values, const std::string& comment,
                        const std::string& out_dir);

// The work of an MPI rank other than 0: build the study's problem and evaluate its share
// of every batch rank 0 sends. Returns the exit code (2 for a study rank 0 also refuses).
int serve_study(const std::string& path, const std::vector<std::string>& overrides, StudyKind kind);

// An objective value as people read it: the critical speed positive, in m/s.
inline double reported(TradeoffObjective o, double minimised) {
  return o == TradeoffObjective::critical_speed ? -minimised : minimised;
}
// Its column name in front.csv.
std::string column_name(TradeoffObjective o);

}  // namespace truckopt
