orrery_add_test(geometry_tests
    SOURCES mesh_checks.cpp test_primitives.cpp test_bezier.cpp test_model_file.cpp
            test_teapot.cpp
    LIBS orrery::geometry
    LABELS cpu)
