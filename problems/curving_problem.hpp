// The curving design problem: a design's runs over a scenario set, reduced to what the
// optimiser minimises. Three modes, one class each, over one common base:
//   PenalisedCurvingProblem    one objective, the critical speed and the L/V limit added
//                              to it as penalties, each with its own weight;
//   ConstrainedCurvingProblem  one objective, the critical speed and the L/V limit as
//                              inequality constraints g <= 0;
//   TradeoffCurvingProblem     two or three objectives (a Pareto front), the L/V limit as
//                              a constraint.
// make_curving_problem picks the mode a study asks for. Every evaluation fills in a typed
// Outcome (per-scenario metrics and statuses, critical speed, sustained L/V, margins).
// Problems are cheap to copy: the setup is shared, the baselines are a few numbers.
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
// weighted_sum: sum of w_i g_i; mean: sum of w_i g_i / sum of w_i (a scenario set of
// equally likely realisations, e.g. irregular track of several seeds); worst_case: max g_i;
// percentile: the weighted percentile (aggregate.hpp), e.g. the 90th over seeds; ks: the
// Kreisselmeier-Steinhauser smooth maximum.
enum class Aggregate { weighted_sum, worst_case, ks, mean, percentile };
const char* to_string(Aggregate a);  // as a study names it

struct CurvingProblemSetup {
  CurvingProblemSetup(VehicleParams base_car, DesignSpace design, std::vector<Scenario> runs)
      : base(std::move(base_car)), space(std::move(design)), scenarios(std::move(runs)) {}
  VehicleParams base;
  DesignSpace space;
  std::vector<Scenario> scenarios;
  CurvingMetric metric = CurvingMetric::wear_work;
  Aggregate aggregate = Aggregate::weighted_sum;
  double ks_rho = 50.0;             // for Aggregate::ks, on metrics scaled by the baseline's
  double percentile = 90.0;         // for Aggregate::percentile, in percent
  double target_speed = 0.0;        // m/s; 0: no critical-speed term
  double speed_penalty_weight = 10.0;     // of critical_speed_penalty (penalised mode)
  std::shared_ptr<const ContactTable> stability_table;  // profile for the critical speed
  // Its elastic contact, for a car whose creep convention is patch (with_table_creep).
  std::shared_ptr<const WheelRailSide> stability_elastic;
  CriticalSpeedOptions stability;
  double l_over_v_limit = 0.0;      // 0: none; else the 50 ms sustained wheel L/V must stay
                                    // below it on every scenario
  double l_over_v_penalty_weight = 10.0;  // of (L/V / limit - 1)^2 above the limit (penalised mode)
  double failure_value = 100.0;     // a design whose run fails scores this (baseline = 1)
  std::vector<TradeoffObjective> objectives;  // two or three: a multi-objective problem
                                              // (metric and target speed then unused)
  int threads = 1;                  // scenarios of one design, or designs of a batch
  // False, with the reason in *why, when the setup cannot make a problem (no scenarios, a
  // trade-off of one objective, a critical speed without a contact table, a negative
  // weight...).
  bool IsValid(std::string* why) const;
};

// What the three modes share: the base design's runs (the scales), a design's runs and
// their outcome, the aggregate and the critical speed. A mode says only how those become
// the fitness.
class CurvingProblem : public Problem {
 public:
  std::vector<double> fitness(const std::vector<double>& unit) const override;
  std::vector<double> fitness(const std::vector<double>& unit, Outcome& outcome) const override;
  // Designs in parallel (one thread each), the scenarios of each in turn.
  std::vector<Evaluation> batch_fitness(const std::vector<std::vector<double>>& xs,
                                        const EvaluationFinished& finished = {}) const override;
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const override;
  // The fitness of a car outside the design space (a conventional truck to compare with),
  // on the same scenarios and scales.
  std::vector<double> vehicle_fitness(const VehicleParams& p, Outcome& outcome) const {
    return evaluate_vehicle(p, outcome, s_->threads);
  }
  const std::vector<double>& baseline_metrics() const {
    return s_->metric == CurvingMetric::wear_work ? baseline_wear_ : baseline_flange_;
  }
  const CurvingProblemSetup& setup() const { return *s_; }

 protected:
  // Checks the setup (IsValid, and that a constrained single objective has a limit to
  // constrain) and runs the base design; throws std::invalid_argument.
  CurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup, bool constrained);
  // The fitness of car `p` whose runs are `runs`, filling in the outcome's critical speed,
  // L/V and margins (its scenarios are already there).
  virtual std::vector<double> score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                                    Outcome& outcome) const = 0;
  // The aggregate over the scenarios of the metric scaled by the baseline's; a failed run
  // scores the failure value.
  double aggregate(const std::vector<ScenarioResult>& runs, CurvingMetric m) const;
  // The critical speed of `p` into the outcome; returns v_c in m/s (0 when unstable
  // throughout), and the margin 1 - v_c / v_target when a target is set.
  double critical_speed_of(const VehicleParams& p, Outcome& outcome) const;
  // The largest sustained L/V over the runs into the outcome with its margin
  // L/V / limit - 1 (the excess), which it returns. Only with an L/V limit.
  double l_over_v_excess(const std::vector<ScenarioResult>& runs, Outcome& outcome) const;
  static bool any_failed(const std::vector<ScenarioResult>& runs);
  std::shared_ptr<const CurvingProblemSetup> s_;

 private:
  std::vector<double> evaluate_vehicle(const VehicleParams& p, Outcome& outcome, int threads) const;
  std::vector<double> baseline_wear_, baseline_flange_;  // the base design's, per scenario (the scales)
};

// Minimise the aggregate of metric / baseline metric over the scenarios, plus
// speed_penalty_weight * critical_speed_penalty when a target speed is set and
// l_over_v_penalty_weight * max(0, L/V / limit - 1)^2 with an L/V limit.
class PenalisedCurvingProblem final : public CurvingProblem {
 public:
  explicit PenalisedCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup);

 private:
  std::vector<double> score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                            Outcome& outcome) const override;
};

// Minimise the same aggregate subject to 1 - v_c / v_target <= 0 (with a target speed) and
// L/V / limit - 1 <= 0 (with an L/V limit; 1 when a run failed), in that order.
class ConstrainedCurvingProblem final : public CurvingProblem {
 public:
  // Throws std::invalid_argument without a target speed or an L/V limit.
  explicit ConstrainedCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup);
  std::size_t get_nic() const override { return (s_->target_speed > 0 ? 1 : 0) + (s_->l_over_v_limit > 0 ? 1 : 0); }

 private:
  std::vector<double> score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                            Outcome& outcome) const override;
};

// The setup's objectives (-v_c in m/s, or a curving metric's aggregate), with the L/V
// limit as a constraint (pagmo's multi-objective methods turn it into their penalty).
// The metric and target speed are unused.
class TradeoffCurvingProblem final : public CurvingProblem {
 public:
  explicit TradeoffCurvingProblem(std::shared_ptr<const CurvingProblemSetup> setup);
  std::size_t get_nic() const override { return s_->l_over_v_limit > 0 ? 1 : 0; }
  std::size_t get_nobj() const override { return s_->objectives.size(); }

 private:
  std::vector<double> score(const VehicleParams& p, const std::vector<ScenarioResult>& runs,
                            Outcome& outcome) const override;
};

// The mode a study asks for: a trade-off when it lists objectives, else constrained or
// penalised as `constrained` says.
std::unique_ptr<CurvingProblem> make_curving_problem(std::shared_ptr<const CurvingProblemSetup> setup,
                                                     bool constrained);

}  // namespace truckopt
