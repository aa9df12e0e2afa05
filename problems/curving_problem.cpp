#include "curving_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aggregate.hpp"
#include "safety.hpp"

namespace truckopt {

std::string to_string(TradeoffObjective o) {
  switch (o) {
    case TradeoffObjective::critical_speed: return "critical_speed";
    case TradeoffObjective::wear_work: return "wear_work";
    case TradeoffObjective::peak_flange_force: return "peak_flange_force";
  }
  return "?";
}

CurvingProblem::CurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup, bool constrained)
    : s_(std::move(setup)), constrained_(constrained || !s_->objectives.empty()) {
  if (s_->scenarios.empty()) throw std::invalid_argument("curving problem: no scenarios");
  if (s_->objectives.size() == 1 || s_->objectives.size() > 3)
    throw std::invalid_argument("curving problem: a trade-off needs two or three objectives");
  if (constrained && s_->objectives.empty() && !(s_->target_speed > 0) && !(s_->l_over_v_limit > 0))
    throw std::invalid_argument("curving problem: constraints need a target speed or an L/V limit");
  const bool needs_table =
      s_->target_speed > 0 || std::count(s_->objectives.begin(), s_->objectives.end(), TradeoffObjective::critical_speed);
  if (needs_table && !s_->stability_table)
    throw std::invalid_argument("curving problem: the critical speed needs a contact table");
  const auto base = evaluate({s_->base}, s_->scenarios, s_->threads);
  for (const ScenarioResult& r : base[0]) {
    if (r.status != RunStatus::ok)
      throw std::invalid_argument("curving problem: the base design fails: " + r.message);
    baseline_wear_.push_back(r.curving.total_wear_work);
    baseline_flange_.push_back(r.curving.peak_flange_force);
  }
}

std::pair<std::vector<double>, std::vector<double>> CurvingProblem::get_bounds() const {
  return {std::vector<double>(s_->space.size(), 0.0), std::vector<double>(s_->space.size(), 1.0)};
}

std::vector<double> CurvingProblem::fitness(const std::vector<double>& unit) const {
  std::string details;
  return fitness(unit, details);
}

std::vector<double> CurvingProblem::fitness(const std::vector<double>& unit,
                                            std::string& details) const {
  return evaluate_vehicle(s_->space.apply(s_->base, unit), details, s_->threads);
}

std::vector<Evaluation> CurvingProblem::batch_fitness(const std::vector<std::vector<double>>& xs,
                                                      const EvaluationFinished& finished) const {
  return parallel_batch(
      xs, s_->threads,
      [this](const std::vector<double>& x) {
        return timed_evaluation(x, [&](std::string& details) {
          return evaluate_vehicle(s_->space.apply(s_->base, x), details, 1);  // one thread per design
        });
      },
      finished);
}

// The aggregate over the scenarios of the metric scaled by the baseline's; a failed run
// scores the failure value.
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
    case Aggregate::worst_case: return worst_case(scaled);
    case Aggregate::ks: return ks_max(scaled, s_->ks_rho);
  }
  return s_->failure_value;
}

double CurvingProblem::critical_speed_of(const VehicleParams& p) const {
  const CriticalSpeed v = critical_speed(p, *s_->stability_table, s_->stability);
  return v.status == CriticalSpeed::Status::unstable_at_lowest_speed ? 0.0 : v.speed;
}

std::vector<double> CurvingProblem::evaluate_vehicle(const VehicleParams& p, std::string& details,
                                                     int threads) const {
  const auto runs = evaluate({p}, s_->scenarios, threads)[0];
  details.clear();
  bool failed = false;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    failed = failed || runs[i].status != RunStatus::ok;
    details += (i ? "; " : "") + s_->scenarios[i].name + ": " +
               (runs[i].status == RunStatus::ok ? std::string("ok") : runs[i].message) +
               ", wear work " + std::to_string(runs[i].curving.total_wear_work) +
               " J, peak flange force " + std::to_string(runs[i].curving.peak_flange_force) + " N";
  }
  std::vector<double> out;
  if (s_->objectives.empty()) {
    out.push_back(aggregate(runs, s_->metric));
    if (s_->target_speed > 0) {
      const double vc = critical_speed_of(p);
      if (constrained_) out.push_back(1.0 - vc / s_->target_speed);
      else out[0] += s_->speed_penalty_weight * critical_speed_penalty(vc, s_->target_speed);
      details += "; critical speed " + std::to_string(vc) + " m/s";
    }
  } else {
    for (TradeoffObjective o : s_->objectives) {
      if (o == TradeoffObjective::critical_speed) {
        const double vc = critical_speed_of(p);
        out.push_back(-vc);
        details += "; critical speed " + std::to_string(vc) + " m/s";
      } else {
        out.push_back(aggregate(runs, o == TradeoffObjective::wear_work ? CurvingMetric::wear_work
                                                                          : CurvingMetric::peak_flange_force));
      }
    }
  }
  if (s_->l_over_v_limit > 0) {
    double lv = 0.0;
    for (const ScenarioResult& r : runs) lv = std::max(lv, r.sustained_l_over_v);
    const double excess = lv / s_->l_over_v_limit - 1.0;
    if (constrained_) out.push_back(failed ? 1.0 : excess);
    else out[0] += s_->speed_penalty_weight * std::pow(std::max(0.0, excess), 2);
    details += "; sustained L/V " + std::to_string(lv);
  }
  return out;
}

}  // namespace truckopt
