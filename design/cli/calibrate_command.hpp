// truckopt calibrate: fit vehicle parameters (friction breakouts) to reference traces with
// Ceres, and say how well the traces determine each.
#pragma once

#include "cli/study_args.hpp"

namespace truckopt {

using CalibrateArgs = StudyArgs;

// Writes fit.json, calibrated.yaml, ceres_report.txt, fit-N.csv and overlay figures.
// Exit code 0, 2 bad input.
int run_calibrate(const CalibrateArgs& args);

}  // namespace truckopt
