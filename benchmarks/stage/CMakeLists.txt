# The demo's frame time under OSMesa (bench_stage.cpp), once the build assembles the demo.
if(TARGET demo-scene AND ORRERY_BUILD_GL_TESTS)
    orrery_add_benchmark(bench_stage SOURCES bench_stage.cpp LIBS orrery::stage LABELS gl)
    target_compile_definitions(bench_stage PRIVATE ORRERY_DEMO_DIR="${ORRERY_DEMO_DIR}")
    add_dependencies(bench_stage demo-scene)
endif()
