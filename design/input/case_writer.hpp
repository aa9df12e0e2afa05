// A CurveEntryCase back to case YAML (config.resolved.yaml of a run folder): every
// parameter actually used, in SI, walking the same schema as the reader
// (case_schema.hpp), so the file can be run again and reads back to the same case (to
// the 10 significant digits written).
#pragma once

#include <optional>
#include <string>

#include "input/case.hpp"

namespace truckopt {

// With `folder` (the one the file is written in), its paths are relative to it, so that the
// run folder can move with the data beside it; without, as the case holds them (relative to
// the working directory, or absolute).
std::string resolved_yaml(const CurveEntryCase& c, const std::optional<std::string>& folder = std::nullopt);

}  // namespace truckopt
