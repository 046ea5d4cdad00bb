# The lane arithmetic's portable path (plain C++, as on aarch64) against the x86 path: every
# shipped scenario is run by this build's program and by a reference program built with the x86
# intrinsics (OMNISTEER_REFERENCE_PROGRAM, e.g. build/ci/apps/omnisteer/omnisteer), and every
# number of the two summaries must agree to 1e-6 relative. The `portable` preset builds it.
add_executable(lanes_path_test lanes_path_test.cc)
target_link_libraries(lanes_path_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(lanes_path_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>"
                           OMNISTEER_REFERENCE_CLI="${OMNISTEER_REFERENCE_PROGRAM}")
add_dependencies(lanes_path_test omnisteer)
omnisteer_target_options(lanes_path_test)
gtest_discover_tests(lanes_path_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS portable DISCOVERY_TIMEOUT 60)
