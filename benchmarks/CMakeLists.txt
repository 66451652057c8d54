# One folder per library, one executable per folder: bench_<library> (scripts/bench.sh runs them).
foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
        add_subdirectory(${lib})
    endif()
endforeach()

# scripts/perf-summary.py, once in --quick mode, so that it cannot rot with the benchmarks it
# reads (names, counters): it passes when every measurement ran and the table is printed, whether
# or not each row meets its target (a parallel test run is no measurement). Not in Debug builds
# (the asan preset): there the demo's frames alone take minutes.
find_package(Python3 COMPONENTS Interpreter)
set(_summary_targets bench_geometry bench_scene bench_postfx bench_render bench_stage engine)
set(_summary_ready ${Python3_Interpreter_FOUND})
foreach(target IN LISTS _summary_targets)
    if(NOT TARGET ${target})
        set(_summary_ready FALSE)
    endif()
endforeach()
if(_summary_ready AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
    add_test(NAME "perf-summary.py: a quick run prints every row"
        COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/perf-summary.py
            --build ${CMAKE_BINARY_DIR} --quick)
    set_tests_properties("perf-summary.py: a quick run prints every row" PROPERTIES
        LABELS "benchmark;gl"
        PASS_REGULAR_EXPRESSION "\\| teapot tessellation[^\n]*\\|"
        FAIL_REGULAR_EXPRESSION "perf-summary.py: "
        TIMEOUT 600)
endif()
