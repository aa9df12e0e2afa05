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
  evaluator.cpp ipopt_solver.cpp nlopt_solver.cpp outcome.cpp pagmo_solver.cpp pagmo_module_loader.cpp
  problem.cpp mpi_evaluation.cpp calibration.cpp parallel.cpp regimes.cpp sensitivity.cpp)
target_include_directories(truckopt_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(truckopt_problems PUBLIC truckopt_objectives Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE NLopt::nlopt PkgConfig::IPOPT MPI::MPI_CXX Ceres::ceres)
# pagmo in a module of its own beside the executables, opened by the first front traced
# (pagmo_module.hpp): libpagmo's start-up would otherwise cost every process 50 ms. Its
# Problem symbols come from the executable (CMAKE_ENABLE_EXPORTS at the top level).
add_library(truckopt_pagmo MODULE pagmo_module.cpp)
target_include_directories(truckopt_pagmo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_SOURCE_DIR}/objectives ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(truckopt_pagmo PRIVATE Pagmo::pagmo Eigen3::Eigen)
set_target_properties(truckopt_pagmo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Every program that links the problems can trace a front: build the module with it.
add_dependencies(truckopt_problems truckopt_pagmo)
