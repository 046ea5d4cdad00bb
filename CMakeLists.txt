cmake_minimum_required(VERSION 3.25)
project(omnisteer VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Trajectory tracking and vehicle dynamics for four-wheel-steered, four-wheel-driven vehicles")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(OMNISTEER_WERROR "Treat compiler warnings as errors" OFF)
option(OMNISTEER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMNISTEER_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(BUILD_TESTING "Build the tests" ON)
option(OMNISTEER_UNIT_TESTS "Build the unit tests (with BUILD_TESTING)" ON)
set(OMNISTEER_REFERENCE_PROGRAM "" CACHE FILEPATH
    "An omnisteer program built with the x86 lane path: tests/portable compares this build's summaries with it")
option(OMNISTEER_INTEGRATION_TESTS "Build the end-to-end tests of tests/integration (with BUILD_TESTING)" ON)
option(OMNISTEER_BUILD_PROGRAMS "Build the programs omnisteer and omnisteer-mpi (apps/); the end-to-end,
  browser and benchmark targets need them" ON)
option(OMNISTEER_MPI "Build the MPI distribution of `omnisteer sweep` when MPI is found" ON)
# The robot side alone: the controller's libraries (core, geometry, kinematics, trajectory,
# tracking, wheel_control, motion_control) and the vehicle model (plant) with their unit tests, and
# nothing that needs yaml-cpp, fmt, CLI11, nlohmann-json, MPI or the report: what a robot's
# computer builds, and what the `aarch64` preset cross-compiles and tests under qemu.
option(OMNISTEER_ROBOT_SIDE_ONLY "Build only the robot-side libraries and the plant, with their unit tests" OFF)
if(OMNISTEER_ROBOT_SIDE_ONLY)
  set(OMNISTEER_BUILD_PROGRAMS OFF)
  set(OMNISTEER_INTEGRATION_TESTS OFF)
  set(OMNISTEER_BUILD_BENCH OFF)
  set(OMNISTEER_BROWSER_TESTS OFF)
  set(OMNISTEER_MPI OFF)
endif()
option(OMNISTEER_BROWSER_TESTS "Register the report's browser test (needs node, web/node_modules, chromium)" OFF)
# The fuzz targets of fuzz/ (docs/fuzzing.md) as libFuzzer programs: Clang only, every target
# compiled for coverage (-fsanitize=fuzzer-no-link), with OMNISTEER_SANITIZE; the `fuzz` preset.
# Without it, a build with unit tests still replays the kept fuzz inputs through plain programs.
option(OMNISTEER_FUZZ "Build the libFuzzer targets of fuzz/ (Clang)" OFF)
if(OMNISTEER_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OMNISTEER_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with the `fuzz` preset")
endif()
if(OMNISTEER_FUZZ AND OMNISTEER_ROBOT_SIDE_ONLY)
  message(FATAL_ERROR "OMNISTEER_FUZZ needs the readers, which OMNISTEER_ROBOT_SIDE_ONLY leaves out")
endif()
# Unity build: each target's sources compiled in batches of up to eight files as one translation
# unit, so that Eigen, GoogleTest, nlohmann-json and fmt are parsed once a batch instead of once
# a file (each costs a file 2–4 s; CLI11 2.1, header-only, about 8 s in each command file). The
# files of a target must then not define the same name in their anonymous namespaces. Turn it
# off for the quickest rebuild after editing one file.
option(OMNISTEER_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
if(OMNISTEER_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

include(GNUInstallDirs)
include(cmake/OmnisteerHelpers.cmake)

# Instruction set. The plant evaluates the tyres of four wheels at once (omnisteer/core/internal/
# lanes.h); with AVX2 and FMA one register holds the four lanes, and the vehicle step is about
# 2.5x faster than on the x86-64 baseline; with AVX-512 (x86-64-v4: 32 vector registers, so fewer
# values spilled to the stack) another 5 %. Default: -march=x86-64-v4 when the compiler and this
# machine have it, else -march=x86-64-v3 when they have that; on other targets (aarch64) the
# compiler's default. Set OMNISTEER_ARCH to another -march value, or to "" for the compiler's
# baseline (a library to be installed on other machines than this one).
# The flag is PRIVATE to this project's targets (omnisteer_target_options): the installed headers
# hold no instruction-set-specific code (that is in the libraries' sources and in the uninstalled
# internal/ headers), so a project using installed omnisteer libraries compiles for whatever
# instruction set it chooses. A given build gives bit-identical results run after run; builds
# for different instruction sets differ in the last bits.
option(OMNISTEER_PORTABLE_LANES "Lane arithmetic in plain C++ even where x86 intrinsics are available (as on aarch64)" OFF)
if(NOT DEFINED OMNISTEER_ARCH)
  set(_omnisteer_arch "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
      }]] OMNISTEER_HOST_HAS_X86_64_V3)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v4")
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                       __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                       __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
                       __builtin_cpu_supports("avx512cd")
                   ? 0
                   : 1;
      }]] OMNISTEER_HOST_HAS_X86_64_V4)
    unset(CMAKE_REQUIRED_FLAGS)
    if(OMNISTEER_HOST_HAS_X86_64_V4)
      set(_omnisteer_arch "x86-64-v4")
    elseif(OMNISTEER_HOST_HAS_X86_64_V3)
      set(_omnisteer_arch "x86-64-v3")
    endif()
  endif()
  set(OMNISTEER_ARCH "${_omnisteer_arch}" CACHE STRING
      "-march value for every omnisteer target (empty: the compiler's default)")
endif()
message(STATUS "omnisteer: instruction set ${OMNISTEER_ARCH}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT OMNISTEER_ROBOT_SIDE_ONLY)
  find_package(yaml-cpp REQUIRED)
  find_package(fmt REQUIRED)  # used header-only (fmt::fmt-header-only): no libfmt to load or link
  find_package(CLI11 REQUIRED)

  # The program `omnisteer` is linked statically where the static libraries are installed (glibc,
  # libstdc++ and yaml-cpp; Debian ships them with the -dev packages). A run of the default
  # manoeuvre takes about 20 ms; loading and relocating five shared libraries, each page of them
  # a page fault, cost it 2–3 ms of that (docs/closed_loop.md, "Speed"). The libraries and every
  # other program link yaml-cpp's archive too then; a project that links installed omnisteer
  # libraries finds yaml-cpp on its own.
  option(OMNISTEER_STATIC_PROGRAM "Link the omnisteer program statically when the static libraries are there" ON)
  set(OMNISTEER_WITH_STATIC_PROGRAM OFF)
  if(OMNISTEER_STATIC_PROGRAM AND NOT OMNISTEER_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
    find_library(OMNISTEER_YAML_CPP_ARCHIVE NAMES libyaml-cpp.a)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_LINK_OPTIONS "-static")
    check_cxx_source_compiles([[
      #include <cmath>
      #include <string>
      #include <thread>
      int main(int argc, char**) {
        std::thread t([] {});
        t.join();
        return static_cast<int>(std::string(static_cast<std::size_t>(argc), 'x').size() +
                                std::lround(std::atan2(1.0, argc)));
      }]] OMNISTEER_CAN_LINK_STATICALLY)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(OMNISTEER_YAML_CPP_ARCHIVE AND OMNISTEER_CAN_LINK_STATICALLY)
      set_target_properties(yaml-cpp PROPERTIES IMPORTED_LOCATION "${OMNISTEER_YAML_CPP_ARCHIVE}"
                            IMPORTED_LOCATION_NONE "${OMNISTEER_YAML_CPP_ARCHIVE}")
      set_property(TARGET yaml-cpp PROPERTY IMPORTED_SONAME_NONE)
      set(OMNISTEER_WITH_STATIC_PROGRAM ON)
    endif()
  endif()
  message(STATUS "omnisteer: static program ${OMNISTEER_WITH_STATIC_PROGRAM}")
  find_package(nlohmann_json 3 REQUIRED)
  # MATLAB files (libmatio-dev, io/mat_file.h). Debian builds libmatio with HDF5, whose archive
  # needs libaec's szip and aec archives when the program is linked statically.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
  if(OMNISTEER_WITH_STATIC_PROGRAM)
    # the archives in place of the shared libraries pkg-config names
    find_library(OMNISTEER_MATIO_ARCHIVE NAMES libmatio.a HINTS ${MATIO_LIBRARY_DIRS})
    find_library(OMNISTEER_HDF5_ARCHIVE NAMES libhdf5.a HINTS ${MATIO_LIBRARY_DIRS})
    find_library(OMNISTEER_Z_ARCHIVE NAMES libz.a)
    find_library(OMNISTEER_SZ_ARCHIVE NAMES libsz.a)
    find_library(OMNISTEER_AEC_ARCHIVE NAMES libaec.a)
    if(OMNISTEER_MATIO_ARCHIVE AND OMNISTEER_HDF5_ARCHIVE AND OMNISTEER_Z_ARCHIVE AND
       OMNISTEER_SZ_ARCHIVE AND OMNISTEER_AEC_ARCHIVE)
      set_property(TARGET PkgConfig::MATIO PROPERTY INTERFACE_LINK_LIBRARIES
                   "${OMNISTEER_MATIO_ARCHIVE}" "${OMNISTEER_HDF5_ARCHIVE}" "${OMNISTEER_SZ_ARCHIVE}"
                   "${OMNISTEER_AEC_ARCHIVE}" "${OMNISTEER_Z_ARCHIVE}" ${CMAKE_DL_LIBS} m)
      set_property(TARGET PkgConfig::MATIO PROPERTY INTERFACE_LINK_DIRECTORIES "")
      set_property(TARGET PkgConfig::MATIO PROPERTY INTERFACE_LINK_OPTIONS "")
    else()
      set(OMNISTEER_WITH_STATIC_PROGRAM OFF)
      message(STATUS "omnisteer: no static libmatio, libhdf5, libz, libsz or libaec: the program is linked dynamically")
    endif()
  endif()
endif()
find_package(Threads REQUIRED)
# MPI (OpenMPI from Debian: libopenmpi-dev) is optional: without it `omnisteer sweep` uses the
# threads of one machine. Only MPI's C API is used, from C++ (no C++ bindings, no C compiler).
set(OMNISTEER_WITH_MPI OFF)
if(OMNISTEER_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(OMNISTEER_WITH_MPI ON)
  endif()
endif()
message(STATUS "omnisteer: MPI sweeps ${OMNISTEER_WITH_MPI}")

# The Python module `omnisteer` (python/, docs/python.md) is built when pybind11 (Debian:
# pybind11-dev), the Python headers (python3-dev) and NumPy (python3-numpy) are found, for the
# interpreter FindPython3 finds first (-DPython3_EXECUTABLE=… for another). Not under the
# sanitizers (a module cannot bring the ASan runtime into a Python that was started without it)
# nor on the robot side.
option(OMNISTEER_PYTHON "Build the Python module when pybind11, Python 3 and NumPy are found" ON)
set(OMNISTEER_WITH_PYTHON OFF)
if(OMNISTEER_PYTHON AND NOT OMNISTEER_ROBOT_SIDE_ONLY AND NOT OMNISTEER_SANITIZE AND NOT OMNISTEER_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
    if(pybind11_FOUND)
      set(OMNISTEER_WITH_PYTHON ON)
    endif()
  endif()
endif()
message(STATUS "omnisteer: Python module ${OMNISTEER_WITH_PYTHON}")

if(BUILD_TESTING)
  enable_testing()
  if(CMAKE_CROSSCOMPILING)
    # GoogleTest for the target, from Debian's sources (package googletest); the test programs
    # run under CMAKE_CROSSCOMPILING_EMULATOR (qemu-user), also for gtest_discover_tests.
    set(OMNISTEER_GTEST_SOURCE_DIR /usr/src/googletest CACHE PATH "GoogleTest sources to build for the target")
    if(NOT EXISTS ${OMNISTEER_GTEST_SOURCE_DIR}/CMakeLists.txt)
      message(FATAL_ERROR "cross-compiling the tests needs GoogleTest's sources in "
                          "${OMNISTEER_GTEST_SOURCE_DIR} (Debian package googletest)")
    endif()
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    # (its CMakeLists defines the GTest::gtest, GTest::gtest_main and GTest::gmock aliases)
    add_subdirectory(${OMNISTEER_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
  else()
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
endif()
if(BUILD_TESTING AND OMNISTEER_UNIT_TESTS)
  # The test programs' precompiled header: GoogleTest and Eigen, which every test file would
  # otherwise parse again (2–3.5 s of each one's compile); built once, reused by every test
  # target (omnisteer_add_test); omnisteer_target_options gives it the tests' -march.
  add_library(omnisteer_test_pch OBJECT tests/test_pch.cc)
  target_link_libraries(omnisteer_test_pch PRIVATE omnisteer::core GTest::gtest Eigen3::Eigen)
  omnisteer_target_options(omnisteer_test_pch)
  target_precompile_headers(omnisteer_test_pch PRIVATE <gtest/gtest.h> <Eigen/Dense> <cmath>
                            <string> <vector>)
endif()

if(NOT OMNISTEER_BUILD_PROGRAMS AND ((BUILD_TESTING AND OMNISTEER_INTEGRATION_TESTS) OR
                                     OMNISTEER_BROWSER_TESTS OR OMNISTEER_BUILD_BENCH))
  message(FATAL_ERROR "OMNISTEER_BUILD_PROGRAMS=OFF needs OMNISTEER_INTEGRATION_TESTS, "
                      "OMNISTEER_BROWSER_TESTS and OMNISTEER_BUILD_BENCH OFF (they run the program)")
endif()
add_subdirectory(omnisteer)
if(OMNISTEER_BUILD_PROGRAMS)
  add_subdirectory(apps/omnisteer)
endif()
if(OMNISTEER_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING AND OMNISTEER_INTEGRATION_TESTS)
  add_subdirectory(tests/integration)
endif()
if(OMNISTEER_FUZZ OR (BUILD_TESTING AND OMNISTEER_UNIT_TESTS AND NOT OMNISTEER_ROBOT_SIDE_ONLY))
  add_subdirectory(fuzz)
endif()
if(BUILD_TESTING)
  if(OMNISTEER_BROWSER_TESTS)
    add_subdirectory(tests/browser)
  endif()
  if(OMNISTEER_REFERENCE_PROGRAM)
    add_subdirectory(tests/portable)
  endif()
endif()
if(OMNISTEER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# --- install and package config: find_package(omnisteer CONFIG) ---
include(CMakePackageConfigHelpers)
install(EXPORT omnisteerTargets NAMESPACE omnisteer:: FILE omnisteerTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnisteer)
configure_package_config_file(cmake/omnisteerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/omnisteerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnisteer)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/omnisteerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/omnisteerConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/omnisteerConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omnisteer)
if(NOT OMNISTEER_ROBOT_SIDE_ONLY)
  install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/omnisteer/scenarios)
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/omnisteer)
  # the report's page assets (omnisteer/report/report_page.h), found through data_dir.h like the
  # scenarios; the plotly.js bundle comes from `npm ci` in web/ (scripts/install-deps)
  install(FILES web/report.html web/report.css web/report.js web/sweep_report.html web/sweep_report.js
          DESTINATION ${CMAKE_INSTALL_DATADIR}/omnisteer/web)
  set(OMNISTEER_PLOTLY_DIR ${PROJECT_SOURCE_DIR}/web/node_modules/plotly.js-basic-dist-min)
  if(EXISTS ${OMNISTEER_PLOTLY_DIR}/plotly-basic.min.js)
    install(FILES ${OMNISTEER_PLOTLY_DIR}/plotly-basic.min.js ${OMNISTEER_PLOTLY_DIR}/LICENSE
            DESTINATION ${CMAKE_INSTALL_DATADIR}/omnisteer/web/node_modules/plotly.js-basic-dist-min)
  else()
    message(WARNING "web/node_modules/plotly.js-basic-dist-min is missing: `omnisteer report` needs it "
                    "(run `npm ci` in web/, as scripts/install-deps does, then configure again)")
  endif()
endif()
