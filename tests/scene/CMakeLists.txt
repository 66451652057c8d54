# The scene library's tests (label cpu): the dialect, the maths, the official scenes, bad input.
orrery_add_test(scene_tests
    SOURCES test_curve.cpp test_transform.cpp test_parse.cpp test_conformance.cpp
            test_bad_scenes.cpp test_models.cpp test_plan.cpp test_regressions.cpp
    LIBS orrery::scene
    LABELS cpu)

# End-to-end tests of the engine's non-GL modes: they run the real binary.
if(TARGET engine)
    orrery_add_test(engine_cli_tests
        SOURCES test_engine_cli.cpp
        LIBS orrery::scene orrery::geometry
        LABELS cpu)
    target_compile_definitions(engine_cli_tests PRIVATE
        ORRERY_ENGINE_EXE="$<TARGET_FILE:engine>"
        ORRERY_STAGED_CONFORMANCE_DIR="${ORRERY_STAGED_CONFORMANCE_DIR}")
    add_dependencies(engine_cli_tests engine)
    if(TARGET orrery_conformance_data)
        add_dependencies(engine_cli_tests orrery_conformance_data)
    endif()
endif()
