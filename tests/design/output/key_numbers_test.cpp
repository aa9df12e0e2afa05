// The report's first numbers (design/output/key_numbers.cpp): what a designer judges, in
// engineering units, with the limits passed or failed; not the summary flattened
// alphabetically (integrator counters beside the peak flange force, AoA as 0.00198964 rad).
#include "output/key_numbers.hpp"

#include <gtest/gtest.h>

namespace truckopt {
namespace {

using nlohmann::json;

json curve_entry() {
  json w1 = {{"wheelset", 1}, {"peak_flange_force_N", 10420.0}, {"peak_aoa_rad", 0.00198964},
             {"peak_lv", 0.213}, {"wear_work_J", 2867.0}, {"min_wheel_load_ratio", 0.99},
             {"first_flange_contact_s", 1.35}, {"nadal_exceeded_50ms", false}, {"nadal_exceeded_5ft", false}};
  json w2 = w1;
  w2["wheelset"] = 2;
  w2["nadal_exceeded_5ft"] = true;  // over Nadal's limit for 5 ft
  w2["min_wheel_load_ratio"] = 0.05;  // below 10 % of its static load
  return {{"status", "ok"}, {"speed_mps", 15.24}, {"peak_flange_force_N", 10420.0}, {"total_wear_work_J", 5655.0},
          {"curve", {{"degree_of_curve_deg", 2.5}, {"cant_deficiency_rad", 0.05}}},
          {"integrator", {{"accepted_steps", 812}}}, {"wheelsets", {w1, w2}}};
}

TEST(KeyNumbers, ACurveEntryLeadsWithEachWheelsetsForcesInEngineeringUnitsAndItsVerdicts) {
  const std::string h = key_numbers_html(curve_entry());
  EXPECT_NE(h.find("15.24 m/s (34.1 mph)"), std::string::npos) << h;
  EXPECT_NE(h.find("<td>10.42</td><td>1.99</td><td>0.213</td>"), std::string::npos) << h;  // kN, mrad
  EXPECT_NE(h.find("cant deficiency 3.00 in"), std::string::npos) << h;  // 0.05 rad on 60 in
  EXPECT_EQ(h.find("accepted_steps"), std::string::npos);                 // counters come later
  // Wheelset 1 passes both limits; wheelset 2 fails both.
  const std::size_t row2 = h.find("<tr><td>2</td>");
  ASSERT_NE(row2, std::string::npos);
  EXPECT_EQ(h.find("fail", 0) > row2, true) << h;
  EXPECT_NE(h.find("fail", row2), std::string::npos);
  EXPECT_NE(h.find("49 CFR 238 Appendix C"), std::string::npos);
}

TEST(KeyNumbers, AnOptimisationGivesTheBestDesignsCriticalSpeedMarginsAndUnits) {
  const json s = {{"baseline_objective", 4.0}, {"best_objective", 3.0},
                  {"solver", {{"algorithm", "bobyqa"}, {"status", "converged: the design moved less than its tolerance (code 4)"}}},
                  {"best_critical_speed", {{"speed_m_s", 25.7}, {"status", "found"}, {"frequency_Hz", 1.07}, {"mode", "carbody lateral 71 %"}}},
                  {"best_margins", {{"critical_speed", {{"g", 0.27}, {"holds", false}}}}},
                  {"best_design", {{"k_S", 1.589e6}}}, {"best_design_units", {{"k_S", "N/m"}}}};
  const std::string h = key_numbers_html(s);
  EXPECT_NE(h.find("4 → 3 (-25.0 %)"), std::string::npos) << h;
  EXPECT_NE(h.find("25.70 m/s (57.5 mph), carbody lateral 71 %"), std::string::npos) << h;
  EXPECT_NE(h.find("fail</b> (margin g = 0.27"), std::string::npos) << h;
  EXPECT_NE(h.find("1.589e+06 N/m"), std::string::npos) << h;
  EXPECT_EQ(key_numbers_html(json{{"unrelated", 1}}), "");
}

}  // namespace
}  // namespace truckopt
