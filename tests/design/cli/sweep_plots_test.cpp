// Tests of design/cli/sweep_plots.cpp: one quantity per axis in engineering units, no line
// across the settings of another swept key, and no legend entry for what did not happen.
#include "cli/sweep_plots.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "curving_metrics.hpp"

namespace truckopt {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A grid of spiral lengths and speeds, plotting a force and an angle.
Sweep grid_sweep() {
  Sweep s;
  s.name = "grid";
  s.keys = {"track.spiral_length", "run.speed"};
  for (const char* l : {"100 ft", "200 ft"})
    for (const char* v : {"40 ft/s", "50 ft/s"}) s.points.push_back({{{"track.spiral_length", l}, {"run.speed", v}}});
  s.plots.push_back({"track.spiral_length", {"ws1_peak_flange_force_N", "ws1_peak_aoa_rad"}, {}, {}});
  return s;
}

SweepPlotData data_of(std::size_t points, std::vector<bool> stopped) {
  SweepPlotData d;
  d.stopped = std::move(stopped);
  d.metrics.assign(points, std::vector<double>(curving_metric_columns().size(), 1.0));
  return d;
}

TEST(SweepPlots, MetricsShowInEngineeringUnitsWithTheirQuantity) {
  EXPECT_EQ(shown_metric("ws1_peak_flange_force_N").unit, "kN");
  EXPECT_EQ(shown_metric("ws1_peak_flange_force_N").quantity, "peak flange force");
  EXPECT_EQ(shown_metric("ws2_peak_aoa_rad").unit, "mrad");
  EXPECT_EQ(shown_metric("ws2_peak_aoa_rad").quantity, "peak angle of attack");
  EXPECT_EQ(shown_metric("ws1_peak_lateral_m").unit, "mm");
  EXPECT_EQ(shown_metric("ws1_peak_lv").unit, "");
  EXPECT_EQ(shown_channel("ws1_flange_force_left", "N").quantity, "lateral normal force, left wheel");
}

// N and rad shared one "value (SI)" axis, on which the angle of attack was a flat line.
TEST(SweepPlots, AForceAndAnAngleGetAPanelEachAndAGridALinePerSetting) {
  const Sweep s = grid_sweep();
  std::vector<std::string> figures;
  const std::string g = sweep_plots_script(s, data_of(4, {false, false, false, false}), figures);
  EXPECT_EQ(figures, std::vector<std::string>{"plot-1.png"});
  EXPECT_NE(g.find("set multiplot layout 2,1"), std::string::npos) << g;
  EXPECT_NE(g.find("set ylabel 'peak flange force (kN)'"), std::string::npos) << g;
  EXPECT_NE(g.find("set ylabel 'peak angle of attack (mrad)'"), std::string::npos) << g;
  EXPECT_EQ(g.find("(SI)"), std::string::npos);
  // A line for each speed in each panel, each of the two spiral lengths: four data blocks
  // of two points.
  EXPECT_EQ(count(g, " << EOD\n"), 4u) << g;
  EXPECT_EQ(count(g, "title 'wheelset 1 peak flange force, speed=40 ft/s'"), 1u) << g;
  EXPECT_EQ(count(g, "title 'wheelset 1 peak flange force, speed=50 ft/s'"), 1u) << g;
  // Nothing stopped: no legend entry says so.
  EXPECT_EQ(g.find("stopped early"), std::string::npos) << g;
  // The force in kN: 1 N is 0.001.
  EXPECT_NE(g.find("100,0.001,0\n"), std::string::npos) << g;
}

TEST(SweepPlots, AStoppedPointIsDrawnApartAndNamedOnlyInItsLine) {
  const Sweep s = grid_sweep();
  std::vector<std::string> figures;
  const std::string g = sweep_plots_script(s, data_of(4, {false, true, false, false}), figures);
  // Point 2 (100 ft, 50 ft/s) stopped: its line in each panel says so, the other line not.
  EXPECT_EQ(count(g, "(run stopped early: peaks up to the stop)"), 2u) << g;
  EXPECT_NE(g.find("speed=50 ft/s (run stopped early"), std::string::npos) << g;
}

// A list (zipped) sweep's other keys follow x: one line, no split.
TEST(SweepPlots, KeysThatMoveWithXMakeOneLine) {
  Sweep s;
  s.name = "list";
  s.keys = {"track.degree_of_curve", "run.speed"};
  s.points = {{{{"track.degree_of_curve", "1 deg"}, {"run.speed", "79 ft/s"}}},
              {{{"track.degree_of_curve", "2 deg"}, {"run.speed", "56 ft/s"}}}};
  s.plots.push_back({"track.degree_of_curve", {"ws1_peak_flange_force_N"}, {}, {}});
  std::vector<std::string> figures;
  const std::string g = sweep_plots_script(s, data_of(2, {false, false}), figures);
  EXPECT_EQ(count(g, " << EOD\n"), 1u) << g;
  EXPECT_EQ(g.find("multiplot"), std::string::npos);
  EXPECT_NE(g.find("set xlabel 'track.degree_of_curve (deg)'"), std::string::npos);
}

// Twelve entries with repeated colours: now each point a colour, each channel a dash, each
// named once.
TEST(SweepPlots, AHistoryOfTwoChannelsNamesEachPointAndEachChannelOnce) {
  Sweep s = grid_sweep();
  s.plots = {{"", {}, {"ws1_flange_force_left", "ws1_flange_force_right"}, {}}};
  std::vector<std::string> figures;
  const std::string g = sweep_plots_script(s, data_of(4, {false, false, false, false}), figures);
  EXPECT_EQ(count(g, "NaN with lines"), 4u + 2u) << g;  // four points, two channels, named once
  EXPECT_EQ(count(g, "notitle"), 8u) << g;
  EXPECT_NE(g.find("dt 2 title 'ws1_flange_force_right'"), std::string::npos) << g;
  EXPECT_NE(g.find("set ylabel 'value (kN)'"), std::string::npos) << g;
}

}  // namespace
}  // namespace truckopt
