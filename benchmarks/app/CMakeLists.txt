# The demo's frame time under OSMesa (bench_demo.cpp), once the build assembles the demo.
if(TARGET demo-scene AND TARGET orrery_engine_bridge)
    orrery_add_benchmark(app_benchmarks SOURCES bench_demo.cpp LIBS orrery_engine_bridge
        LABELS gl)
    target_compile_definitions(app_benchmarks PRIVATE ORRERY_DEMO_DIR="${ORRERY_DEMO_DIR}")
    add_dependencies(app_benchmarks demo-scene)
endif()
