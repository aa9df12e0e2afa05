// The keys of the study formats (optimize and pareto studies, sweeps, calibrations) as
// data: where each sits, what it takes, its default and what it means. The readers accept
// exactly these keys (each section's `expect` list comes from here, so an undocumented key
// is refused), and `truckopt reference` prints them, so the reference pages cannot drift
// from what is read. A case's keys are case_schema.hpp's.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct FormatKey {
  const char* format;   // "study", "sweep", "calibration"
  const char* section;  // "" the top level, "design[]" each item of a list, "objective", ...
  const char* only;     // "optimize" or "pareto" for one kind of study, else ""
  const char* key;
  const char* takes;    // "text", "speed (m/s, mph, km/h)", "list of ...", ...
  std::string value_default;  // "" for a required key, "—" when absence has a meaning
  const char* meaning;
};

const std::vector<FormatKey>& format_keys();
// The keys of `section` of `format` (for the study, of the kind `kind`: optimize or pareto).
std::vector<std::string> format_section_keys(const std::string& format, const std::string& section,
                                             const std::string& kind = "");

}  // namespace truckopt
