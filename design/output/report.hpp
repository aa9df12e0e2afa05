// The files of a simulate run: time histories (CSV), summary (JSON), figures (gnuplot).
#pragma once

#include <string>

#include "input/case.hpp"
#include "curving.hpp"
#include "output/run_directory.hpp"
#include "analysis/simulation.hpp"

namespace truckopt {

std::string timeseries_csv(const SimulationResult& r);
std::string summary_json(const CurveEntryCase& c, const SimulationResult& r,
                         const CurvingSummary& s);
// Renders the thesis's main plots from timeseries.csv with gnuplot; returns false (and
// says why on stderr) if gnuplot is missing or fails: figures are a convenience, the data
// files are the result.
bool write_figures(const RunDirectory& dir);

}  // namespace truckopt
