# Test and benchmark helpers shared by tests/<lib>/ and benchmarks/<lib>/.

# Where the course's reference data lives (scenes, screenshots, textures, teapot.patch).
# Tests read it from here and skip with a message when it is absent; it is never copied.
set(ORRERY_CONFORMANCE_DIR "${CMAKE_SOURCE_DIR}/../shared/conformance" CACHE PATH
    "Folder of the official course scenes (reference data, not part of the repository)")

# Mesa's software GL driver, which gl_main.cpp keeps loaded under AddressSanitizer (see there).
find_file(ORRERY_MESA_SOFTWARE_DRIVER swrast_dri.so
    PATHS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri" /usr/lib/dri /usr/lib64/dri
    NO_DEFAULT_PATH
    DOC "Mesa's swrast_dri.so (pinned in memory by the GL test main under ASan); may be absent")
if(NOT ORRERY_MESA_SOFTWARE_DRIVER)
    set(ORRERY_MESA_SOFTWARE_DRIVER "")
endif()

# The GL suite under each headless backend (docs/engine.md, "Headless rendering"). The gl tests
# run once with the backend ORRERY_GL names (auto when unset: EGL when it gives 4.5 core, else
# OSMesa). Each test's BACKEND_SUBSET (the golden images) runs again under OSMesa, labelled
# gl-osmesa, so both backends are exercised without doubling the suite's time. The backends listed
# here get the whole gl suite again instead, labelled gl-<backend> (e.g. "egl;osmesa", then
# `ctest -L gl-osmesa`).
set(ORRERY_GL_SUITES "" CACHE STRING
    "Headless backends (egl, osmesa) to run the whole gl test suite under again, label gl-<backend>")

# orrery_add_test(NAME SOURCES ... LIBS ... [LABELS ...] [BACKEND_SUBSET doctest-test-spec])
# One doctest executable, its test cases discovered into ctest, linked with orrery::test_support
# (tests/support) and its main: gl_main.cpp for the labels gl and window (a GL error reported by
# the driver fails the test; --gl=BACKEND picks the headless backend), main.cpp otherwise. Targets
# are named <folder>_tests (CPU), <folder>_gl_tests, <folder>_window_tests.
function(orrery_add_test name)
    cmake_parse_arguments(ARG "" "BACKEND_SUBSET" "SOURCES;LIBS;LABELS" ${ARGN})
    find_package(doctest REQUIRED)
    include("${doctest_DIR}/doctest.cmake") # doctestConfig.cmake adds its module path only once
    set(labels ${ARG_LABELS})
    if(NOT labels)
        set(labels cpu)
    endif()
    set(main "${ORRERY_TEST_MAIN}")
    if("gl" IN_LIST labels OR "window" IN_LIST labels)
        set(main "${ORRERY_TEST_GL_MAIN}")
    endif()
    add_executable(${name} ${ARG_SOURCES} ${main})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} orrery::test_support orrery::warnings)
    target_compile_definitions(${name} PRIVATE
        ORRERY_MESA_SOFTWARE_DRIVER="${ORRERY_MESA_SOFTWARE_DRIVER}"
        ORRERY_CONFORMANCE_DIR="${ORRERY_CONFORMANCE_DIR}"
        ORRERY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        ORRERY_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/${name}-output")
    file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${name}-output")
    doctest_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${labels}"
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    if(NOT "gl" IN_LIST labels)
        return()
    endif()
    foreach(backend IN ITEMS egl osmesa)
        if(backend IN_LIST ORRERY_GL_SUITES)
            set(spec "")
        elseif(backend STREQUAL "osmesa" AND ARG_BACKEND_SUBSET)
            set(spec TEST_SPEC "${ARG_BACKEND_SUBSET}")
        else()
            continue()
        endif()
        doctest_discover_tests(${name} ${spec} EXTRA_ARGS "--gl=${backend}"
            TEST_PREFIX "${name} [${backend}]: " PROPERTIES LABELS "gl-${backend}"
            WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endforeach()
endfunction()

# orrery_add_benchmark(NAME SOURCES ... LIBS ... [LABELS ...])
# One Google Benchmark executable (named bench_<library>), plus a ctest entry (label 'benchmark'
# and LABELS) that runs every case once with a tiny minimum time so benchmarks cannot rot. Full
# runs: scripts/bench.sh.
function(orrery_add_benchmark name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
    find_package(benchmark REQUIRED)
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark orrery::warnings)
    target_compile_definitions(${name} PRIVATE
        ORRERY_CONFORMANCE_DIR="${ORRERY_CONFORMANCE_DIR}"
        ORRERY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/benchmarks")
    add_test(NAME "${name}: smoke" COMMAND ${name} --benchmark_min_time=0.0001)
    set_tests_properties("${name}: smoke" PROPERTIES LABELS "benchmark;${ARG_LABELS}")
endfunction()
