// The figures a parameter sweep declares (sweep_command.hpp's `plots`), as one gnuplot
// script. One quantity per axis, in engineering units (kN, mrad, mm): metrics or channels
// of different units go to panels of their own, stacked. A metric plot draws one line per
// combination of the other swept keys' values when they vary independently of x (a grid),
// so no line joins points of different settings; a point whose run stopped is an open
// circle, in the legend only when one did. Colours are distinct up to ten lines; histories
// of several channels give each point a colour and each channel a dash, each named once.
#pragma once

#include <string>
#include <vector>

#include "cli/sweep_command.hpp"

namespace truckopt {

// What a sweep's figures are drawn from: per point, whether its run stopped early and its
// curving metrics in curving_metric_columns()'s order.
struct SweepPlotData {
  std::vector<bool> stopped;
  std::vector<std::vector<double>> metrics;
};

// The script; `figures` gets the files it draws (plot-1.png, ...).
std::string sweep_plots_script(const Sweep& s, const SweepPlotData& data, std::vector<std::string>& figures);

// How a quantity in SI is shown: "peak flange force", "kN", 1e-3. From a metric column
// ("ws1_peak_flange_force_N") or a channel's name and SI unit.
struct Shown {
  std::string quantity, unit;
  double factor = 1.0;
};
Shown shown_metric(const std::string& column);
Shown shown_channel(const std::string& name, const std::string& si_unit);

}  // namespace truckopt
