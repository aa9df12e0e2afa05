// Physical quantities at the boundary: a YAML value is either a plain number in SI or a
// string "number unit" such as "38e6 lbf/ft", "2.46 ft", "76.6 slug" or "9318 ft-lb-sec/rad".
// Units multiply with '*' or '-' (the thesis writes "ft-lb"), divide with '/', and take
// powers as "^2" or a trailing digit ("ft2"). "lb" is the pound-force, as everywhere in the
// thesis; pound-mass is "lbm".
#pragma once

#include <string>

#include "quantity.hpp"  // Dimension and the named dimensions (dim::)

namespace truckopt {

std::string describe(Dimension d);  // e.g. "force (N)"

// Parses "value unit" (or a plain number) into SI. Throws std::invalid_argument with a
// message saying what was wrong; the caller adds file, line and key.
double parse_quantity(const std::string& text, Dimension expected);

}  // namespace truckopt
