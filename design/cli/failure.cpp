#include "cli/failure.hpp"

#include <cstdlib>
#include <iostream>
#include <new>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "contact/contact_geometry_error.hpp"
#include "contact/profile.hpp"
#include "input/config_error.hpp"

namespace truckopt {
namespace {

// The standard library's conversions name only themselves ("stod", "stoi").
bool is_conversion_text(const std::string& w) {
  for (const char* f : {"stod", "stof", "stold", "stoi", "stol", "stoll", "stoul", "stoull"})
    if (w == f) return true;
  return false;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string user_message(const std::exception& e) {
  const std::string w = e.what();
  if (dynamic_cast<const ConfigError*>(&e)) return one_line(w);
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: the work asked for more memory than this machine gives (a smaller study, grid, "
           "duration or table needs less)";
  if (const auto* y = dynamic_cast<const YAML::Exception*>(&e))
    return one_line("malformed YAML at line " + std::to_string(y->mark.line + 1) + ": " + y->msg);
  if (dynamic_cast<const nlohmann::json::exception*>(&e)) {
    // "[json.exception.type_error.302] type must be number, but is string": keep the words.
    const auto close = w.find("] ");
    return one_line("a JSON value has the wrong type: " + (close == std::string::npos ? w : w.substr(close + 2)));
  }
  if ((dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e)) &&
      is_conversion_text(w))
    return "a value is not a number or is out of range (expected a number)";
  if (w.find("basic_string") != std::string::npos) return "a text value is missing (expected a text)";
  return one_line(w);
}

int exit_code(const std::exception& e, int otherwise) {
  if (dynamic_cast<const ConfigError*>(&e) || dynamic_cast<const YAML::Exception*>(&e) ||
      dynamic_cast<const ContactGeometryError*>(&e) || dynamic_cast<const ProfileError*>(&e))
    return 2;
  if ((dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e)) &&
      is_conversion_text(e.what()))
    return 2;
  if (dynamic_cast<const std::bad_alloc*>(&e)) return 1;
  return otherwise;
}

int report_failure(const std::exception& e, int otherwise) {
  std::cerr << "truckopt: " << user_message(e) << "\n";
  return exit_code(e, otherwise);
}

int report_command_failure(const std::exception& e) { return report_failure(e, 2); }

void install_terminate_handler() {
  std::set_terminate([] {
    std::string what = "internal error: an unexpected failure ended the run";
    if (const std::exception_ptr p = std::current_exception()) {
      try {
        std::rethrow_exception(p);
      } catch (const std::exception& e) {
        what = user_message(e);
      } catch (...) {
      }
    }
    std::cerr << "truckopt: " << what << "\n";
    std::_Exit(1);
  });
}

}  // namespace truckopt
