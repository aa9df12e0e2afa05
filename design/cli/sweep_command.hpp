// truckopt study: a parameter sweep. A vehicle (a case) run over a list or grid of
// settings of any of its YAML keys, the points in parallel, one CSV row of curving
// metrics per point, the time histories the study keeps, and the plots it declares.
//
//   name: spiral length
//   base: baseline                      # a catalog case or a case YAML (relative path)
//   set: {run.duration: "10 s"}         # fixed overrides (optional)
//   grid:                               # every combination (or list: values zipped)
//     track.spiral_length: {from: 0, to: 300, count: 7, unit: ft}
//     # or a list of values: ["0 ft", "150 ft"]; the key `base` switches the case
//   keep: [ws1_flange_force_left]       # channels whose time histories are kept
//   plots:
//     - {x: track.spiral_length, y: [ws1_peak_flange_force_N]}
//     - {history: [ws1_flange_force_left]}  # every point's, overlaid
//   threads: 2
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cli/study_args.hpp"

namespace truckopt {

struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> settings;  // key, value as written
  std::string label() const;                                  // "key=value, ..."
};

struct SweepPlot {
  std::string x;               // a swept key (metric plot), or empty
  std::vector<std::string> y;  // metric columns of points.csv
  std::vector<std::string> history;  // kept channels (time histories overlaid), or none
  // Two kept channels, the second against the first (a friction element's force against
  // its displacement: its hysteresis loop), one curve a point; or none.
  std::vector<std::string> loop;
};

struct Sweep {
  std::string name;
  std::string source;                  // the study file
  std::string base;                    // the default case (catalog name or path)
  std::vector<std::string> fixed;      // key=value for every point
  // Where each set and swept key is written ("FILE:LINE:COL: key 'set.run.speed'"), so that
  // an error about its value points there, not at the base case.
  std::map<std::string, std::string> written_at;
  std::vector<std::string> keys;       // the swept keys, in order
  std::vector<SweepPoint> points;
  std::vector<std::string> keep;       // channel names
  std::vector<SweepPlot> plots;
  int threads = 1;
};

// The number a swept value starts with ("150 ft": 150), if any.
std::optional<double> leading_number(const std::string& text);

// Throws ConfigError naming file, line and key.
Sweep read_sweep(const std::string& path, const std::vector<std::string>& overrides);

int run_sweep(const StudyArgs& args);

}  // namespace truckopt
