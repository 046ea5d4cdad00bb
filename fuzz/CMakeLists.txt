# The fuzz targets (docs/fuzzing.md): one per reader of user input, each a
# LLVMFuzzerTestOneInput in <name>.cc that calls the library's reader and the set-up of the
# command that reads the file.
#  - With OMNISTEER_FUZZ (the `fuzz` preset, Clang): fuzz_<name>, a libFuzzer program; every
#    library is compiled with -fsanitize=fuzzer-no-link (omnisteer_target_options).
#  - Otherwise (any build with unit tests, GCC or Clang): fuzz_<name>_replay, a plain program
#    (replay_main.cc) that runs given inputs once.
# Either way the ctest test fuzz_regressions.<name> runs the kept findings
# (fuzz/regressions/<name>/) and the seed corpus (fuzz/corpus/<name>/) through the target once.
set(fuzz_targets tyre_file trajectory_file scenario_file sweep_file until_condition)
set(fuzz_deps_tyre_file omnisteer::plant)
set(fuzz_deps_trajectory_file omnisteer::scenario omnisteer::trajectory)
set(fuzz_deps_scenario_file omnisteer::sim)
set(fuzz_deps_sweep_file omnisteer::sweep)
set(fuzz_deps_until_condition omnisteer::sweep)

foreach(name IN LISTS fuzz_targets)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(OMNISTEER_FUZZ)
    set(program fuzz_${name})
    add_executable(${program} ${name}.cc)
    target_link_options(${program} PRIVATE -fsanitize=fuzzer)
    # each input once, no mutation: libFuzzer with -runs=0 over the two directories
    set(replay_command ${program} -runs=0 ${regressions} ${corpus})
  elseif(BUILD_TESTING AND OMNISTEER_UNIT_TESTS)
    set(program fuzz_${name}_replay)
    add_executable(${program} ${name}.cc replay_main.cc)
    target_link_libraries(${program} PRIVATE omnisteer::files)
    set(replay_command ${program} ${regressions} ${corpus})
  else()
    continue()
  endif()
  target_link_libraries(${program} PRIVATE ${fuzz_deps_${name}})
  # the scenario and sweep targets resolve relative file names against the shipped scenarios
  target_compile_definitions(${program} PRIVATE OMNISTEER_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  omnisteer_target_options(${program})
  if(BUILD_TESTING)
    add_test(NAME fuzz_regressions.${name} COMMAND ${replay_command}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(fuzz_regressions.${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
  endif()
endforeach()
