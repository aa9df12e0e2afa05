// Numeric command-line options, checked here rather than by CLI11: CLI11 reads "inf",
// "nan" and "1e999" (as inf) into a double, and words a failed conversion about itself
// ("Could not convert: --step = abc"). A bad value is a ConfigError naming the option, the
// value and what was expected (one line, exit 2).
#pragma once

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "input/config_error.hpp"

namespace truckopt {

// `text` as a finite number, else ConfigError "OPTION 'TEXT': expected EXPECTED".
inline double parse_finite_number(const std::string& option, const std::string& text, const std::string& expected) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double x = text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ? NAN : std::strtod(begin, &end);
  if (!(end == begin + text.size() && std::isfinite(x)))
    throw ConfigError(option + " '" + text + "': expected " + expected);
  return x;
}

// An option NAME whose value goes through parse_finite_number into `target` (a double or
// a std::optional<double>).
template <class Target>
CLI::Option* add_number_option(CLI::App* app, const std::string& name, Target& target, const std::string& help,
                               const std::string& expected) {
  return app->add_option_function<std::string>(
      name, [&target, name, expected](const std::string& text) { target = parse_finite_number(name, text, expected); },
      help);
}

}  // namespace truckopt
