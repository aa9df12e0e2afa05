#include "pagmo_module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <stdexcept>
#include <string>

namespace truckopt {

namespace {

// The folder of the running executable (the module is built beside it).
std::string executable_folder() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  const std::string exe(path, static_cast<std::size_t>(n));
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

const PagmoModule& load() {
  const std::string file = executable_folder() + "/libtruckopt_pagmo.so";
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) handle = dlopen("libtruckopt_pagmo.so", RTLD_NOW | RTLD_LOCAL);  // LD_LIBRARY_PATH
  if (!handle)
    throw std::runtime_error("the Pareto front needs the pagmo module " + file + ", which did not load: " + dlerror());
  using Entry = const PagmoModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "truckopt_pagmo_module"));
  if (!entry) throw std::runtime_error(file + ": no entry point truckopt_pagmo_module");
  return *entry();
}

}  // namespace

const PagmoModule& pagmo_module() {
  static const PagmoModule& module = load();  // never closed: the process ends with it
  return module;
}

}  // namespace truckopt
