# Level-of-detail chains and their selection, the colour curves, no GL (label cpu).
orrery_add_test(render_tests
    SOURCES test_lod.cpp test_color.cpp
    LIBS orrery::render orrery::geometry
    LABELS cpu)
# The render library under OSMesa (label gl): context, GPU resources, lighting against the
# formulas, debug views, golden images of small scenes of our own.
if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(render_gl_tests
        SOURCES test_headless_context.cpp test_gl_resources.cpp test_lighting.cpp
                test_course_look.cpp
                test_views.cpp test_golden.cpp test_picking.cpp
                test_sky.cpp test_shadows.cpp test_emissive_and_blending.cpp test_lod_gl.cpp
                test_impostors.cpp
        LIBS orrery::render orrery::geometry
        LABELS gl
        BACKEND_SUBSET "golden: *") # also under OSMesa: cmake/OrreryTesting.cmake
endif()
# glslangValidator checks every embedded shader file (label cpu: no GL context needed).
orrery_add_shader_tests(orrery_render)
