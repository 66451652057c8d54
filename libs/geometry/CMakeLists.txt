# orrery::geometry: meshes and the generators. Depends on GLM and, for glTF import, tinygltf:
# no GL, no XML.
orrery_add_library(geometry SOURCES
    src/mesh.cpp
    src/result.cpp
    src/detail.cpp
    src/text.cpp
    src/input_text.cpp
    src/flat.cpp
    src/round.cpp
    src/bezier.cpp
    src/bezier_surface.cpp
    src/course_uv.cpp
    src/model_3d.cpp
    src/polygon.cpp
    src/model_obj.cpp
    src/model_mtl.cpp
    src/model_gltf.cpp
    src/model_parts.cpp
    src/model_gltf_read.cpp
    src/model_gltf_material.cpp
    src/model_glb_direct.cpp)
target_link_libraries(orrery_geometry PUBLIC glm::glm)
# glTF import: Debian's tinygltf (libtinygltf-dev, a shared library), private to geometry.
find_package(TinyGLTF REQUIRED)
target_link_libraries(orrery_geometry PRIVATE TinyGLTF::TinyGLTF)
# asset.generator of the glTF files it writes.
target_compile_definitions(orrery_geometry PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
# The float tessellator's loops take square roots of sums of squares (never negative): without
# errno for sqrt() they vectorise. Results are the same, sqrt is correctly rounded either way.
set_source_files_properties(src/bezier_surface.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>")
