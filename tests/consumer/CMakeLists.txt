# A separate project that uses an installed omnisteer through its package config.
cmake_minimum_required(VERSION 3.25)
project(omnisteer_consumer LANGUAGES CXX)
option(OMNISTEER_WERROR "Treat warnings as errors" OFF)
find_package(omnisteer CONFIG REQUIRED)
add_executable(omnisteer_consumer main.cc)
target_link_libraries(omnisteer_consumer PRIVATE omnisteer::omnisteer)
target_compile_features(omnisteer_consumer PRIVATE cxx_std_20)
target_compile_options(omnisteer_consumer PRIVATE -Wall -Wextra $<$<BOOL:${OMNISTEER_WERROR}>:-Werror>)
