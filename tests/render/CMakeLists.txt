if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(render_gl_tests
        SOURCES main.cpp test_headless_context.cpp
        LIBS orrery::render
        LABELS gl)
endif()
