#include "module_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "calibration.hpp"
#include "ipopt_solver.hpp"
#include "mpi_evaluation.hpp"
#include "pagmo_module.hpp"

namespace truckopt {
namespace {

// Whether a library whose file name holds `name` is mapped into this process.
bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find(name) != std::string::npos) return true;
  return false;
}

// 0 when no solver library is mapped before its module opens and each is after; else 1,
// with the library named on stderr. Ceres is linked statically into its module (Debian
// ships libceres.a): its glog stands for it.
int libraries_load_with_their_modules() {
  const char* const libraries[] = {"libipopt", "libglog", "libmpi.so", "libpagmo"};
  for (const char* l : libraries)
    if (mapped(l)) {
      std::cerr << l << " was loaded before its module";
      return 1;
    }
  ipopt_module();
  ceres_module();
  mpi_module();
  pagmo_module();
  for (const char* l : libraries)
    if (!mapped(l)) {
      std::cerr << l << " was not loaded by its module";
      return 1;
    }
  return 0;
}

// The point of the modules: no process loads a solver library before it needs it, and
// each module brings its own when opened. In a fresh process (the threadsafe death-test
// style runs this test alone in a new one), so that no earlier test has opened one.
TEST(ModuleLoader, EachSolverLibraryLoadsWithItsModuleAndNotBefore) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::exit(libraries_load_with_their_modules()), ::testing::ExitedWithCode(0), "");
}

TEST(ModuleLoader, AModuleThatIsNotThereIsAnErrorNamingItAndWhatNeedsIt) {
  try {
    module_symbol("libtruckopt_absent.so", "truckopt_absent_module", "the absent solver");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the absent solver needs the module"), std::string::npos) << what;
    EXPECT_NE(what.find("libtruckopt_absent.so"), std::string::npos) << what;
  }
}

TEST(ModuleLoader, AModuleWithoutTheEntryIsAnErrorNamingTheEntry) {
  try {
    module_symbol("libtruckopt_ipopt.so", "truckopt_no_such_entry", "a test");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no entry point truckopt_no_such_entry"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truckopt
