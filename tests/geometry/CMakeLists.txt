orrery_add_test(geometry_tests
    SOURCES mesh_checks.cpp test_primitives.cpp test_bezier.cpp test_model_file.cpp
            test_teapot.cpp test_gltf.cpp test_obj.cpp test_regressions.cpp test_gltf_import.cpp
            test_glb_direct.cpp test_course_uv.cpp
    LIBS orrery::geometry
    LABELS cpu)
# gltfpack (Debian: gltfpack) writes the quantized glTF the import test reads; without it that
# case skips, saying so.
find_program(ORRERY_GLTFPACK_PROGRAM gltfpack)
if(NOT ORRERY_GLTFPACK_PROGRAM)
    set(ORRERY_GLTFPACK_PROGRAM "")
endif()
target_compile_definitions(geometry_tests PRIVATE ORRERY_VERSION="${PROJECT_VERSION}"
    ORRERY_GLTFPACK="${ORRERY_GLTFPACK_PROGRAM}")

# The glTF writer read back by an independent reader, Debian's tinygltf (libtinygltf-dev), linked
# into this test alone: the library itself needs GLM only.
find_package(TinyGLTF QUIET)
if(TinyGLTF_FOUND)
    orrery_add_test(geometry_gltf_tests
        SOURCES test_gltf_reader.cpp
        LIBS orrery::geometry TinyGLTF::TinyGLTF
        LABELS cpu)
else()
    message(STATUS "tests/geometry: tinygltf not found (libtinygltf-dev); glTF round trip skipped")
    add_test(NAME "geometry_gltf_tests: skipped"
        COMMAND ${CMAKE_COMMAND} -E echo "SKIP: tinygltf not installed (Debian: libtinygltf-dev)")
    set_tests_properties("geometry_gltf_tests: skipped" PROPERTIES
        LABELS cpu SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
