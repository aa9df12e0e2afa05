// What the search commands (optimize, pareto, sensitivity) set up before their first
// evaluation, each piece from the one before it: the study's problem, spread over the MPI
// ranks (from here on, leaving releases the other ranks), the output folder, its database
// of evaluations, the resume line an interrupt prints, and the cached problem the search
// asks.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cli/study_args.hpp"
#include "curving_problem.hpp"
#include "evaluation_store.hpp"
#include "input/study.hpp"
#include "mpi_evaluation.hpp"
#include "output/evaluation_db.hpp"
#include "output/run_directory.hpp"

namespace truckopt {

struct StudyRun {
  // `command` names the folder (runs/<time>-<command>) and the resume line.
  StudyRun(const Study& s, const std::string& command, const StudyArgs& a);

  std::unique_ptr<CurvingProblem> problem;
  MpiProblem spread;
  RunDirectory dir;
  std::shared_ptr<EvaluationDatabase> db;
  CachedProblem cached;
  std::vector<std::string> scenario_names;  // the study's, for a failed design's reason
};

}  // namespace truckopt
