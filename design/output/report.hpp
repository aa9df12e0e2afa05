// The files of a simulate run: time histories (CSV) per wheel and per contact patch, summary (JSON), figures (gnuplot).
#pragma once

#include <string>

#include "input/case.hpp"
#include "curving.hpp"
#include "output/run_directory.hpp"
#include "analysis/simulation.hpp"

namespace truckopt {

std::string timeseries_csv(const SimulationResult& r);
// One row per sample, wheelset (1-4), wheel (left/right) and loaded patch (normal force
// above zero), the patches numbered as the contact gives them (0, 1, 2).
std::string patches_csv(const SimulationResult& r);

std::string summary_json(const CurveEntryCase& c, const SimulationResult& r,
                         const CurvingSummary& s);
// Renders the thesis's main plots with gnuplot, each from a datablock in plots.gp of the
// channels it draws (timeseries.csv's digits: plots.gp redraws them on its own); returns
// false (and says why on stderr) if gnuplot is missing or fails: figures are a
// convenience, the data files are the result.
// Every figure is against the distance the car travelled (time on the top axis), with a
// dashed line and the section's name where the lead wheelset enters each section of the
// route, and a red line where a stopped run stopped. Also track_response.png: the lead
// wheelset's irregular rails and cross-level over its flange forces. Wheels are named by
// their rail, high or low in the route's curves when they all turn one way.
bool write_figures(const RunDirectory& dir, const CurveEntryCase& c, const SimulationResult& r);

}  // namespace truckopt
