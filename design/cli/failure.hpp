// What the user reads when a command ends on an exception: one line, in words (never a raw
// C++ text such as "std::bad_alloc", "stod" or a json type error), and the exit code: 2 for
// bad input (ConfigError, malformed YAML, a value that is not a number, profiles that make
// no contact geometry), 1 for a run that failed (out of memory, anything else).
#pragma once

#include <exception>
#include <string>

namespace truckopt {

// The message, without the "truckopt: " prefix, on one line.
std::string user_message(const std::exception& e);
// 2 for an input error, 1 for running out of memory, `otherwise` for any other failure.
int exit_code(const std::exception& e, int otherwise = 1);
// Prints "truckopt: <message>" on stderr and returns exit_code(e, otherwise).
int report_failure(const std::exception& e, int otherwise = 1);
// The same for a command's own handler, where a failure that is not plainly a run failure
// comes from the command's input (a profile, a folder): report_failure(e, 2).
int report_command_failure(const std::exception& e);
// From now on an exception that escapes everything (a worker thread's, say) prints one line
// and ends the process with code 1 instead of std::terminate's abort.
void install_terminate_handler();

}  // namespace truckopt
