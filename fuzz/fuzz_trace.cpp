// Any text as a reference trace CSV: a ConfigError naming file, line and column, or a
// trace; never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "input/config_error.hpp"
#include "input/trace_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    truckopt::parse_trace(text, "fuzz.csv");
  } catch (const truckopt::ConfigError&) {
  }
  return 0;
}
