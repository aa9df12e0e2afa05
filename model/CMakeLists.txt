# The physics: pure C++ and Eigen, no files, no YAML, no solver libraries.
add_subdirectory(integrators)

add_library(truckopt_model
  analysis/hunting.cpp
  analysis/observation.cpp
  analysis/simulation.cpp
  analysis/stability.cpp
  contact/conicity.cpp
  contact/contact_table.cpp
  contact/north_american_profiles.cpp
  contact/creep.cpp
  contact/elastic_geometry.cpp
  contact/elastic_reference_sweep.cpp
  contact/elastic_wheelset.cpp
  contact/hertz.cpp
  contact/hertz_functions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/hertz_table.cpp
  contact/kalker_coefficients.cpp
  contact/placement.cpp
  contact/profile.cpp
  contact/profiles.cpp
  contact/wheel_rail.cpp
  body_positions.cpp
  equations_of_motion.cpp
  freight_car.cpp
  quantity.cpp
  rails.cpp
  suspension_forces.cpp
  wheelset_contact.cpp
  track.cpp
  track_irregularity.cpp
  track_spectra.cpp
  track_perturbations.cpp
  vehicle_parameters.cpp
  vehicle_params.cpp
)
target_include_directories(truckopt_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The Hertz table, computed when the program is built by the code that computes it in the
# model (contact/hertz_table.hpp): the same doubles, without 1.1 ms at every start.
add_executable(truckopt_hertz_table contact/hertz_table_main.cpp contact/hertz_functions.cpp)
target_include_directories(truckopt_hertz_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# A build tool, not one of the programs in bin/ (a cross build would need it for the host).
set_target_properties(truckopt_hertz_table PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hertz_table.cpp
  COMMAND truckopt_hertz_table ${CMAKE_CURRENT_BINARY_DIR}/hertz_table.cpp
  DEPENDS truckopt_hertz_table
  COMMENT "Computing the Hertz table"
  VERBATIM)
target_link_libraries(truckopt_model PUBLIC Eigen3::Eigen truckopt_integrators)
