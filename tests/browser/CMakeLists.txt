# The report in a real browser: Debian's chromium driven by playwright-core (web/package.json).
# Runs the tool itself (real runs, then `omnisteer report`), so it depends only on the binary.
find_program(OMNISTEER_NODE node REQUIRED)
add_test(NAME report_browser
         COMMAND ${OMNISTEER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.mjs
                 --cli $<TARGET_FILE:omnisteer> --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(report_browser PROPERTIES LABELS browser TIMEOUT 900
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
