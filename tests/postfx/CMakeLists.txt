# The postfx library: the formulas on the CPU (label cpu) and each pass under OSMesa against them
# (label gl).
orrery_add_test(postfx_tests
    SOURCES test_formulas.cpp
    LIBS orrery::postfx)
if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(postfx_gl_tests
        SOURCES test_blur.cpp test_chain.cpp test_bright_pass.cpp test_tone_map.cpp
                test_composite.cpp
        LIBS orrery::postfx orrery::glad
        LABELS gl)
endif()
# glslangValidator checks every embedded shader file (label cpu: no GL context needed).
orrery_add_shader_tests(orrery_postfx)
