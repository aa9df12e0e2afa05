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
  evaluator.cpp ipopt_options.cpp nlopt_solver.cpp outcome.cpp pagmo_solver.cpp module_loader.cpp
  problem.cpp mpi_session.cpp calibration.cpp parallel.cpp regimes.cpp sensitivity.cpp)
target_include_directories(truckopt_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(truckopt_problems PUBLIC truckopt_objectives Threads::Threads ${CMAKE_DL_LIBS})
# The solver libraries few commands need, each in a module of its own beside the
# executables, opened on first use (module_loader.hpp): libpagmo's start-up would cost
# every process 50 ms, Ipopt's, Ceres's and OpenMPI's 7 ms together, even NLopt's single
# library 0.2 ms. The modules resolve
# the program's symbols from the executable (cmake/program_exports.list).
function(truckopt_module name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${CMAKE_SOURCE_DIR}/objectives ${CMAKE_SOURCE_DIR}/model)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  # Every program that links the problems can open them: build them with it.
  add_dependencies(truckopt_problems ${name})
endfunction()
truckopt_module(truckopt_pagmo pagmo_module.cpp)
target_link_libraries(truckopt_pagmo PRIVATE Pagmo::pagmo)
truckopt_module(truckopt_nlopt nlopt_module.cpp)
target_link_libraries(truckopt_nlopt PRIVATE NLopt::nlopt)
truckopt_module(truckopt_ipopt ipopt_solver.cpp)
target_link_libraries(truckopt_ipopt PRIVATE PkgConfig::IPOPT)
truckopt_module(truckopt_ceres calibration_fit.cpp)
target_link_libraries(truckopt_ceres PRIVATE Ceres::ceres)
truckopt_module(truckopt_mpi mpi_evaluation.cpp)
target_link_libraries(truckopt_mpi PRIVATE MPI::MPI_CXX)
