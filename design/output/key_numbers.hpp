// The numbers a designer judges a run by, at the top of its report: for a curve entry each
// wheelset's peak lateral normal (flange) force, angle of attack, L/V and wear work and the
// limits it passes or fails; for an optimisation the objective's change, the best design's
// critical speed, mode and margins; for a front its knee; for a stability run the critical
// speed and mode. Engineering units (kN, mrad, mph beside m/s); every other number of the
// summary follows in the report's full table.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace truckopt {

// The HTML of those numbers (tables with headings), or "" for a summary of no kind known.
std::string key_numbers_html(const nlohmann::json& summary);

}  // namespace truckopt
