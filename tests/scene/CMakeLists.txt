# The scene library's tests (label cpu): the dialect, the maths, the official scenes, bad input.
orrery_add_test(scene_tests
    SOURCES test_curve.cpp test_transform.cpp test_parse.cpp test_conformance.cpp
            test_bad_scenes.cpp test_models.cpp test_plan.cpp test_regressions.cpp
            test_skybox.cpp
    LIBS orrery::scene
    LABELS cpu)

