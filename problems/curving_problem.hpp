// The curving design problem: a design's runs over a scenario set, reduced to one number
// the optimiser minimises, with the critical speed as a penalty or a constraint.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "critical_speed.hpp"
#include "design_space.hpp"
#include "evaluator.hpp"
#include "problem.hpp"

namespace truckopt {

enum class CurvingMetric { wear_work, peak_flange_force };
// The objectives of a trade-off study (the Pareto front): each minimised, the critical
// speed as -v_c in m/s, the curving metrics as their aggregate scaled by the baseline's.
enum class TradeoffObjective { critical_speed, wear_work, peak_flange_force };
std::string to_string(TradeoffObjective o);
enum class Aggregate { weighted_sum, worst_case, ks };

struct CurvingProblemSetup {
  CurvingProblemSetup(VehicleParams base_car, DesignSpace design, std::vector<Scenario> runs)
      : base(std::move(base_car)), space(std::move(design)), scenarios(std::move(runs)) {}
  VehicleParams base;
  DesignSpace space;
  std::vector<Scenario> scenarios;
  CurvingMetric metric = CurvingMetric::wear_work;
  Aggregate aggregate = Aggregate::weighted_sum;
  double ks_rho = 50.0;             // for Aggregate::ks, on metrics scaled by the baseline's
  double target_speed = 0.0;        // m/s; 0: no critical-speed term
  double speed_penalty_weight = 10.0;
  std::shared_ptr<const ContactTable> stability_table;  // profile for the critical speed
  CriticalSpeedOptions stability;
  double l_over_v_limit = 0.0;      // 0: none; else the 50 ms sustained wheel L/V must stay
                                    // below it on every scenario
  double failure_value = 100.0;     // a design whose run fails scores this (baseline = 1)
  std::vector<TradeoffObjective> objectives;  // two or three: a multi-objective problem
                                              // (metric and target speed then unused)
  int threads = 1;                  // scenarios of one design, or designs of a batch
};

// Minimise the aggregate of metric / baseline metric over the scenarios, plus
// weight * critical_speed_penalty when a target speed is set. With `constrained`, the
// critical speed is a constraint (1 - v_c / v_target <= 0) instead of a penalty, and so is
// an L/V limit (max sustained L/V / limit - 1 <= 0; as a penalty: weight * excess^2).
// With `objectives`, the fitness is those objectives and the L/V limit is a constraint
// (pagmo's multi-objective methods turn it into their penalty).
class CurvingProblem : public Problem {
 public:
  CurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup, bool constrained);
  std::vector<double> fitness(const std::vector<double>& unit) const override;
  std::vector<double> fitness(const std::vector<double>& unit, std::string& details) const override;
  // Designs in parallel (one thread each), the scenarios of each in turn.
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished = {}) const override;
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override;
  std::size_t get_nic() const override {
    if (!constrained_) return 0;
    return (s_->target_speed > 0 && s_->objectives.empty() ? 1 : 0) + (s_->l_over_v_limit > 0 ? 1 : 0);
  }
  std::size_t get_nobj() const override { return std::max<std::size_t>(1, s_->objectives.size()); }
  // The fitness of a car outside the design space (a conventional truck to compare with),
  // on the same scenarios and scales.
  std::vector<double> vehicle_fitness(const VehicleParams& p, std::string& details) const {
    return evaluate_vehicle(p, details, s_->threads);
  }
  const std::vector<double>& baseline_metrics() const {
    return s_->metric == CurvingMetric::wear_work ? baseline_wear_ : baseline_flange_;
  }

 private:
  std::vector<double> evaluate_vehicle(const VehicleParams& p, std::string& details, int threads) const;
  double aggregate(const std::vector<ScenarioResult>& runs, CurvingMetric m) const;
  double critical_speed_of(const VehicleParams& p) const;  // m/s, 0 when unstable throughout
  std::shared_ptr<const CurvingProblemSetup> s_;
  bool constrained_;
  std::vector<double> baseline_wear_, baseline_flange_;  // the base design's, per scenario (the scales)
};

}  // namespace truckopt
