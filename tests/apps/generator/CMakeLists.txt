# The generator's command line: course-compatible good runs, and bad input that must give one
# `generator: error:` line on stderr, exit status 2 and no file left behind.
find_program(ORRERY_BASH bash)
if(NOT ORRERY_BASH)
    message(STATUS "tests/apps/generator: skipped (no bash)")
    return()
endif()
add_test(NAME "generator: command line"
    COMMAND ${ORRERY_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:generator>
            ${CMAKE_CURRENT_BINARY_DIR}/cli-work ${PROJECT_SOURCE_DIR}/data/teapot.patch)
set_tests_properties("generator: command line" PROPERTIES LABELS "cpu;apps")

# A second, independent glTF reader must accept what the generator writes: Debian's gltfpack
# (package gltfpack) reads it and re-encodes it; skipped (exit 77) when gltfpack is not installed.
find_program(ORRERY_GLTFPACK gltfpack)
add_test(NAME "generator: gltfpack reads its glTF"
    COMMAND ${ORRERY_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/gltfpack_test.sh $<TARGET_FILE:generator>
            ${CMAKE_CURRENT_BINARY_DIR}/gltfpack-work ${PROJECT_SOURCE_DIR}/data/teapot.patch
            "${ORRERY_GLTFPACK}")
set_tests_properties("generator: gltfpack reads its glTF" PROPERTIES
    LABELS "cpu;apps" SKIP_RETURN_CODE 77)
