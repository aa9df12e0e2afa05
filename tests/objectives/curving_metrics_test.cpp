// The table of curving metrics of a sweep (objectives/curving_metrics.cpp): its columns,
// in points.csv's order, each reading its own field of a curving summary.
#include "curving_metrics.hpp"

#include <gtest/gtest.h>

#include <set>

namespace truckopt {
namespace {

TEST(CurvingMetrics, SevenPerWheelsetThenTheCarsTwoTotals) {
  const auto& m = curving_metrics();
  ASSERT_EQ(m.size(), 7u * kWheelsetCount + 2);
  EXPECT_EQ(m.front().column, "ws1_peak_flange_force_N");
  EXPECT_EQ(m[7].column, "ws2_peak_flange_force_N");
  EXPECT_EQ(m[m.size() - 2].column, "peak_flange_force_N");
  EXPECT_EQ(m.back().column, "total_wear_work_J");
  EXPECT_EQ(std::set<std::string>(curving_metric_columns().begin(), curving_metric_columns().end()).size(),
            m.size());  // no two columns alike
  EXPECT_EQ(find_curving_metric("nonsense"), nullptr);
}

TEST(CurvingMetrics, EachColumnReadsItsOwnWheelsetsField) {
  CurvingSummary s;
  for (int i = 0; i < kWheelsetCount; ++i) {
    s.wheelsets[i].peak_flange_force = 1000.0 * (i + 1);
    s.wheelsets[i].wear_work = 10.0 * (i + 1);
    s.wheelsets[i].peak_l_over_v = 0.1 * (i + 1);
  }
  s.peak_flange_force = 4321.0;
  s.total_wear_work = 99.0;
  EXPECT_EQ(find_curving_metric("ws3_peak_flange_force_N")->value(s), 3000.0);
  EXPECT_EQ(find_curving_metric("ws2_wear_work_J")->value(s), 20.0);
  EXPECT_EQ(find_curving_metric("ws4_peak_lv")->value(s), 0.1 * 4);
  EXPECT_EQ(find_curving_metric("peak_flange_force_N")->value(s), 4321.0);
  EXPECT_EQ(find_curving_metric("total_wear_work_J")->value(s), 99.0);
}

}  // namespace
}  // namespace truckopt
