# doctest's config adds its script folder to CMAKE_MODULE_PATH only when it first creates its
# target; found here at directory scope, both orrery_add_test() calls below can include(doctest).
find_package(doctest REQUIRED)
orrery_add_test(postfx_tests
    SOURCES main.cpp test_formulas.cpp
    LIBS orrery::postfx)
if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(postfx_gl_tests
        SOURCES main.cpp test_blur.cpp test_chain.cpp test_bright_pass.cpp test_tone_map.cpp
                test_composite.cpp
        LIBS orrery::postfx orrery::glad
        LABELS gl)
endif()
# glslangValidator checks every embedded shader file (label cpu: no GL context needed).
orrery_add_shader_tests(orrery_postfx)

# engine --headless with the post-processing flags (needs the engine and the staged scenes; skips
# saying why without them).
if(ORRERY_BUILD_GL_TESTS)
    set(_engine "")
    if(TARGET engine)
        set(_engine "$<TARGET_FILE:engine>")
    endif()
    orrery_add_test(postfx_engine_tests
        SOURCES main.cpp test_engine.cpp
        LIBS orrery::render
        LABELS gl)
    target_compile_definitions(postfx_engine_tests PRIVATE
        ORRERY_ENGINE="${_engine}"
        ORRERY_STAGED_CONFORMANCE_DIR="${ORRERY_STAGED_CONFORMANCE_DIR}")
    if(TARGET engine)
        add_dependencies(postfx_engine_tests engine)
    endif()
    if(TARGET orrery_conformance_data)
        add_dependencies(postfx_engine_tests orrery_conformance_data)
    endif()
endif()
