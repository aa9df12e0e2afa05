// Any text as a study file, read as the kind its keys suggest (an optimisation, a Pareto or
// a sweep study): refused with an exception naming what is wrong, or read; never a crash,
// hang or sanitizer report. Reading builds the cases (and their contact tables, about a
// second each under the sanitizers: hence one kind per input) but runs nothing.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "cli/sweep_command.hpp"
#include "input/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("truckopt_fuzz_study_" + std::to_string(getpid()) + ".yaml"))
          .string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto has = [&](const char* key) { return text.find(key) != std::string::npos; };
  try {
    if (has("grid:") || has("list:"))
      truckopt::read_sweep(path, {});
    else
      truckopt::read_study(path, {}, has("pareto:") ? truckopt::StudyKind::pareto : truckopt::StudyKind::optimize);
  } catch (const std::exception&) {
  }
  std::remove(path.c_str());
  return 0;
}
