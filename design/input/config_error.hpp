// The one error type of bad user input: a case, study, trace or profile file (or a
// command-line value) that cannot be used. The message names file, line, key and value;
// the CLI prints it as one line and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace truckopt {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // An error about one key: the whole message, the key's path ("run.speed") and what is
  // wrong with its value, without the place ("must be positive, got '-3'"), so that a
  // caller that set the key (a study scenario's `set`) can point at its own line.
  ConfigError(const std::string& message, std::string key, std::string reason)
      : std::runtime_error(message), key_(std::move(key)), reason_(std::move(reason)) {}
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string key_, reason_;
};

}  // namespace truckopt
