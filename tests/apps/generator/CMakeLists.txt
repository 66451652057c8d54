# The generator's command line: course-compatible good runs, and bad input that must give one
# `generator: error:` line on stderr, exit status 2 and no file left behind.
find_program(ORRERY_BASH bash)
if(NOT ORRERY_BASH)
    message(STATUS "tests/apps/generator: skipped (no bash)")
    return()
endif()
add_test(NAME "generator: command line"
    COMMAND ${ORRERY_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:generator>
            ${CMAKE_CURRENT_BINARY_DIR}/cli-work ${ORRERY_CONFORMANCE_DIR})
set_tests_properties("generator: command line" PROPERTIES LABELS "cpu;apps")
