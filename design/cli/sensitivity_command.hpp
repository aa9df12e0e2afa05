// truckopt sensitivity STUDY.yaml: which of a study's design variables matter, for every
// metric the study reports (each scenario's wear work and peak lateral normal force, the
// critical speed when the study computes it), by Morris screening or Sobol indices
// (problems/sensitivity.hpp; the study's `sensitivity:` section says which and how many).
// Designs run through the study's evaluator in batches, each committed to evaluations.db as
// it finishes, so --resume loses none. Writes sensitivity.csv, summary.json, a figure per
// metric (mu* against sigma; bars of the indices with their intervals) and report.html.
#pragma once

#include "cli/study_args.hpp"

namespace truckopt {

int run_sensitivity(const StudyArgs& args);

}  // namespace truckopt
