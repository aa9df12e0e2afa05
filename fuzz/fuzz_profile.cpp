// Any bytes as a SIMPACK profile (.prw) and as a CSV profile: refused with an error naming
// file and line, or read; never a crash. The readers take paths, so each input goes
// through one temporary file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "input/profile_io.hpp"

namespace {

std::string temporary(const char* extension) {
  return (std::filesystem::temp_directory_path() / ("truckopt_fuzz_" + std::to_string(getpid()) + extension))
      .string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (const char* extension : {".prw", ".csv"}) {
    const std::string path = temporary(extension);
    {
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
      if (extension[1] == 'p')
        truckopt::read_simpack_profile(path);
      else
        truckopt::read_csv_profile(path);
    } catch (const std::exception&) {
    }
    std::remove(path.c_str());
  }
  return 0;
}
