# GoogleTest suite: one executable built from every *_test.cpp under tests/, one test file
# per source file it covers (tests/model/track_test.cpp covers model/track.cpp, ...).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE TRUCKOPT_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_executable(truckopt_tests ${TRUCKOPT_TEST_SOURCES})
target_link_libraries(truckopt_tests PRIVATE truckopt_model GTest::gtest_main)
# Targets of the other folders, linked as soon as they exist.
if(TARGET truckopt_objectives)
  target_link_libraries(truckopt_tests PRIVATE truckopt_objectives)
endif()
if(TARGET truckopt_design)
  target_link_libraries(truckopt_tests PRIVATE truckopt_design)
endif()

gtest_discover_tests(truckopt_tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60)

# The CLI tests run the real executable.
if(TARGET truckopt)
  add_dependencies(truckopt_tests truckopt)
  target_compile_definitions(truckopt_tests PRIVATE TRUCKOPT_EXE="$<TARGET_FILE:truckopt>")
endif()
target_include_directories(truckopt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The MPI backend across 1, 2 and 3 ranks (tests/mpi_fronts.sh).
find_program(MPIRUN mpirun)
if(TARGET truckopt AND MPIRUN)
  add_test(NAME MpiEvaluation.IdenticalFrontsFor1To3Ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_fronts.sh $<TARGET_FILE:truckopt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/pareto_small.yaml)
endif()

# report.html in headless Chromium (tests/report_chromium.sh).
find_program(CHROMIUM chromium)
if(TARGET truckopt AND CHROMIUM)
  add_test(NAME Report.OpensInHeadlessChromiumWithItsKeyNumbers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_chromium.sh $<TARGET_FILE:truckopt> ${CHROMIUM})
endif()

# A killed optimisation resumes with no finished evaluation lost (tests/kill_resume.sh).
find_program(SQLITE3 sqlite3)
if(TARGET truckopt AND SQLITE3)
  add_test(NAME Durability.KilledOptimisationResumesWithNothingLost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:truckopt>)
endif()
