// Any text as a case file: refused with a ConfigError (or another std::exception from a
// contact table it describes), never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "input/case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const YAML::Node doc = truckopt::parse_yaml(text, "fuzz.yaml");
    truckopt::read_case(doc, "fuzz.yaml");
  } catch (const std::exception&) {
  }
  return 0;
}
