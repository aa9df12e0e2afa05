#include "module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <exception>
#include <stdexcept>

#include "calibration.hpp"
#include "ipopt_solver.hpp"
#include "mpi_evaluation.hpp"
#include "nlopt_solver.hpp"
#include "pagmo_module.hpp"

namespace truckopt {

namespace {

// The folder of the running executable (the modules are built beside it).
std::string executable_folder() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  const std::string exe(path, static_cast<std::size_t>(n));
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

}  // namespace

void* module_symbol(const std::string& file, const char* entry, const char* needed_for) {
  const std::string beside = executable_folder() + "/" + file;
  void* handle = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);  // LD_LIBRARY_PATH
  if (!handle)
    throw std::runtime_error(std::string(needed_for) + " needs the module " + beside + ", which did not load: " +
                             dlerror());
  // A program that carries its own C++ runtime (cmake/archives_in_executables.cmake) meets
  // the shared one here, brought by the module's libraries: that copy gets the program's
  // terminate handler too, so that an exception escaping a thread of theirs ends the run in
  // one line as well (saying only that an internal error ended it: the handler runs on the
  // program's copy, which does not see the other's exception). A program that set none
  // (the tests) leaves the other copy its own, which names the exception. Where both are
  // one runtime this sets the handler it already has.
  using SetTerminate = std::terminate_handler (*)(std::terminate_handler) noexcept;
#if defined(__GLIBCXX__)
  const bool own_handler = std::get_terminate() != &__gnu_cxx::__verbose_terminate_handler;
#else
  const bool own_handler = true;
#endif
  if (const auto set = reinterpret_cast<SetTerminate>(dlsym(handle, "_ZSt13set_terminatePFvvE")); set && own_handler)
    set(std::get_terminate());
  void* symbol = dlsym(handle, entry);
  if (!symbol) throw std::runtime_error(beside + ": no entry point " + entry);
  return symbol;
}

const PagmoModule& pagmo_module() {
  return open_module<PagmoModule>("libtruckopt_pagmo.so", "truckopt_pagmo_module", "the Pareto front");
}
const NloptModule& nlopt_module() {
  return open_module<NloptModule>("libtruckopt_nlopt.so", "truckopt_nlopt_module", "NLopt");
}
const IpoptModule& ipopt_module() {
  return open_module<IpoptModule>("libtruckopt_ipopt.so", "truckopt_ipopt_module", "Ipopt");
}
const CeresModule& ceres_module() {
  return open_module<CeresModule>("libtruckopt_ceres.so", "truckopt_ceres_module", "calibration");
}
const MpiModule& mpi_module() {
  return open_module<MpiModule>("libtruckopt_mpi.so", "truckopt_mpi_module", "a run under mpirun");
}

}  // namespace truckopt
