// A CurveEntryCase back to case YAML (config.resolved.yaml of a run folder): every
// parameter actually used, in SI, walking the same schema as the reader
// (case_schema.hpp), so the file can be run again and reads back to the same case (to
// the 10 significant digits written).
#pragma once

#include <string>

#include "input/case.hpp"

namespace truckopt {

std::string resolved_yaml(const CurveEntryCase& c);

}  // namespace truckopt
