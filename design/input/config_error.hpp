// The one error type of bad user input: a case, study, trace or profile file (or a
// command-line value) that cannot be used. The message names file, line, key and value;
// the CLI prints it as one line and exits with code 2.
#pragma once

#include <stdexcept>

namespace truckopt {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace truckopt
