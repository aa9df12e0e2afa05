# The tool people run: CLI, YAML I/O, reports. Only this folder sees yaml-cpp, CLI11,
# fmt, JSON and the file system.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)

# The catalog YAML files compiled in, regenerated when any of them changes.
file(GLOB TRUCKOPT_CATALOG CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catalog/*.yaml)
set(TRUCKOPT_CATALOG_CPP ${CMAKE_CURRENT_BINARY_DIR}/catalog_embedded.cpp)
add_custom_command(
  OUTPUT ${TRUCKOPT_CATALOG_CPP}
  COMMAND ${CMAKE_COMMAND} -DCATALOG_DIR=${CMAKE_CURRENT_SOURCE_DIR}/catalog
          -DOUTPUT=${TRUCKOPT_CATALOG_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/catalog_embed.cmake
  DEPENDS ${TRUCKOPT_CATALOG} ${CMAKE_CURRENT_SOURCE_DIR}/catalog_embed.cmake
  COMMENT "Embedding design/catalog")

set(TRUCKOPT_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
add_custom_target(truckopt_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${TRUCKOPT_REVISION_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${TRUCKOPT_REVISION_CPP}
  COMMENT "Recording the git revision")

add_library(truckopt_design
  cli/calibrate_command.cpp
  cli/compare_command.cpp
  cli/contact_command.cpp
  cli/evaluate_command.cpp
  cli/failure.cpp
  cli/interrupt.cpp
  cli/optimize_command.cpp
  cli/pareto_command.cpp
  cli/progress.cpp
  cli/sensitivity_command.cpp
  cli/simulate_command.cpp
  cli/study_run.cpp
  cli/regime_command.cpp
  cli/stability_command.cpp
  cli/sweep_command.cpp
  cli/sweep_plots.cpp
  cli/synth_command.cpp
  input/case.cpp
  input/case_reader.cpp
  input/case_source.cpp
  input/catalog.cpp
  input/case_schema.cpp
  input/format_keys.cpp
  input/input_limits.cpp
  input/input_notes.cpp
  input/case_writer.cpp
  input/contact_source.cpp
  input/contact_table_io.cpp
  input/geometry_cache.cpp
  input/geometry_plausibility.cpp
  input/profile_io.cpp
  input/profile_table.cpp
  input/reference_pages.cpp
  input/study.cpp
  input/study_identity.cpp
  input/trace_io.cpp
  input/csv_cells.cpp
  input/track_geometry_io.cpp
  input/irregularity_reader.cpp
  input/track_reader.cpp
  input/units.cpp
  input/yaml_document.cpp
  output/evaluation_db.cpp
  output/history_rows.cpp
  output/history_stream.cpp
  output/html_report.cpp
  output/key_numbers.cpp
  output/report.cpp
  output/rounded_digits.cpp
  output/run_directory.cpp
  output/run_lock.cpp
  output/side_thread.cpp
  ${TRUCKOPT_CATALOG_CPP}
  ${TRUCKOPT_REVISION_CPP}
)
add_dependencies(truckopt_design truckopt_git_revision)
target_include_directories(truckopt_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
truckopt_archive_in_executables(yaml yaml-cpp libyaml-cpp.a)
truckopt_archive_in_executables(sqlite SQLite::SQLite3 libsqlite3.a)
# fmt compiled in (header-only): libfmt.so would load the shared libstdc++ into the program
# that carries its own (truckopt_static_cxx_runtime).
target_link_libraries(truckopt_design PUBLIC truckopt_problems ${yaml} CLI11::CLI11
                      fmt::fmt-header-only nlohmann_json::nlohmann_json ${sqlite})
target_compile_definitions(truckopt_design PRIVATE TRUCKOPT_VERSION="${PROJECT_VERSION}")

add_executable(truckopt cli/main.cpp)
target_link_libraries(truckopt PRIVATE truckopt_design)
truckopt_static_cxx_runtime(truckopt)
