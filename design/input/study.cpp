#include "input/input_limits.hpp"
#include "input/study.hpp"

#include <fmt/format.h>

#include "input/case_schema.hpp"
#include "input/case_source.hpp"
#include "input/format_keys.hpp"
#include "input/catalog.hpp"
#include "mpi_evaluation.hpp"
#include "input/yaml_section.hpp"

namespace truckopt {

std::string column_name(TradeoffObjective o) {
  switch (o) {
    case TradeoffObjective::critical_speed: return "critical_speed_m_s";
    case TradeoffObjective::wear_work: return "wear_work_ratio";
    case TradeoffObjective::peak_flange_force: return "peak_flange_force_ratio";
  }
  return "?";
}

namespace {

// `aggregate`: how one objective combines over the scenarios (curving_problem.hpp), and
// for a percentile its `percentile` (in percent: no default, since 50 and 95 are both
// common and answer different questions).
void read_aggregate(Section& s, CurvingProblemSetup& setup) {
  const std::string a = s.text_or("aggregate", "weighted_sum");
  bool known = false;
  for (Aggregate k : {Aggregate::weighted_sum, Aggregate::mean, Aggregate::worst_case, Aggregate::ks,
                      Aggregate::percentile})
    if (a == to_string(k)) {
      setup.aggregate = k;
      known = true;
    }
  if (!known) s.fail("aggregate", s.raw("aggregate"), "expected weighted_sum, mean, worst_case, percentile or ks");
  if (setup.aggregate == Aggregate::percentile)
    setup.percentile = s.quantity("percentile", dim::none, Bound::range(0, 100));
}

// objectives: [critical_speed, wear_work, ...], aggregate:, pareto: {algorithm, population,
// generations, seed, penalty, reference: {objective: value}}.
void read_tradeoff(Section& root, const std::string& path, const std::vector<Scenario>& scenarios,
                   CurvingProblemSetup& setup, Study& s, ContactTableCache& contacts) {
  const YAML::Node list = root.raw("objectives");
  if (!list.IsSequence() || list.size() < 2 || list.size() > 3)
    root.fail("objectives", list, "expected a list of two or three of critical_speed, wear_work, peak_flange_force");
  for (const YAML::Node& n : list) {
    const std::string o = n.IsScalar() ? n.Scalar() : "";
    TradeoffObjective t;
    if (o == "critical_speed") t = TradeoffObjective::critical_speed;
    else if (o == "wear_work") t = TradeoffObjective::wear_work;
    else if (o == "peak_flange_force") t = TradeoffObjective::peak_flange_force;
    else root.fail("objectives", n, "expected critical_speed, wear_work or peak_flange_force");
    if (std::count(setup.objectives.begin(), setup.objectives.end(), t))
      root.fail("objectives", n, "names an objective twice");
    setup.objectives.push_back(t);
  }
  read_aggregate(root, setup);
  setup.stability_table = scenarios.front().contact;
  setup.stability_elastic = scenarios.front().model.elastic_contact;

  if (root.has("marked")) {  // [{name, base}]: cars of other cases, on the same scenarios
    const YAML::Node m = root.raw("marked");
    if (!m.IsSequence()) root.fail("marked", m, "expected a list of {name, base}");
    for (std::size_t i = 0; i < m.size(); ++i) {
      Section c(m[i], "marked[" + std::to_string(i) + "]", path);
      c.expect(format_section_keys("study", "marked[]"));
      const std::string base = c.text("base");
      const CaseDocument doc = load_case_document(base, case_directory(path));
      s.marked.push_back({c.text_or("name", base), read_case(doc.root, doc.source, &contacts).vehicle});
      c.finish();
    }
  }
  Section p = root.child("pareto");
  p.expect(format_section_keys("study", "pareto"));
  const std::string alg = p.text_or("algorithm", to_string(s.pareto.algorithm));
  if (!parse_multi_objective_algorithm(alg, s.pareto.algorithm))
    p.fail("algorithm", p.raw("algorithm"), "expected nsga2, moead or nspso");
  s.pareto.population = p.whole_number_or("population", 1, kMaxPopulation, s.pareto.population);
  if (s.pareto.algorithm == MultiObjectiveAlgorithm::nsga2 && (s.pareto.population < 8 || s.pareto.population % 4))
    p.fail("population", p.raw("population"), "NSGA-II needs a multiple of 4, at least 8");
  if (s.pareto.population < 3) p.fail("population", p.raw("population"), "expected at least 3");
  s.pareto.generations = p.whole_number_or("generations", 0, kMaxGenerations, s.pareto.generations);
  // Known before anything runs: the evaluations of the whole run.
  const double evaluations = double(s.pareto.population) * (double(s.pareto.generations) + 1.0);
  if (evaluations > double(kMaxEvaluations))
    p.fail("generations", p.has("generations") ? p.raw("generations") : p.raw("population"),
           fmt::format("population x (generations + 1) is {:.0f} evaluations, more than the limit of {} a run "
                       "(a fixed limit: split the study into several runs)",
                       evaluations, kMaxEvaluations));
  s.pareto.seed = p.whole_number_or("seed", 0, kMaxSeed, s.pareto.seed);
  s.pareto.penalty = p.quantity_or("penalty", dim::none, Bound::non_negative, s.pareto.penalty);
  Section ref = p.child("reference");
  for (TradeoffObjective o : setup.objectives) {
    const std::string key = to_string(o);
    s.reference.push_back(o == TradeoffObjective::critical_speed ? -ref.quantity(key, dim::speed, Bound::non_negative)
                                                                 : ref.quantity(key, dim::none, Bound::positive));
  }
  ref.finish();
  p.finish();
}

// A design bound (`lower` or `upper`) in the parameter's dimension, physical domain and
// plausible range: an optimiser must not search where no case may be read.
double read_bound(Section& v, const std::string& key, const VehicleParameter& p, const std::string& name) {
  const double x = v.quantity(key, p.dimension, Bound::any);
  if (!p.domain.contains(x))
    v.fail(key, v.raw(key), "outside the physical domain of " + p.path() + " (" + p.domain.describe() + ")");
  if (!p.domain.is_plausible(x))
    v.fail(key, v.raw(key),
           "'" + name + "' is outside the plausible range of " + p.path() + " (" +
               p.domain.describe_plausible(p.dimension) + ")");
  return x;
}

}  // namespace

DesignVariable read_design_variable(Section& v, const VehicleParams& base, const std::string& default_scale) {
  DesignVariable dv;
  dv.path = v.text("path");
  try {
    dv.parameter = &vehicle_parameter(dv.path);
  } catch (const ConfigError& e) {
    v.fail("path", v.raw("path"), e.what());
  }
  dv.name = v.text_or("name", dv.path);
  dv.lower = read_bound(v, "lower", *dv.parameter, dv.name);
  dv.upper = read_bound(v, "upper", *dv.parameter, dv.name);
  const std::string scale = v.text_or("scale", default_scale);
  if (scale != "linear" && scale != "log") v.fail("scale", v.raw("scale"), "expected linear or log");
  dv.log_scale = scale == "log";
  dv.baseline = dv.parameter->get(base);
  std::string why;
  if (!dv.IsValid(&why)) v.fail("lower", v.raw("lower"), why);
  return dv;
}

CurveEntryCase read_scenario_case(Section& sc, const YAML::Node& base, const std::string& base_source,
                                  const std::string& path, std::vector<std::string>& sets,
                                  ContactTableCache* cache) {
  if (sc.has("set")) {
    const YAML::Node set = sc.raw("set");
    if (!set.IsMap()) sc.fail("set", set, "expected a mapping of case keys to values");
    const Section keys(set, sc.full("set"), sc.source());  // refuses a key that is not plain text
    for (const auto& kv : set) {
      if (kv.second.IsScalar()) {
        sets.push_back(kv.first.Scalar() + "=" + kv.second.Scalar());
        continue;
      }
      // A list or mapping (track.irregularities, track.route) passes as flow YAML.
      if (!kv.second.IsSequence() && !kv.second.IsMap()) sc.fail("set", kv.second, "expected a value");
      YAML::Emitter flow;
      flow.SetDoublePrecision(17);
      flow << YAML::Flow << kv.second;
      sets.push_back(kv.first.Scalar() + "=" + flow.c_str());
    }
  }
  // A scenario may take its track, speed and contact (new or worn profiles) from another
  // case; the car is always the study's.
  YAML::Node doc = YAML::Clone(base);
  std::string source = base_source;
  if (sc.has("base")) {
    CaseDocument other = load_case_document(sc.text("base"), case_directory(path));
    doc = other.root;
    source = other.source;
  }
  for (const std::string& o : sets) {
    apply_override(doc, o, path);
    anchor_override_paths(doc, o.substr(0, o.find('=')), case_directory(path));  // written in the study
  }
  try {
    return read_case(doc, source, cache);
  } catch (const ConfigError& e) {
    // An error about a key this scenario set is the study's: point at the set entry.
    if (sc.has("set"))
      for (const auto& kv : sc.raw("set"))
        if (kv.first.Scalar() == e.key())
          throw ConfigError(where(path, kv.second) + ": key '" + sc.full("set." + e.key()) + "': " + e.reason(),
                            sc.full("set." + e.key()), e.reason());
    throw;
  }
}

void refuse_duplicate(Section& s, const std::string& key, const std::string& name, std::vector<std::string>& seen,
                      const std::string& what) {
  if (std::find(seen.begin(), seen.end(), name) != seen.end())
    s.fail(key, s.has(key) ? s.raw(key) : YAML::Node(YAML::NodeType::Undefined),
           what + " '" + name + "' is given twice (each must be unique: they name results)");
  seen.push_back(name);
}

Scenario make_scenario(const std::string& name, const CurveEntryCase& c) {
  Scenario x;
  x.name = name;
  x.track = c.make_track();
  x.run = c.run;
  x.simulation = c.simulation;
  x.contact = std::make_shared<const ContactTable>(c.contact_table, c.contact.flange_contact_angle);
  x.model = c.model_options();
  return x;
}

StudyKind study_kind(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  return root.IsMap() && root["objectives"] ? StudyKind::pareto : StudyKind::optimize;
}

Study read_study(const std::string& path, const std::vector<std::string>& overrides, StudyKind kind) {
  YAML::Node root_node = load_yaml_file(path);
  for (const std::string& o : overrides) apply_override(root_node, o, path);
  Section root(root_node, "", path);
  // Every key of the format (format_keys.hpp), so that the first unknown one is the error.
  root.expect(format_section_keys("study", "", kind == StudyKind::optimize ? "optimize" : "pareto"));
  Study s;
  s.name = root.text_or("name", "study");
  const CaseDocument base = load_case_document(root.text("base"), case_directory(path));
  s.base_source = base.source;
  s.base = base.root;
  s.folder = case_directory(path);
  ContactTableCache contacts;  // the scenarios mostly share the base case's contact
  const CurveEntryCase base_case = read_case(YAML::Clone(s.base), s.base_source, &contacts);

  std::vector<DesignVariable> vars;
  const YAML::Node design = root.raw("design");
  if (!design.IsSequence() || design.size() == 0)
    root.fail("design", design, "expected a list of design variables");
  std::vector<std::string> names, paths;
  for (std::size_t i = 0; i < design.size(); ++i) {
    Section v(design[i], "design[" + std::to_string(i) + "]", path);
    v.expect(format_section_keys("study", "design[]"));
    vars.push_back(read_design_variable(v, base_case.vehicle, "linear"));
    refuse_duplicate(v, "path", vars.back().path, paths, "design variable path");
    refuse_duplicate(v, "name", vars.back().name, names, "design variable");
    v.finish();
  }

  std::vector<Scenario> scenarios;
  std::vector<std::string> canonical;  // each scenario as its evaluations run it
  const YAML::Node list = root.raw("scenarios");
  if (!list.IsSequence() || list.size() == 0) root.fail("scenarios", list, "expected a list of scenarios");
  std::vector<std::string> scenario_names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section sc(list[i], "scenarios[" + std::to_string(i) + "]", path);
    sc.expect(format_section_keys("study", "scenarios[]"));
    std::vector<std::string> sets;
    const CurveEntryCase c = read_scenario_case(sc, s.base, s.base_source, path, sets, &contacts);
    Scenario x = make_scenario(sc.text_or("name", "scenario " + std::to_string(i + 1)), c);
    refuse_duplicate(sc, "name", x.name, scenario_names, "scenario");
    // Positive: a scenario of weight 0 is run and ignored, one of negative weight rewards
    // the very wear it measures. 1e6 is past any ratio of traffic between two curves.
    x.weight = sc.quantity_or("weight", dim::none, Bound::positive.plausible(0, 1e6), 1.0);
    sc.finish();
    canonical.push_back(canonical_scenario(x, c));
    scenarios.push_back(x);
    s.scenario_overrides.push_back({x.name, sets});
  }

  auto setup = std::make_shared<CurvingProblemSetup>(base_case.vehicle, DesignSpace(vars), scenarios);
  // The critical speed as the base case's `stability` section says.
  setup->stability = base_case.stability;
  if (kind == StudyKind::optimize) {
    if (root.has("objective")) {
      Section obj = root.child("objective");
      obj.expect(format_section_keys("study", "objective"));
      const std::string metric = obj.text_or("metric", "wear_work");
      if (metric != "wear_work" && metric != "peak_flange_force")
        obj.fail("metric", obj.raw("metric"), "expected wear_work or peak_flange_force");
      setup->metric = metric == "wear_work" ? CurvingMetric::wear_work : CurvingMetric::peak_flange_force;
      read_aggregate(obj, *setup);
      setup->ks_rho = obj.quantity_or("ks_rho", dim::none, Bound::positive, setup->ks_rho);
      obj.finish();
    }
    if (root.has("critical_speed")) {
      Section cs = root.child("critical_speed");
      cs.expect(format_section_keys("study", "critical_speed"));
      setup->target_speed = cs.quantity("target", dim::speed, Bound::positive);
      const std::string t = cs.text_or("treatment", "penalty");
      if (t != "penalty" && t != "constraint")
        cs.fail("treatment", cs.raw("treatment"), "expected penalty or constraint");
      s.constrained = t == "constraint";
      setup->speed_penalty_weight = cs.quantity_or("weight", dim::none, Bound::non_negative, setup->speed_penalty_weight);
      cs.finish();
      setup->stability_table = scenarios.front().contact;
      setup->stability_elastic = scenarios.front().model.elastic_contact;
    }
  } else {
    read_tradeoff(root, path, scenarios, *setup, s, contacts);
  }
  if (root.has("l_over_v")) {  // the 50 ms sustained wheel L/V (AAR Chapter XI practice)
    Section lv = root.child("l_over_v");
    lv.expect(format_section_keys("study", "l_over_v"));
    setup->l_over_v_limit = lv.quantity("limit", dim::none, Bound::positive);
    const std::string t = lv.text_or("treatment", "penalty");
    if (t != "penalty" && t != "constraint")
      lv.fail("treatment", lv.raw("treatment"), "expected penalty or constraint");
    s.constrained = s.constrained || t == "constraint";
    // Its own weight (the L/V penalty once silently took the critical speed's).
    setup->l_over_v_penalty_weight =
        lv.quantity_or("weight", dim::none, Bound::non_negative, setup->l_over_v_penalty_weight);
    lv.finish();
  }
  setup->threads = root.whole_number_or("threads", 1, kMaxThreads, 1);
  s.identity = study_identity(*setup, s.constrained, base_case, canonical);
  s.setup = setup;
  if (kind == StudyKind::optimize && root.has("solver")) {
    Section so = root.child("solver");
    so.expect(format_section_keys("study", "solver"));
    const std::string alg = so.text_or("algorithm", to_string(s.solver.algorithm));
    s.ipopt = alg == "ipopt";
    if (!s.ipopt && !parse_nlopt_algorithm(alg, s.solver.algorithm))
      so.fail("algorithm", so.raw("algorithm"),
              "expected bobyqa, cobyla, sbplx, direct-l, crs2, isres, mlsl or ipopt");
    s.solver.max_evaluations = so.whole_number_or("max_evaluations", 1, kMaxEvaluations, s.solver.max_evaluations);
    s.solver.seed = so.whole_number_or("seed", 0, kMaxSeed, s.solver.seed);
    so.finish();
  }
  if (root.has("sensitivity")) {  // for truckopt sensitivity (the other commands leave it)
    Section se = root.child("sensitivity");
    se.expect(format_section_keys("study", "sensitivity"));
    SensitivityOptions& o = s.sensitivity;
    o.method = se.choice("method", {"morris", "sobol"}, o.method);
    o.trajectories = se.whole_number_or("trajectories", 2, 10000, o.trajectories);
    o.levels = se.whole_number_or("levels", 2, 100, o.levels);
    if (o.levels % 2) se.fail("levels", se.raw("levels"), "expected an even number of levels");
    o.samples = se.whole_number_or("samples", 2, 1 << 20, o.samples);
    o.bootstrap = se.whole_number_or("bootstrap", 0, 100000, o.bootstrap);
    o.seed = se.whole_number_or("seed", 0, kMaxSeed, o.seed);
    const double evaluations = o.method == "morris" ? double(o.trajectories) * (s.setup->space.size() + 1)
                                                    : double(o.samples) * (s.setup->space.size() + 2);
    if (evaluations > double(kMaxEvaluations))
      se.fail(o.method == "morris" ? "trajectories" : "samples",
              se.raw(o.method == "morris" ? "trajectories" : "samples"),
              fmt::format("{:.0f} evaluations, more than the limit of {} a run", evaluations, kMaxEvaluations));
    se.finish();
  }
  root.finish();
  return s;
}

int serve_study(const std::string& path, const std::vector<std::string>& overrides, StudyKind kind) {
  try {
    const Study s = read_study(path, overrides, kind);
    const auto problem = make_curving_problem(s.setup, s.constrained);
    serve_evaluations(*problem, s.setup->threads);
    return 0;
  } catch (const std::exception&) {
    return 2;  // rank 0 reads the same study and says what is wrong
  }
}

std::string design_yaml(const Study& s, const std::vector<double>& values, const std::string& comment,
                        const std::string& out_dir) {
  return case_yaml(s.base, s.base_source, s.scenario_overrides.front().second, s.folder, s.setup->space, values,
                   comment, out_dir);
}

std::string case_yaml(const YAML::Node& base, const std::string& base_source, const std::vector<std::string>& overrides,
                      const std::string& overrides_dir, const DesignSpace& space, const std::vector<double>& values,
                      const std::string& comment, const std::string& out_dir) {
  YAML::Node doc = YAML::Clone(base);
  for (const std::string& o : overrides) {
    apply_override(doc, o, "study");
    anchor_override_paths(doc, o.substr(0, o.find('=')), overrides_dir);
  }
  const auto& vars = space.variables();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    // With its unit, beside the base case's own units (often US customary).
    const Dimension d = vars[i].parameter ? vars[i].parameter->dimension : dim::none;
    const std::string unit = d == dim::none ? "" : " " + si_unit(d);
    apply_override(doc, vars[i].path + "=" + fmt::format("{:.17g}{}", values[i], unit), "study");
  }
  move_case_paths(doc, case_directory(base_source), out_dir);
  // Its title says which design it is: the base case's name alone would claim the base car.
  const std::string what = !comment.empty() && comment.back() == '.' ? comment.substr(0, comment.size() - 1) : comment;
  const std::string base_name = doc["name"] && doc["name"].IsScalar() ? doc["name"].Scalar() : "";
  doc["name"] = base_name.empty() ? what : what + " (" + base_name + ")";
  YAML::Emitter e;
  e << YAML::Comment(comment);
  e << doc;
  return std::string(e.c_str()) + "\n";
}


}  // namespace truckopt
