#include "curving_problem.hpp"

#include "analysis/stability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aggregate.hpp"
#include "safety.hpp"

namespace truckopt {

const char* to_string(Aggregate a) {
  switch (a) {
    case Aggregate::weighted_sum: return "weighted_sum";
    case Aggregate::worst_case: return "worst_case";
    case Aggregate::ks: return "ks";
    case Aggregate::mean: return "mean";
    case Aggregate::percentile: return "percentile";
  }
  return "?";
}


std::string to_string(TradeoffObjective o) {
  switch (o) {
    case TradeoffObjective::critical_speed: return "critical_speed";
    case TradeoffObjective::wear_work: return "wear_work";
    case TradeoffObjective::peak_flange_force: return "peak_flange_force";
  }
  return "?";
}

bool CurvingProblemSetup::IsValid(std::string* why) const {
  auto fail = [&](const char* reason) {
    if (why) *why = std::string("curving problem: ") + reason;
    return false;
  };
  if (scenarios.empty()) return fail("no scenarios");
  if (objectives.size() == 1 || objectives.size() > 3) return fail("a trade-off needs two or three objectives");
  const bool needs_table =
      target_speed > 0 || std::count(objectives.begin(), objectives.end(), TradeoffObjective::critical_speed);
  if (needs_table && !stability_table) return fail("the critical speed needs a contact table");
  if (!(target_speed >= 0) || !(l_over_v_limit >= 0)) return fail("a target speed or an L/V limit below zero");
  if (!(speed_penalty_weight >= 0) || !(l_over_v_penalty_weight >= 0)) return fail("a penalty weight below zero");
  if (!(ks_rho > 0)) return fail("the KS aggregate needs rho > 0");
  if (!(percentile >= 0 && percentile <= 100)) return fail("a percentile outside 0 to 100");
  if (!(failure_value > 0)) return fail("the failure value must be positive");
  if (threads < 1) return fail("threads must be at least 1");
  for (const Scenario& sc : scenarios)
    if (!(sc.weight >= 0)) return fail("a scenario's weight must be at least 0");
  return true;
}

CurvingProblem::CurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup, bool constrained)
    : s_(std::move(setup)) {
  std::string why;
  if (!s_->scenarios.empty() && s_->objectives.size() != 1 && s_->objectives.size() <= 3 && constrained &&
      s_->objectives.empty() && !(s_->target_speed > 0) && !(s_->l_over_v_limit > 0))
    throw std::invalid_argument("curving problem: constraints need a target speed or an L/V limit");
  if (!s_->IsValid(&why)) throw std::invalid_argument(why);
  const auto base = evaluate({s_->base}, s_->scenarios, s_->threads);
  for (std::size_t i = 0; i < base[0].size(); ++i) {
    const ScenarioResult& r = base[0][i];
    if (r.status != RunStatus::ok)
      throw std::invalid_argument("curving problem: the base design fails in scenario '" + s_->scenarios[i].name +
                                  "': " + r.message);
    baseline_wear_.push_back(r.curving.total_wear_work);
    baseline_flange_.push_back(r.curving.peak_flange_force);
  }
}

std::pair<std::vector<double>, std::vector<double>> CurvingProblem::get_bounds() const {
  return {std::vector<double>(s_->space.size(), 0.0), std::vector<double>(s_->space.size(), 1.0)};
}

std::vector<double> CurvingProblem::fitness(const std::vector<double>& unit) const {
  Outcome outcome;
  return fitness(unit, outcome);
}

std::vector<double> CurvingProblem::fitness(const std::vector<double>& unit, Outcome& outcome) const {
  return evaluate_vehicle(s_->space.apply(s_->base, unit), outcome, s_->threads);
}

std::vector<Evaluation> CurvingProblem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                                      const EvaluationFinished& finished) const {
  return parallel_batch(
      xs, s_->threads,
      [this](const std::vector<double>& x) {
        return timed_evaluation(x, [&](Outcome& outcome) {
          return evaluate_vehicle(s_->space.apply(s_->base, x), outcome, 1);  // one thread per design
        });
      },
      finished);
}

double CurvingProblem::aggregate(const std::vector<ScenarioResult>& runs, CurvingMetric m) const {
  std::vector<double> scaled, weights;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].status != RunStatus::ok) return s_->failure_value;
    scaled.push_back(m == CurvingMetric::wear_work ? runs[i].curving.total_wear_work / baseline_wear_[i]
                                                   : runs[i].curving.peak_flange_force / baseline_flange_[i]);
    weights.push_back(s_->scenarios[i].weight);
  }
  switch (s_->aggregate) {
    case Aggregate::weighted_sum: return weighted_sum(scaled, weights);
    case Aggregate::mean: return weighted_mean(scaled, weights);
    case Aggregate::worst_case: return worst_case(scaled);
    case Aggregate::ks: return ks_max(scaled, s_->ks_rho);
    case Aggregate::percentile: return weighted_percentile(scaled, weights, s_->percentile);
  }
  return s_->failure_value;
}

double CurvingProblem::critical_speed_of(const VehicleParams& p, Outcome& outcome) const {
  // Bounds inside each parameter's domain can still combine into a car the model refuses
  // (a Coulomb breakout with a zero band, rail damping without rail stiffness): its runs
  // fail as statuses, and its critical speed counts as zero instead of throwing out of
  // the solver's callback.
  CriticalSpeed v;
  std::string why;
  try {
    if (!p.IsValid(&why)) throw std::invalid_argument("non-physical design: " + why);
    v = critical_speed(with_table_creep(p, *s_->stability_table, s_->stability_elastic.get()),
                       *s_->stability_table, s_->stability);
  } catch (const std::exception& e) {
    v = CriticalSpeed{CriticalSpeed::Status::unstable_at_lowest_speed, 0.0, 0.0, e.what(), 0.0};
  }
  const double vc = v.status == CriticalSpeed::Status::unstable_at_lowest_speed ? 0.0 : v.speed;
  outcome.critical_speed = CriticalSpeedOutcome{v.status, vc, v.frequency, v.mode};
  if (s_->target_speed > 0) outcome.critical_speed_margin = 1.0 - vc / s_->target_speed;
  return vc;
}

double CurvingProblem::l_over_v_excess(const std::vector<ScenarioResult>& runs, Outcome& outcome) const {
  double lv = 0.0;
  for (const ScenarioResult& r : runs) lv = std::max(lv, r.sustained_l_over_v);
  const double excess = lv / s_->l_over_v_limit - 1.0;
  outcome.sustained_l_over_v = lv;
  outcome.l_over_v_margin = excess;
  return excess;
}

bool CurvingProblem::any_failed(const std::vector<ScenarioResult>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const ScenarioResult& r) { return r.status != RunStatus::ok; });
}

std::vector<double> CurvingProblem::evaluate_vehicle(const VehicleParams& p, Outcome& outcome, int threads) const {
  const auto runs = evaluate({p}, s_->scenarios, threads)[0];
  outcome = Outcome{};
  for (const ScenarioResult& r : runs)
    outcome.scenarios.push_back(
        {r.status, r.message, r.curving.total_wear_work, r.curving.peak_flange_force, r.sustained_l_over_v});
  return score(p, runs, outcome);
}

PenalisedCurvingProblem::PenalisedCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup)
    : CurvingProblem(std::move(setup), false) {}

std::vector<double> PenalisedCurvingProblem::score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                                                   Outcome& outcome) const {
  std::vector<double> out{aggregate(runs, s_->metric)};
  if (s_->target_speed > 0)
    out[0] += s_->speed_penalty_weight * critical_speed_penalty(critical_speed_of(p, outcome), s_->target_speed);
  if (s_->l_over_v_limit > 0)
    out[0] += s_->l_over_v_penalty_weight * std::pow(std::max(0.0, l_over_v_excess(runs, outcome)), 2);
  return out;
}

ConstrainedCurvingProblem::ConstrainedCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup)
    : CurvingProblem(std::move(setup), true) {}

std::vector<double> ConstrainedCurvingProblem::score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                                                     Outcome& outcome) const {
  std::vector<double> out{aggregate(runs, s_->metric)};
  if (s_->target_speed > 0) {
    critical_speed_of(p, outcome);
    out.push_back(*outcome.critical_speed_margin);
  }
  if (s_->l_over_v_limit > 0) {
    const double excess = l_over_v_excess(runs, outcome);
    out.push_back(any_failed(runs) ? 1.0 : excess);
  }
  return out;
}

TradeoffCurvingProblem::TradeoffCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup)
    : CurvingProblem(std::move(setup), true) {
  if (s_->objectives.empty()) throw std::invalid_argument("curving problem: a trade-off needs two or three objectives");
}

std::vector<double> TradeoffCurvingProblem::score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                                                  Outcome& outcome) const {
  std::vector<double> out;
  for (TradeoffObjective o : s_->objectives) {
    if (o == TradeoffObjective::critical_speed)
      out.push_back(-critical_speed_of(p, outcome));
    else
      out.push_back(aggregate(runs, o == TradeoffObjective::wear_work ? CurvingMetric::wear_work
                                                                        : CurvingMetric::peak_flange_force));
  }
  if (s_->l_over_v_limit > 0) {
    const double excess = l_over_v_excess(runs, outcome);
    out.push_back(any_failed(runs) ? 1.0 : excess);
  }
  return out;
}

std::unique_ptr<CurvingProblem> make_curving_problem(std::shared_ptr<const CurvingProblemSetup> setup,
                                                     bool constrained) {
  if (!setup->objectives.empty()) return std::make_unique<TradeoffCurvingProblem>(std::move(setup));
  if (constrained) return std::make_unique<ConstrainedCurvingProblem>(std::move(setup));
  return std::make_unique<PenalisedCurvingProblem>(std::move(setup));
}

}  // namespace truckopt
