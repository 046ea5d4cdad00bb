# A separate project that uses an installed omnisteer through its package config, with its own
# compiler flags only (no -march: the package must not impose the library's instruction set).
cmake_minimum_required(VERSION 3.25)
project(omnisteer_consumer LANGUAGES CXX)
option(OMNISTEER_WERROR "Treat warnings as errors" OFF)
# The -march the library was built with (scripts/test passes it): the layout probe is built once
# with it and once without, and the two must print the same sizes and alignments.
set(OMNISTEER_LIBRARY_ARCH "" CACHE STRING "-march of the installed library (empty: none)")
find_package(omnisteer CONFIG REQUIRED)
set(warnings -Wall -Wextra $<$<BOOL:${OMNISTEER_WERROR}>:-Werror>)

add_executable(omnisteer_consumer main.cc)
target_link_libraries(omnisteer_consumer PRIVATE omnisteer::omnisteer)
target_compile_features(omnisteer_consumer PRIVATE cxx_std_20)
target_compile_options(omnisteer_consumer PRIVATE ${warnings})

# A robot's program: the controller and the vehicle model through omnisteer::robot alone, whose
# link interface holds none of the workstation libraries
add_executable(omnisteer_robot_consumer robot.cc)
target_link_libraries(omnisteer_robot_consumer PRIVATE omnisteer::robot)
target_compile_features(omnisteer_robot_consumer PRIVATE cxx_std_20)
target_compile_options(omnisteer_robot_consumer PRIVATE ${warnings})

# Every installed header compiles on its own (so none includes a header that is not installed,
# such as the library's internal/ ones), and the layout probe: sizeof and alignof of every
# struct and class an installed header defines at namespace level.
get_target_property(include_dirs omnisteer::core INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/omnisteer/*.h)
list(SORT headers)
if(NOT headers)
  message(FATAL_ERROR "no installed omnisteer headers under ${include_dir}")
endif()
set(header_sources "")
set(probe_includes "")
set(probe_lines "")
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cc)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"  // compiles on its own\n")
  list(APPEND header_sources ${source})
  string(APPEND probe_includes "#include \"${header}\"\n")
  file(READ ${include_dir}/${header} text)
  string(REGEX MATCH "\nnamespace ([A-Za-z0-9_:]+) {" ns_match "${text}")
  set(ns ${CMAKE_MATCH_1})
  # (a class template, "template <…>" on the line before, has no size of its own)
  string(REGEX MATCHALL "\n(template <[^\n]*>\n)?(struct|class) [A-Za-z0-9_]+( final)? {" types
         "${text}")
  foreach(type IN LISTS types)
    if(type MATCHES "^\ntemplate")
      continue()
    endif()
    string(REGEX REPLACE "\n(struct|class) ([A-Za-z0-9_]+).*" "\\2" name "${type}")
    string(APPEND probe_lines
           "  std::printf(\"%s %zu %zu\\n\", \"${ns}::${name}\", sizeof(${ns}::${name}), alignof(${ns}::${name}));\n")
  endforeach()
endforeach()
add_library(omnisteer_each_header OBJECT ${header_sources})
target_link_libraries(omnisteer_each_header PRIVATE omnisteer::tooling)
target_compile_features(omnisteer_each_header PRIVATE cxx_std_20)
target_compile_options(omnisteer_each_header PRIVATE ${warnings})

file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layout_probe.cc CONTENT
     "${probe_includes}#include <cstdio>\nint main() {\n${probe_lines}  return 0;\n}\n")
add_executable(omnisteer_layout ${CMAKE_CURRENT_BINARY_DIR}/layout_probe.cc)
target_link_libraries(omnisteer_layout PRIVATE omnisteer::tooling)
target_compile_features(omnisteer_layout PRIVATE cxx_std_20)
if(OMNISTEER_LIBRARY_ARCH)
  add_executable(omnisteer_layout_library_arch ${CMAKE_CURRENT_BINARY_DIR}/layout_probe.cc)
  target_link_libraries(omnisteer_layout_library_arch PRIVATE omnisteer::tooling)
  target_compile_features(omnisteer_layout_library_arch PRIVATE cxx_std_20)
  target_compile_options(omnisteer_layout_library_arch PRIVATE -march=${OMNISTEER_LIBRARY_ARCH})
endif()
