# Design spaces, scenario sets, the evaluation engine and optimisation problems. Only this
# folder will see the solver libraries (NLopt, Ipopt, pagmo, Ceres).
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)
find_package(Pagmo REQUIRED)  # built without NLopt and Ipopt: those are called directly
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: the C++ bindings are deprecated
find_package(MPI REQUIRED COMPONENTS CXX)  # OpenMPI, for evaluation across machines
find_package(Ceres REQUIRED)  # calibration
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # Debian's Ipopt 3.11 has no CMake config
add_library(truckopt_problems curving_problem.cpp design_space.cpp evaluation_store.cpp
  evaluator.cpp ipopt_solver.cpp nlopt_solver.cpp outcome.cpp pagmo_solver.cpp problem.cpp mpi_evaluation.cpp calibration.cpp parallel.cpp)
target_include_directories(truckopt_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(truckopt_problems PUBLIC truckopt_objectives Threads::Threads
                      PRIVATE NLopt::nlopt PkgConfig::IPOPT Pagmo::pagmo MPI::MPI_CXX Ceres::ceres)
