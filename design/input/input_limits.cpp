#include "input/input_limits.hpp"

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "input/case.hpp"
#include "input/config_error.hpp"

namespace truckopt {

namespace {

std::string size_limit(std::size_t limit) {
  return limit % (1u << 20) == 0 ? fmt::format("{} MiB", limit >> 20) : fmt::format("{} bytes", limit);
}

}  // namespace

void check_input_file(const std::string& path, std::size_t limit, const char* kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw ConfigError(path + ": cannot open file");
  // /dev/zero or a FIFO never ends, a folder has no text: refuse them before reading.
  if (!fs::is_regular_file(st)) throw ConfigError(path + ": not a regular file (expected a text file)");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > limit)
    throw ConfigError(fmt::format("{}: {} bytes, more than the limit of {} for {} "
                                  "(a fixed limit: no case, study, trace or profile needs more)",
                                  path, size, size_limit(limit), kind));
}

std::string read_input_file(const std::string& path, std::size_t limit, const char* kind) {
  check_input_file(path, limit, kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  // Read at most one byte past the cap: a file that grew after the check is still refused.
  std::string text(limit + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > limit)
    throw ConfigError(fmt::format("{}: more than the limit of {} for {} (a fixed limit)", path,
                                  size_limit(limit), kind));
  return text;
}

void check_text(const std::string& text, const std::string& source) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return;
  const std::size_t line_start = text.rfind('\n', nul);  // nul is no newline: rfind from it is safe
  const std::size_t column = line_start == std::string::npos ? nul : nul - line_start - 1;
  const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n') + 1;
  throw ConfigError(source + ":" + std::to_string(line) + ":" + std::to_string(column + 1) +
                    ": a NUL byte (expected text: is this a binary or damaged file?)");
}

void check_run_size(const CurveEntryCase& c, const std::string& where) {
  const SimulationOptions& s = c.simulation;
  // The smallest fixed step the integrator takes (rk4-thesis: its on-flange step).
  double step = 0.0;
  const char* step_key = "";
  if (s.integrator == IntegratorKind::rk4) {
    step = s.rk4_step;
    step_key = "run.rk4_step";
  } else if (s.integrator == IntegratorKind::rk4_thesis) {
    step = std::min(s.thesis_off_flange_step, s.thesis_on_flange_step);
    step_key = "run.thesis_on_flange_step";
  }
  if (step > 0.0) {
    const double steps = s.duration / step;
    if (!(steps <= kMaxIntegrationSteps))
      throw ConfigError(fmt::format("{}: key 'run.duration': {:g} s at a step of {:g} s ({}) is {:.3g} integration "
                                    "steps, more than the limit of {:.0f} a run (a fixed limit: shorten run.duration "
                                    "or lengthen the step)",
                                    where, s.duration, step, step_key, steps, kMaxIntegrationSteps));
  }
  const double samples = s.duration / s.output_interval;
  if (!(samples <= kMaxOutputSamples))
    throw ConfigError(fmt::format("{}: key 'run.duration': {:g} s at run.output_interval {:g} s is {:.3g} output "
                                  "samples, more than the limit of {:.0f} a run (a fixed limit: shorten run.duration "
                                  "or lengthen run.output_interval)",
                                  where, s.duration, s.output_interval, samples, kMaxOutputSamples));
}

long long parse_whole_number(const std::string& option, const std::string& text, long long lo, long long hi) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double x = text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ? NAN : std::strtod(begin, &end);
  // The range is checked on the double, before any cast: 1e30 and -1 do not wrap.
  if (!(end == begin + text.size() && x == std::floor(x) && x >= static_cast<double>(lo) &&
        x <= static_cast<double>(hi)))
    throw ConfigError(fmt::format("{} '{}': expected a whole number from {} to {}", option, text, lo, hi));
  return static_cast<long long>(x);
}

}  // namespace truckopt
