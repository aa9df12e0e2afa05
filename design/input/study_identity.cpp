#include "input/study_identity.hpp"

#include <cstdint>

#include <fmt/format.h>

#include "input/case_writer.hpp"

namespace truckopt {
namespace {

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += fmt::format("{:.17g},", x);
  return s;
}


std::string objective_text(const CurvingProblemSetup& s, bool constrained) {
  std::string t = fmt::format("metric: {}\naggregate: {}\nks_rho: {:.17g}\n",
                              s.metric == CurvingMetric::wear_work ? "wear_work" : "peak_flange_force",
                              to_string(s.aggregate), s.ks_rho);
  // Only a percentile's study names its percent, so the identities of earlier studies (and
  // the databases they resume) stay as they were.
  if (s.aggregate == Aggregate::percentile) t += fmt::format("percentile: {:.17g}\n", s.percentile);
  t += fmt::format("target_speed_m_s: {:.17g}\nspeed_penalty_weight: {:.17g}\n", s.target_speed,
                   s.speed_penalty_weight);
  t += fmt::format("l_over_v_limit: {:.17g}\nl_over_v_penalty_weight: {:.17g}\n", s.l_over_v_limit,
                   s.l_over_v_penalty_weight);
  t += fmt::format("treatment: {}\nfailure_value: {:.17g}\nobjectives:", constrained ? "constraint" : "penalty",
                   s.failure_value);
  for (TradeoffObjective o : s.objectives) t += " " + to_string(o);
  const CriticalSpeedOptions& c = s.stability;
  const std::string method = c.method == CriticalSpeedOptions::Method::linear      ? std::string("linear")
                             : c.method == CriticalSpeedOptions::Method::nonlinear ? std::string("nonlinear")
                                                                                   : fmt::format("track class {} seed {}", c.track_class, c.track_seed);
  t += fmt::format("\ncritical_speed: {} {:.17g}..{:.17g} m/s, {} points, conicity amplitude {:.17g} m ({})\n",
                   method, c.v_low, c.v_high,
                   c.scan_points, c.linearisation.conicity_amplitude,
                   c.linearisation.profile == LinearisationOptions::Profile::table_slopes ? "table slopes"
                                                                                          : "equivalent conicity");
  const HuntingOptions& h = c.hunting;
  t += fmt::format("hunting: {:.17g} m, {:.17g} s, window {:.17g} s, cycle {:.17g} m, {:.17g}, {:.17g} m/s\n",
                   h.disturbance, h.duration, h.window, h.limit_cycle_amplitude, h.persistence, h.tolerance);
  return t;
}

}  // namespace

std::string identity_digest(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

std::string canonical_scenario(const Scenario& s, const CurveEntryCase& c) {
  const ContactTableData& t = c.contact_table;
  const std::string table = numbers(t.y) + numbers(t.r_left) + numbers(t.r_right) + numbers(t.delta_left) +
                            numbers(t.delta_right) + numbers(t.roll);
  return fmt::format("weight: {:.17g}\ncontact table digest: {}\n", s.weight, identity_digest(table)) +
         resolved_yaml(c);
}

StudyIdentity study_identity(const CurvingProblemSetup& setup, bool constrained, const CurveEntryCase& base,
                             const std::vector<std::string>& scenarios) {
  StudyIdentity id;
  id.push_back({"base case", resolved_yaml(base)});
  std::string names;
  for (const Scenario& s : setup.scenarios) names += fmt::format("'{}' weight {:.17g}\n", s.name, s.weight);
  id.push_back({"scenarios", names});
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    id.push_back({"scenario '" + setup.scenarios[i].name + "'", scenarios[i]});
  std::string space;
  for (const DesignVariable& v : setup.space.variables())
    space += fmt::format("{} {} {:.17g}..{:.17g} {}\n", v.name, v.path, v.lower, v.upper, v.log_scale ? "log" : "linear");
  id.push_back({"design space", space});
  id.push_back({"objective", objective_text(setup, constrained)});
  return id;
}

}  // namespace truckopt
