# Helpers shared by every module: one library target per module, unit tests, benchmarks.

# The instruction set, warnings (and -Werror when OMNISTEER_WERROR) and sanitizers of a target
# of this project. All of them are PRIVATE: they build this project's own targets and travel
# with none of them, so the installed package config adds no -march, -m<isa> or -W switch to
# the projects that use it (scripts/test checks the installed omnisteerTargets.cmake).
function(omnisteer_target_options target)
  if(OMNISTEER_ARCH)
    target_compile_options(${target} PRIVATE -march=${OMNISTEER_ARCH})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND
       OMNISTEER_ARCH MATCHES "v4|avx512")
      # GCC 12 warns of an uninitialised value inside its own AVX-512 intrinsics (the purposely
      # undefined _mm512_undefined_pd and _mm256_undefined_pd; GCC bug 105593, fixed in GCC 13)
      # wherever Eigen's AVX-512 kernels are inlined; it comes with the instruction set. Builds
      # for x86-64-v3 keep both warnings.
      target_compile_options(${target} PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
    endif()
  endif()
  if(OMNISTEER_PORTABLE_LANES)
    target_compile_definitions(${target} PRIVATE OMNISTEER_PORTABLE_LANES=1)
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                         # omnisteer/core/internal/lanes.h passes 32-byte vectors between
                         # functions of one build; GCC notes that their ABI differs with and
                         # without AVX
                         -Wno-psabi)
  if(OMNISTEER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(OMNISTEER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(OMNISTEER_FUZZ)
    # libFuzzer's coverage of every target; the fuzz programs link -fsanitize=fuzzer (fuzz/)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# omnisteer_add_module(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Creates target omnisteer_<name>, alias omnisteer::<name>, exported as omnisteer::<name>.
function(omnisteer_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target omnisteer_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(omnisteer::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  omnisteer_target_options(${target})
  install(TARGETS ${target} EXPORT omnisteerTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omnisteer/${name}
          FILES_MATCHING PATTERN "*.h" PATTERN "test" EXCLUDE PATTERN "internal" EXCLUDE)
endfunction()

# omnisteer_add_unit_test(<name> SOURCES ... DEPS ... [LABELS ...])
function(omnisteer_add_test name)
  if(NOT BUILD_TESTING OR NOT OMNISTEER_UNIT_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  omnisteer_target_options(${name})
  target_precompile_headers(${name} REUSE_FROM omnisteer_test_pch)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# omnisteer_add_benchmark(<name> SOURCES ... DEPS ...)
function(omnisteer_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  omnisteer_target_options(${name})
endfunction()
