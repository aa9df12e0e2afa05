// Running the real truckopt executable from a test (TRUCKOPT_EXE, defined for the design
// tests): its exit code and what it printed on stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "support/files.hpp"

#ifdef TRUCKOPT_EXE
namespace truckopt::testing {

struct CliResult {
  int exit_code;
  std::string err;
};

// `truckopt ARGS`, stdout discarded, stderr kept in a file of `dir`.
inline CliResult run_cli(const std::string& args, const TempFolder& dir) {
  const std::string err_file = (dir / "stderr.txt").string();
  const std::string cmd = std::string(TRUCKOPT_EXE) + " " + args + " > /dev/null 2> " + err_file;
  const int status = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

}  // namespace truckopt::testing
#endif
