// Numeric command-line options, checked here rather than by CLI11: CLI11 reads "inf",
// "nan" and "1e999" (as inf) into a double, and words a failed conversion about itself
// ("Could not convert: --step = abc"). A quantity takes units as a case file does ("56.5
// in"). A bad value is a ConfigError naming the option, the value and what was expected
// (one line, exit 2).
#pragma once

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "input/case_schema.hpp"
#include "input/config_error.hpp"
#include "input/input_notes.hpp"
#include "input/units.hpp"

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

// `text` as a quantity of dimension `d` in SI: a number with a unit ("56.5 in", "40 mph"),
// as in a case file, or a bare number, read in SI with a note saying so (input_notes.hpp).
inline double parse_option_quantity(const std::string& option, const std::string& text, Dimension d,
                                    const std::string& expected) {
  if (d == dim::none) return parse_finite_number(option, text, expected);
  double x = NAN;
  try {
    x = parse_quantity(text, d);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(option + " '" + text + "': " + e.what() + " (expected " + expected + ")");
  }
  if (!std::isfinite(x)) throw ConfigError(option + " '" + text + "': expected " + expected);
  add_input_note(bare_number_note(option + " " + text, text, d));
  return x;
}

// An option NAME whose value goes through parse_option_quantity into `target` (a double or
// a std::optional<double>).
template <class Target>
CLI::Option* add_number_option(CLI::App* app, const std::string& name, Target& target, const std::string& help,
                               const std::string& expected, Dimension d = dim::none) {
  return app->add_option_function<std::string>(
      name,
      [&target, name, expected, d](const std::string& text) { target = parse_option_quantity(name, text, d, expected); },
      help);
}

// The same for an option that stands for a case key (`group`.`key` of case_schema.hpp,
// e.g. contact.placement rail_cant for --cant): its value has the key's units and is
// checked against the key's plausible range, as the case file's would be.
template <class Target>
CLI::Option* add_case_number_option(CLI::App* app, const std::string& name, Target& target, const std::string& help,
                                    const std::string& group, const std::string& key) {
  const CaseKey* k = nullptr;
  for (const CaseKey& c : case_keys())
    if (c.group == group && c.key == key) k = &c;
  if (!k) throw std::logic_error("broken invariant: no case key " + group + " " + key);
  return app->add_option_function<std::string>(
      name,
      [&target, name, k](const std::string& text) {
        const double x = parse_option_quantity(name, text, k->dimension,
                                               describe(k->dimension) + ", " + k->domain.describe_plausible(k->dimension));
        if (!k->domain.is_plausible(x))
          throw ConfigError(name + " '" + text + "': " + k->domain.requirement(x, k->dimension) + " (as " +
                            k->group + "." + k->key + " in a case)");
        target = x;
      },
      help);
}

}  // namespace truckopt
