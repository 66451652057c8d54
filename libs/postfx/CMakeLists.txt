# orrery::postfx: bright pass, bloom (ping-pong Gaussian or mip chain), composite with
# tone mapping and gamma: a render::ResolvePass. Depends on render (GL infrastructure, Program,
# RenderTarget, ResolvePass) and fmt.
include(OrreryShaders)
find_package(fmt CONFIG REQUIRED)

orrery_add_library(postfx SOURCES
    src/formulas.cpp
    src/pipeline.cpp
    src/settings.cpp)
target_link_libraries(orrery_postfx PUBLIC orrery::render glm::glm PRIVATE orrery::glad fmt::fmt)

# Shaders are files under shaders/, embedded into the library (see cmake/OrreryShaders.cmake).
# The full-screen triangle vertex shader is render's fullscreen.vert.
orrery_embed_shaders(TARGET orrery_postfx
    NAMESPACE orrery::postfx::detail FUNCTION postfx_shader_library LIBRARY_NAME postfx
    DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
    FILES copy.frag bright.frag blur.frag prefilter.frag downsample.frag upsample.frag
          composite.frag bright_weight.frag
    VARIANTS "LINEAR_TAPS;KARIS;KNEE;KARIS+KNEE;BLOOM_FULL;BLOOM_CHAIN;BRIGHT_OUTPUT"
             "BLOOM_CHAIN+TONE_MAPPER=1+ENCODING=0" "TONE_MAPPER=2+ENCODING=1"
             "BLOOM_FULL+TONE_MAPPER=3+ENCODING=2")
