if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(render_gl_tests
        SOURCES main.cpp test_headless_context.cpp test_gl_resources.cpp test_lighting.cpp
                test_views.cpp test_golden.cpp
        LIBS orrery::render orrery::geometry
        LABELS gl)
endif()
# glslangValidator checks every embedded shader file (label cpu: no GL context needed).
orrery_add_shader_tests(orrery_render)

# Conformance with the course's screenshots: runs the engine on the staged official scenes
# (cmake/OrreryConformance.cmake). Built always; its cases skip, saying why, when the engine or
# the staged data is absent.
if(ORRERY_BUILD_GL_TESTS)
    set(_engine "")
    if(TARGET engine)
        set(_engine "$<TARGET_FILE:engine>")
    endif()
    orrery_add_test(render_conformance_tests
        SOURCES main.cpp test_conformance.cpp
        LIBS orrery::render
        LABELS gl)
    target_compile_definitions(render_conformance_tests PRIVATE
        ORRERY_ENGINE="${_engine}"
        ORRERY_STAGED_CONFORMANCE_DIR="${ORRERY_STAGED_CONFORMANCE_DIR}"
        # The frame time of the test_3_1 screenshot is unknown: docs/CONFORMANCE.md, "test_3_1".
        ORRERY_TEST_3_1_TIME="26.85")
    if(TARGET engine)
        add_dependencies(render_conformance_tests engine)
    endif()
    if(TARGET orrery_conformance_data)
        add_dependencies(render_conformance_tests orrery_conformance_data)
    endif()
endif()
