# Generic ODE integrators: no physics here. The explicit ones are header-only; the BDF
# integrator wraps SUNDIALS CVODE (Debian's libsundials-dev ships no CMake package).
find_library(SUNDIALS_CVODE sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL sundials_nvecserial REQUIRED)
find_library(SUNDIALS_SUNMATRIXDENSE sundials_sunmatrixdense REQUIRED)
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)

add_library(truckopt_integrators bdf.cpp newton_system.cpp serial_vector_ops.cpp)
# The same arithmetic as SUNDIALS' own vector operations, bit for bit: no fused multiply-adds
# where a build for a newer processor could contract them (serial_vector_ops.hpp).
set_source_files_properties(serial_vector_ops.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(truckopt_integrators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(truckopt_integrators PRIVATE ${SUNDIALS_INCLUDE_DIR})
truckopt_archive_in_executables(cvode ${SUNDIALS_CVODE} libsundials_cvode.a)
truckopt_archive_in_executables(nvecserial ${SUNDIALS_NVECSERIAL} libsundials_nvecserial.a)
truckopt_archive_in_executables(sunmatrixdense ${SUNDIALS_SUNMATRIXDENSE} libsundials_sunmatrixdense.a)
target_link_libraries(truckopt_integrators PRIVATE ${cvode} ${nvecserial} ${sunmatrixdense} Eigen3::Eigen)
