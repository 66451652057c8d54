# orrery::render: OpenGL 4.5 core rendering. Depends on geometry, GLM, glad (generated), stb, OSMesa.
include(OrreryGlad)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

orrery_add_library(render SOURCES
    src/headless_context.cpp
    src/image.cpp
    src/test_pattern.cpp)
target_link_libraries(orrery_render
    PUBLIC orrery::geometry glm::glm orrery::glad
    PRIVATE PkgConfig::OSMESA PkgConfig::STB)
