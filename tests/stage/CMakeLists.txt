# The stage library: loading with decoded textures and the renderer's limits, image files, the
# frame builder's colour rule and camera, sequences, the cameras (label cpu); the frame loop,
# the presenter and the demo's golden image under OSMesa (label gl).
orrery_add_test(stage_tests
    SOURCES test_camera.cpp test_compare.cpp test_frame_builder.cpp test_image_file.cpp test_loaded_scene.cpp
            test_model_materials.cpp test_sequence.cpp test_sky_and_shadow_limits.cpp
    LIBS orrery::stage
    LABELS cpu)
if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(stage_gl_tests
        SOURCES test_stage_gl.cpp test_demo_golden.cpp test_model_materials_gl.cpp
                test_models_golden.cpp
        LIBS orrery::stage
        LABELS gl
        # Also under OSMesa (cmake/OrreryTesting.cmake); not the demo goldens: 20 s each.
        BACKEND_SUBSET "the presenter: *")
    # The demo and the window scene are built by the programs; without them (a partial build) the
    # cases that need them skip, saying so.
    target_compile_definitions(stage_gl_tests PRIVATE
        ORRERY_WINDOW_SCENE="${ORRERY_WINDOW_SCENE}" ORRERY_DEMO_DIR="${ORRERY_DEMO_DIR}"
        ORRERY_MODELS_SCENE="${ORRERY_MODELS_SCENE}")
    foreach(_needed IN ITEMS orrery_window_scene orrery_models_scene demo-scene)
        if(TARGET ${_needed})
            add_dependencies(stage_gl_tests ${_needed})
        endif()
    endforeach()
endif()
