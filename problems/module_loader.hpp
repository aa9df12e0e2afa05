// The solver libraries few commands need live in shared modules beside the executable,
// each opened on its first use: pagmo (pagmo_module.hpp), NLopt (nlopt_solver.hpp), Ipopt
// with MUMPS, BLAS and Fortran (ipopt_solver.hpp), Ceres with glog and SuiteSparse
// (calibration.hpp) and OpenMPI (mpi_evaluation.hpp). Linked into every process, their 36 libraries' loading
// and page faults cost each one 7 ms (`truckopt --help` took 13.6 ms with them, 5.5
// without; a `truckopt simulate` 49 ms, 39 without), and libpagmo 50 ms more. A module resolves the program's own symbols from the executable that opened it
// (executables export truckopt's: cmake/program_exports.list), so its code defines only what is
// its own: a module's functions sit in an anonymous namespace behind its extern "C" entry.
#pragma once

#include <string>

namespace truckopt {

// The address of `entry` in `file`, opened from the executable's folder or else the
// library path; never closed (the process ends with it). Throws std::runtime_error naming
// the file, what it is `needed_for`, and the loader's reason.
void* module_symbol(const std::string& file, const char* entry, const char* needed_for);

// The table a module's entry, `const Table* entry()`, returns; each Table's module is
// opened once (thread-safe: a function's static), its first call's arguments name it.
template <class Table>
const Table& open_module(const std::string& file, const char* entry, const char* needed_for) {
  using Entry = const Table* (*)();
  static const Table& table = *reinterpret_cast<Entry>(module_symbol(file, entry, needed_for))();
  return table;
}

}  // namespace truckopt
