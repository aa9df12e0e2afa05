// truckopt compare RUN_A RUN_B ...: the question a designer asks after every change. The
// key numbers of several simulate runs side by side (each wheelset's peak lateral normal
// force, angle of attack, L/V and wear work, the car's totals, the status), and their lead
// wheelsets' time histories overlaid against distance, into a folder of its own
// (compare.csv, figures, report.html).
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct CompareArgs {
  std::vector<std::string> runs;  // simulate run folders, two or more
  std::string out;                // empty: runs/<stamp>-compare
  bool no_figures = false;
};

// 0 done, 2 a folder that is no simulate run (one line naming it).
int run_compare(const CompareArgs& args);

}  // namespace truckopt
