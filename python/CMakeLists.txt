# The Python module `truckopt` (pybind11, numpy): the package folder build/python/truckopt,
# importable with PYTHONPATH=build/python (README). Built when pybind11 is installed.
# Debian's interpreter, whose numpy, scipy and pytest scripts/install-deps.sh installs (a
# python3 earlier on the PATH, pyenv's say, has none of them).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "pybind11 or Python 3 not found: the Python module is not built")
  return()
endif()
pybind11_add_module(_truckopt module.cpp)
target_link_libraries(_truckopt PRIVATE truckopt_design)
set(TRUCKOPT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/truckopt)
set_target_properties(_truckopt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TRUCKOPT_PYTHON_DIR})
configure_file(truckopt/__init__.py ${TRUCKOPT_PYTHON_DIR}/__init__.py COPYONLY)
set(TRUCKOPT_PYTHON_BUILT ON PARENT_SCOPE)
set(TRUCKOPT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
