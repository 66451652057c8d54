if(ORRERY_BUILD_GL_TESTS)
    orrery_add_benchmark(bench_render SOURCES bench_render.cpp
        LIBS orrery::render orrery::geometry orrery::glad LABELS gl)
endif()
