// printf's "%.Ne" and "%.Nf", digit for digit, for the time histories' 130,000 numbers a
// curve entry, where std::to_chars with a precision (Ryu printf) took a sixth of a whole
// `truckopt simulate`'s CPU time. The value is scaled by a power of ten in one rounding
// and rounded to an integer; where that rounding could differ from the exact value's (within
// a few ulps of a half, every exact tie among them), and for subnormals, powers of ten
// beyond 10^22 and more than 15 digits or places, std::to_chars with the precision
// writes it.
#pragma once

#include <charconv>

namespace truckopt {

// Writes `v` into [first, last) as std::to_chars(first, last, v, format, places) does,
// for `format` std::chars_format::scientific or std::chars_format::fixed.
std::to_chars_result to_chars_rounded(char* first, char* last, double v, std::chars_format format, int places);

}  // namespace truckopt
