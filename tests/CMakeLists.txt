# GoogleTest suite: one executable per layer, each built from the *_test.cpp files of its
# folder (one test file per source file it covers: tests/model/track_test.cpp covers
# model/track.cpp) and linked to that layer's library only, so that a model test cannot
# reach the design layer by accident. Labels (ctest -L): fast, slow, mpi, browser; see
# tests/README.md.
find_package(GTest REQUIRED)
include(GoogleTest)

# The thesis cars in plain C++ (support/thesis_cars.cpp), for tests below design.
add_library(truckopt_test_support STATIC support/thesis_cars.cpp)
target_include_directories(truckopt_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(truckopt_test_support PUBLIC truckopt_model)

# truckopt_test_executable(NAME SOURCES files... LIBRARIES targets... [SLOW gtest-filter])
# Tests matching SLOW (a --gtest_filter pattern list, "Suite.*:Other.Test") are labelled
# slow, the others fast.
function(truckopt_test_executable name)
  cmake_parse_arguments(T "" "SLOW" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} truckopt_test_support GTest::gtest_main)
  # The C++ runtime as the program carries it, so that the tests that open the solver
  # modules run them beside a second copy of it, as every `truckopt pareto` does.
  truckopt_static_cxx_runtime(${name})
  # NO_PRETTY_VALUES: the name generators give each parameter its name; without it CMake
  # appends the parameter's bytes (pointers, different in every build) to the test name.
  set(common WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
  if(T_SLOW)
    gtest_discover_tests(${name} ${common} TEST_FILTER "-${T_SLOW}" PROPERTIES LABELS fast)
    gtest_discover_tests(${name} ${common} TEST_FILTER "${T_SLOW}" PROPERTIES LABELS slow)
  else()
    gtest_discover_tests(${name} ${common} PROPERTIES LABELS fast)
  endif()
endfunction()

file(GLOB_RECURSE MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*_test.cpp)
file(GLOB_RECURSE OBJECTIVES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/objectives/*_test.cpp)
file(GLOB_RECURSE PROBLEMS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/problems/*_test.cpp)
file(GLOB_RECURSE DESIGN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/design/*_test.cpp)
# The integrators' agreement and convergence on the baseline run are judged by the
# curving metrics of objectives/ (peak flange force, angle of attack, wear work): that
# model test builds with the objectives tests.
set(MODEL_TESTS_NEEDING_OBJECTIVES ${CMAKE_CURRENT_SOURCE_DIR}/model/analysis/simulation_test.cpp)
list(REMOVE_ITEM MODEL_TESTS ${MODEL_TESTS_NEEDING_OBJECTIVES})

# Slow: long simulations (the convergence studies of the baseline run), optimisation and
# calibration runs, the thesis studies and the command-line runs of whole studies.
truckopt_test_executable(truckopt_model_tests SOURCES ${MODEL_TESTS} LIBRARIES truckopt_model)
truckopt_test_executable(truckopt_objectives_tests
  SOURCES ${OBJECTIVES_TESTS} ${MODEL_TESTS_NEEDING_OBJECTIVES} LIBRARIES truckopt_objectives
  SLOW "BaselineCurveEntry.*:CoulombCurveEntry.*:CriticalSpeedOnTrack.*")
truckopt_test_executable(truckopt_problems_tests SOURCES ${PROBLEMS_TESTS} LIBRARIES truckopt_problems
  SLOW "ParetoFront.PagmosZdtProblemsReach95PercentOfTheTrueHypervolume:Calibration.*")
truckopt_test_executable(truckopt_design_tests
  SOURCES ${DESIGN_TESTS} LIBRARIES truckopt_design
  SLOW "CalibrateCommand.*:ParetoCommand.*:OptimizeCommand.*:Chapter3/ThesisStudy.*:Tutorial.*:EvaluateCommand.ItsAnswer*:SensitivityCommand.*")

# The CLI tests run the real executable.
add_dependencies(truckopt_design_tests truckopt)
target_compile_definitions(truckopt_design_tests PRIVATE TRUCKOPT_EXE="$<TARGET_FILE:truckopt>")

# The MPI backend across 1, 2 and 3 ranks (tests/mpi_fronts.sh). Three ranks at once:
# PROCESSORS keeps ctest -j from starting more beside it than the machine has cores.
find_program(MPIRUN mpirun)
if(MPIRUN)
  add_test(NAME MpiEvaluation.IdenticalFrontsFor1To3Ranks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_fronts.sh $<TARGET_FILE:truckopt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/pareto_small.yaml)
  set_tests_properties(MpiEvaluation.IdenticalFrontsFor1To3Ranks PROPERTIES LABELS mpi PROCESSORS 3)
endif()

# report.html in headless Chromium (tests/report_chromium.sh).
find_program(CHROMIUM chromium)
if(CHROMIUM)
  add_test(NAME Report.OpensInHeadlessChromiumWithItsKeyNumbers
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_chromium.sh $<TARGET_FILE:truckopt> ${CHROMIUM})
  set_tests_properties(Report.OpensInHeadlessChromiumWithItsKeyNumbers PROPERTIES LABELS browser)
endif()

# A killed optimisation resumes with no finished evaluation lost (tests/kill_resume.sh).
find_program(SQLITE3 sqlite3)
if(SQLITE3)
  add_test(NAME Durability.KilledOptimisationResumesWithNothingLost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:truckopt>)
  set_tests_properties(Durability.KilledOptimisationResumesWithNothingLost PROPERTIES LABELS slow)
endif()

# What the programs that carry their own C++ runtime offer the modules they open:
# truckopt's symbols, none of the shared runtime's (tests/program_exports.sh). A program
# linked with the shared runtime (the sanitizers' builds) exports its definitions of what
# libstdc++.so also defines, as the linker must for one runtime's interposition: no test.
if(TRUCKOPT_CARRIES_CXX_RUNTIME)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6 OUTPUT_VARIABLE TRUCKOPT_LIBSTDCXX
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  add_test(NAME Program.ExportsTruckoptsSymbolsOnly
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/program_exports.sh ${TRUCKOPT_LIBSTDCXX} $<TARGET_FILE:truckopt>
                   $<TARGET_FILE:truckopt_problems_tests> $<TARGET_FILE:truckopt_design_tests>)
  set_tests_properties(Program.ExportsTruckoptsSymbolsOnly PROPERTIES LABELS fast)
endif()

# Hostile inputs end to end (tests/hostile_inputs.sh, issue 16): each class of fault the
# issue names, refused with its exit code (2 input, 1 run failure) in one line naming the
# file or option, no folder left behind, every command under ulimit -v and a timeout. The
# profiles are the shared ones beside the repository.
add_test(NAME Hardening.HostileInputsAreRefusedInOneLine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.sh $<TARGET_FILE:truckopt>
                 ${CMAKE_SOURCE_DIR}/../shared/data/profiles)
set_tests_properties(Hardening.HostileInputsAreRefusedInOneLine PROPERTIES LABELS slow TIMEOUT 1200)

# The Python module's suite (python/tests), when the module is built: pytest under the
# interpreter it was built for, the module from the build tree.
if(TRUCKOPT_PYTHON_BUILT)
  add_test(NAME Python.ModuleMatchesTheCommandLine
           COMMAND ${TRUCKOPT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Python.ModuleMatchesTheCommandLine PROPERTIES LABELS slow
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TRUCKOPT_EXE=$<TARGET_FILE:truckopt>")
endif()
