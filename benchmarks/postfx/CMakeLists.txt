if(ORRERY_BUILD_GL_TESTS)
    orrery_add_benchmark(bench_postfx SOURCES bench_postfx.cpp
        LIBS orrery::postfx orrery::glad LABELS gl)
endif()
