// A wheel and a rail profile, fuzzed, through the whole contact path: reading (SIMPACK or
// CSV), placement on the track, a small rigid-contact table, the interpolated table and
// its equivalent conicity. Refused with an exception or solved; never a crash, hang or
// sanitizer report, whatever the geometry. An input is the wheel file, a line "%%", then
// the rail file; a text holding "spline.begin" is read as SIMPACK, any other as CSV.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "contact/conicity.hpp"
#include "input/profile_table.hpp"

namespace {

std::string write_temporary(const std::string& text, const char* role, const char* simpack_extension) {
  const bool simpack = text.find("spline.begin") != std::string::npos;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("truckopt_fuzz_contact_" + std::to_string(getpid()) + role +
                             (simpack ? simpack_extension : ".csv")))
                               .string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find("\n%%\n");
  if (split == std::string::npos) return 0;
  truckopt::ProfilePair pair;
  pair.wheel_file = write_temporary(input.substr(0, split), "_wheel", ".prw");
  pair.rail_file = write_temporary(input.substr(split + 4), "_rail", ".prr");
  // A few rows each side keep one input fast; the search itself is the one of a full table.
  pair.options.max_shift = 4e-3;
  pair.options.step = 5e-4;
  try {
    const truckopt::ProfileTable pt = truckopt::build_profile_table(pair);
    const truckopt::ContactTable table(pt.table.data);
    truckopt::equivalent_conicity(table, 2e-3);
  } catch (const std::exception&) {
  }
  std::remove(pair.wheel_file.c_str());
  std::remove(pair.rail_file.c_str());
  return 0;
}
