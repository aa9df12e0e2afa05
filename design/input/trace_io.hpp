// Reference traces for calibration: a CSV file whose first column is time (or distance)
// and whose other columns are output channels by name (objectives/channels.hpp), each with
// its unit in brackets; an optional row starting with `sigma` gives each channel's
// measurement standard deviation in the same units. Lines starting with '#' are comments.
//
//   # lead wheelset and truck warp, recorded on the 2.5 degree curve
//   time [s],ws1_aoa [mrad],truck1_warp [rad]
//   sigma,0.02,1e-5
//   0.000,0.0012,2.1e-6
//
// Values are converted to SI. Every problem is reported as FILE:LINE:COLUMN: what.
#pragma once

#include <optional>
#include <cmath>
#include <string>
#include <vector>

#include "input/units.hpp"

namespace truckopt {

struct ReferenceTrace {
  std::string source;
  bool by_distance = false;               // first column distance (m) instead of time (s)
  std::vector<double> abscissa;           // s or m, strictly increasing
  std::vector<std::string> channels;      // channel names, as in objectives/channels.hpp
  std::vector<std::vector<double>> values;  // values[c][i], SI
  std::vector<std::optional<double>> sigma; // per channel, SI, when the file gives one
};

inline constexpr std::size_t kMinimumTraceRows = 10;
// The smallest sigma a channel may have, in its SI unit (1 nm, 1 nrad, 1 nN, 1 nm/s^2):
// finer than any instrument on a vehicle resolves, and a smaller one divides the residuals
// past what the covariance's Jacobian can hold (1e-300 overflowed it).
inline constexpr double kMinimumSigma = 1e-9;
inline constexpr Domain kSigmaDomain = Domain::positive.plausible(kMinimumSigma, HUGE_VAL);

// The dimension of a channel's SI unit ("m", "N", "m/s^2", "rad" or "").
Dimension channel_dimension(const std::string& unit);

// Throws ConfigError "FILE:LINE:COLUMN: ..." for a file that cannot be used.
ReferenceTrace read_trace(const std::string& path);
ReferenceTrace parse_trace(const std::string& text, const std::string& source);

// Writes a trace in the same format (values in SI, units named).
std::string trace_csv(const ReferenceTrace& t, const std::string& comment);

}  // namespace truckopt
