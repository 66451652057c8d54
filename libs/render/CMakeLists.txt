# orrery::render: OpenGL 4.5 core rendering. Depends on geometry, GLM, glad (generated), stb (image
# resizing only: render opens no file), OSMesa, fmt.
include(OrreryGlad)
include(OrreryShaders)
find_package(fmt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

orrery_add_library(render SOURCES
    src/buffer.cpp
    src/color.cpp
    src/debug_output.cpp
    src/framebuffer.cpp
    src/gl_object.cpp
    src/headless_context.cpp
    src/image.cpp
    src/mesh.cpp
    src/renderer.cpp
    src/shader.cpp
    src/srgb_resolve.cpp
    src/test_pattern.cpp
    src/texture_array.cpp)
target_link_libraries(orrery_render
    PUBLIC orrery::geometry glm::glm orrery::glad
    PRIVATE PkgConfig::OSMESA PkgConfig::STB fmt::fmt)
# GL debug output on in every configuration but Release (the dev, asan and ci presets):
# <orrery/render/debug_output.hpp>.
target_compile_definitions(orrery_render PRIVATE
    ORRERY_GL_DEBUG_DEFAULT=$<IF:$<CONFIG:Release>,0,1>)

# Shaders are files under shaders/, embedded into the library (see cmake/OrreryShaders.cmake).
orrery_embed_shaders(TARGET orrery_render
    NAMESPACE orrery::render::detail FUNCTION render_shader_library LIBRARY_NAME render
    DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
    FILES mesh.vert mesh.geom mesh.frag normals.vert normals.geom color.frag lines.vert lines.frag
          fullscreen.vert resolve.frag course.vert course.geom course.frag
    VARIANTS UNLIT "MAX_LIGHTS=8")
