// The table of curving metrics a parameter sweep reports for every point (the columns of
// points.csv and the "metrics" of its summary.json): each a named column, its SI unit in
// the name, read from a run's CurvingSummary. Per wheelset first (ws1_..., lead wheelset
// of the lead truck first), then the car's totals. Like channels(), a fixed list.
#pragma once

#include <string>
#include <vector>

#include "curving.hpp"

namespace truckopt {

struct CurvingMetricColumn {
  std::string column;  // e.g. "ws1_peak_flange_force_N", "total_wear_work_J"
  double (*of)(const CurvingSummary&, int wheelset);
  int wheelset = 0;    // 0-based, for the per-wheelset metrics (unused for the totals)
  double value(const CurvingSummary& s) const { return of(s, wheelset); }
};

// Every metric, in points.csv's order.
const std::vector<CurvingMetricColumn>& curving_metrics();
// Their column names, in the same order.
const std::vector<std::string>& curving_metric_columns();
// The metric named `column`, or nullptr.
const CurvingMetricColumn* find_curving_metric(const std::string& column);

}  // namespace truckopt
