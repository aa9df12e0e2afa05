cmake_minimum_required(VERSION 3.20)
project(truckopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Executables export truckopt's symbols, and only those, to the modules they open
# (problems/module_loader.hpp; cmake/program_exports.list says why only those).
add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:LINKER:--dynamic-list=${CMAKE_SOURCE_DIR}/cmake/program_exports.list>")
add_compile_options(-Wall -Wextra -Wpedantic)
# The libraries link into the Python module (a shared object) as well as the executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TRUCKOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRUCKOPT_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(TRUCKOPT_BUILD_FUZZ "Build the libFuzzer harnesses (clang; the fuzz preset)" OFF)
# The Python module loads into an interpreter without the sanitizers' runtime: the
# sanitize and fuzz presets leave it out.
option(TRUCKOPT_BUILD_PYTHON "Build the Python module (pybind11)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/archives_in_executables.cmake)

# One target per folder; dependencies run one way: model <- objectives <- problems <- design.
add_subdirectory(model)
add_subdirectory(objectives)
add_subdirectory(problems)
add_subdirectory(design)
if(TRUCKOPT_BUILD_PYTHON)
  add_subdirectory(python)  # the Python module (python/CMakeLists.txt)
endif()

if(TRUCKOPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TRUCKOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRUCKOPT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
