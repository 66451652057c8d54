# orrery::scene: the XML scene dialect, the scene graph and its animation. Depends on geometry and
# GLM (public), tinyxml2 and fmt (private: they never appear in a public header). No GL.
find_package(tinyxml2 CONFIG QUIET)
if(TARGET tinyxml2::tinyxml2)
    set(_orrery_tinyxml2 tinyxml2::tinyxml2)
else()
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
    set(_orrery_tinyxml2 PkgConfig::TINYXML2)
endif()
# Read by cmake/OrreryInstall.cmake: the package config looks tinyxml2 up the same way.
set(ORRERY_TINYXML2_TARGET ${_orrery_tinyxml2} PARENT_SCOPE)
find_package(fmt CONFIG REQUIRED) # messages; private, never in a public header

orrery_add_library(scene SOURCES
    src/curve.cpp
    src/evaluate.cpp
    src/models.cpp
    src/parse_attributes.cpp
    src/parse_groups.cpp
    src/parse_lights.cpp
    src/parse_world.cpp
    src/parse_sky.cpp
    src/paths.cpp
    src/plan.cpp
    src/text.cpp
    src/transform.cpp
    src/xml_bounds.cpp)
# The plan's align_bases() takes square roots of sums of squares (never negative): without errno
# sqrt() is one instruction, with no branch to the library call. Results are the same, sqrt is
# correctly rounded either way.
set_source_files_properties(src/plan.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>")
target_link_libraries(orrery_scene
    PUBLIC orrery::geometry glm::glm
    PRIVATE ${_orrery_tinyxml2} fmt::fmt)
