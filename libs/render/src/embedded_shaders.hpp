#pragma once
// Private: the function orrery_embed_shaders() generates for libs/render/shaders.

#include <orrery/render/shader.hpp>

namespace orrery::render::detail {
const ShaderLibrary& render_shader_library();
} // namespace orrery::render::detail
