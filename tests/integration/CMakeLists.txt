# End-to-end runs of the omnisteer tool with asserted outcomes (exit codes, files, numbers).
add_executable(cli_test cli_test.cc)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")
add_dependencies(cli_test omnisteer)
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR})
omnisteer_target_options(cli_test)
gtest_discover_tests(cli_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# the design studies of thesis §3.2 (scenarios/design/) with asserted outcomes, and `omnisteer run`
add_executable(design_studies_test design_studies_test.cc)
target_link_libraries(design_studies_test PRIVATE omnisteer::sim nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(design_studies_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")
add_dependencies(design_studies_test omnisteer)
omnisteer_target_options(design_studies_test)
gtest_discover_tests(design_studies_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# the closed loop (vehicle model + motion controller) on the thesis manoeuvres of §4.4
add_executable(closed_loop_test closed_loop_test.cc)
target_link_libraries(closed_loop_test PRIVATE omnisteer::sim GTest::gtest GTest::gtest_main)
omnisteer_target_options(closed_loop_test)
gtest_discover_tests(closed_loop_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# every closed-loop manoeuvre of thesis §4.4 shipped in scenarios/thesis/
add_executable(thesis_manoeuvres_test thesis_manoeuvres_test.cc)
target_link_libraries(thesis_manoeuvres_test PRIVATE omnisteer::sim GTest::gtest GTest::gtest_main)
omnisteer_target_options(thesis_manoeuvres_test)
gtest_discover_tests(thesis_manoeuvres_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# `omnisteer sweep` and `omnisteer limit`: tables, failing variants, resume after a kill, bisection
add_executable(sweep_cli_test sweep_cli_test.cc)
target_link_libraries(sweep_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(sweep_cli_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")
target_include_directories(sweep_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(sweep_cli_test omnisteer)
omnisteer_target_options(sweep_cli_test)
gtest_discover_tests(sweep_cli_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# two MPI ranks against one process (when MPI was found; label integration, so not under ASan)
if(OMNISTEER_WITH_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(sweep_mpi_test sweep_mpi_test.cc)
  target_link_libraries(sweep_mpi_test PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(sweep_mpi_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>"
                             OMNISTEER_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  target_include_directories(sweep_mpi_test PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(sweep_mpi_test omnisteer)
  omnisteer_target_options(sweep_mpi_test)
  gtest_discover_tests(sweep_mpi_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "integration;mpi" DISCOVERY_TIMEOUT 60)
endif()

# `omnisteer report` and `omnisteer run --report` (the report's browser test is tests/browser/)
add_executable(report_cli_test report_cli_test.cc)
target_link_libraries(report_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(report_cli_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")
add_dependencies(report_cli_test omnisteer)
target_include_directories(report_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
omnisteer_target_options(report_cli_test)
gtest_discover_tests(report_cli_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# faults injected into the ISO 3888-2 lane change: the monitor, the latency and the outcome
add_executable(fault_injection_test fault_injection_test.cc)
target_link_libraries(fault_injection_test PRIVATE omnisteer::sim GTest::gtest GTest::gtest_main)
omnisteer_target_options(fault_injection_test)
gtest_discover_tests(fault_injection_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# timeseries.mat read back by an independent reader: scipy.io (Debian python3-scipy), with
# Debian's own Python first (a user's Python on PATH may lack numpy and scipy)
find_program(OMNISTEER_SCIPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT OMNISTEER_SCIPY_PYTHON)
  find_program(OMNISTEER_SCIPY_PYTHON NAMES python3)
endif()
if(OMNISTEER_SCIPY_PYTHON)
  execute_process(COMMAND ${OMNISTEER_SCIPY_PYTHON} -c "import numpy, scipy.io"
                  RESULT_VARIABLE _omnisteer_scipy OUTPUT_QUIET ERROR_QUIET)
  if(_omnisteer_scipy EQUAL 0)
    add_test(NAME MatFileTest.TimeSeriesMatEqualsTheCsvInScipy
             COMMAND ${OMNISTEER_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mat_file_test.py
                     $<TARGET_FILE:omnisteer> ${PROJECT_SOURCE_DIR}/scenarios)
    set_tests_properties(MatFileTest.TimeSeriesMatEqualsTheCsvInScipy PROPERTIES LABELS integration)
  else()
    message(STATUS "omnisteer: no numpy/scipy for ${OMNISTEER_SCIPY_PYTHON}: the MATLAB file test is left out")
  endif()
endif()
