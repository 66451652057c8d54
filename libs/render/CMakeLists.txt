# orrery::render: OpenGL 4.5 core rendering. Depends on geometry, GLM, glad (generated), stb (image
# resizing only: render opens no file), fmt, meshoptimizer (LOD chains), and the headless context's libraries: EGL and/or
# OSMesa (at least one; ORRERY_WITH_EGL / ORRERY_WITH_OSMESA turn either off).
include(OrreryGlad)
include(OrreryShaders)
find_package(fmt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Level-of-detail chains (src/lod.cpp): Debian's libmeshoptimizer-dev.
find_package(meshoptimizer CONFIG REQUIRED)
option(ORRERY_WITH_EGL "Headless contexts through EGL (libegl-dev)" ON)
option(ORRERY_WITH_OSMESA "Headless contexts through OSMesa (libosmesa6-dev)" ON)
set(ORRERY_HAVE_EGL 0)
set(ORRERY_HAVE_OSMESA 0)
if(ORRERY_WITH_EGL)
    pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
    set(ORRERY_HAVE_EGL 1)
endif()
if(ORRERY_WITH_OSMESA)
    pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
    set(ORRERY_HAVE_OSMESA 1)
endif()
if(NOT ORRERY_HAVE_EGL AND NOT ORRERY_HAVE_OSMESA)
    message(FATAL_ERROR "orrery::render needs a headless GL backend: ORRERY_WITH_EGL or ORRERY_WITH_OSMESA")
endif()
# Read by cmake/OrreryInstall.cmake: the package config looks for the same libraries.
set(ORRERY_HAVE_EGL ${ORRERY_HAVE_EGL} PARENT_SCOPE)
set(ORRERY_HAVE_OSMESA ${ORRERY_HAVE_OSMESA} PARENT_SCOPE)

orrery_add_library(render SOURCES
    src/buffer.cpp
    src/color.cpp
    src/culling.cpp
    src/debug_output.cpp
    src/framebuffer.cpp
    src/gl_object.cpp
    src/headless_context.cpp
    $<$<BOOL:${ORRERY_HAVE_EGL}>:src/headless_egl.cpp>
    $<$<BOOL:${ORRERY_HAVE_OSMESA}>:src/headless_osmesa.cpp>
    src/image.cpp
    src/lod.cpp
    src/mesh.cpp
    src/pass_timer.cpp
    src/pixel_probe.cpp
    src/renderer.cpp
    src/renderer_levels.cpp
    src/renderer_programs.cpp
    src/renderer_pack.cpp
    src/renderer_shadows.cpp
    src/shader.cpp
    src/shadow_pass.cpp
    src/sky_pass.cpp
    src/srgb_resolve.cpp
    src/test_pattern.cpp
    src/texture_array.cpp
    src/texture_set.cpp)
target_link_libraries(orrery_render
    PUBLIC orrery::geometry glm::glm orrery::glad
    PRIVATE PkgConfig::STB fmt::fmt meshoptimizer::meshoptimizer
            $<$<BOOL:${ORRERY_HAVE_EGL}>:PkgConfig::EGL>
            $<$<BOOL:${ORRERY_HAVE_OSMESA}>:PkgConfig::OSMESA>)
target_compile_definitions(orrery_render PRIVATE
    ORRERY_HAVE_EGL=${ORRERY_HAVE_EGL} ORRERY_HAVE_OSMESA=${ORRERY_HAVE_OSMESA})
# GL debug output on in every configuration but Release (the dev, asan and ci presets):
# <orrery/render/debug_output.hpp>.
target_compile_definitions(orrery_render PRIVATE
    ORRERY_GL_DEBUG_DEFAULT=$<IF:$<CONFIG:Release>,0,1>)

# Shaders are files under shaders/, embedded into the library (see cmake/OrreryShaders.cmake).
orrery_embed_shaders(TARGET orrery_render
    NAMESPACE orrery::render::detail FUNCTION render_shader_library LIBRARY_NAME render
    DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
    FILES mesh.vert mesh.geom mesh.frag normals.vert normals.geom color.frag lines.vert lines.frag
          fullscreen.vert resolve.frag sky.vert sky.frag
          shadow_depth.vert shadow_depth.frag shadows.frag impostor.vert
          course.vert course.geom course.frag
    VARIANTS UNLIT "MAX_LIGHTS=8" SHADOWS IMPOSTOR "IMPOSTOR+SHADOWS"
             "EMISSIVE_TEXTURES+POINT_LIGHTS=2+DIRECTIONAL_LIGHTS=0+SPOT_LIGHTS=1+SHADOWS"
             EQUIRECT LINEAR_DEPTH)
