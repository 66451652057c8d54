# Build-system checks. The geometry-only configuration must not look for any GL, windowing or XML
# package: guard.cmake turns such a lookup into a configure error, and this test configures a fresh
# geometry-only tree with it injected.
add_test(NAME "build: geometry configures without GL or XML packages"
    COMMAND ${CMAKE_COMMAND}
        -S ${CMAKE_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/geometry-only
        -G ${CMAKE_GENERATOR}
        -DORRERY_LIBS=geometry
        -DORRERY_BUILD_BENCHMARKS=OFF
        -DCMAKE_PROJECT_TOP_LEVEL_INCLUDES=${CMAKE_CURRENT_SOURCE_DIR}/guard.cmake)
set_tests_properties("build: geometry configures without GL or XML packages" PROPERTIES
    LABELS "cpu;build"
    FAIL_REGULAR_EXPRESSION "looked for a forbidden package")
