# Scene parsing and evaluation benchmarks (docs/PERFORMANCE.md, section "scene").
find_package(tinyxml2 CONFIG QUIET)
if(TARGET tinyxml2::tinyxml2)
    set(_bench_tinyxml2 tinyxml2::tinyxml2)
else()
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(BENCH_TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
    set(_bench_tinyxml2 PkgConfig::BENCH_TINYXML2)
endif()
orrery_add_benchmark(bench_scene
    SOURCES bench_scene.cpp
    LIBS orrery::scene ${_bench_tinyxml2}
    LABELS cpu)
