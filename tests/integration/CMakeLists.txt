# End-to-end runs of the omnisteer tool with asserted outcomes (exit codes, files, numbers).
add_executable(cli_test cli_test.cc)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE OMNISTEER_CLI="$<TARGET_FILE:omnisteer>")
add_dependencies(cli_test omnisteer)
omnisteer_target_options(cli_test)
gtest_discover_tests(cli_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
