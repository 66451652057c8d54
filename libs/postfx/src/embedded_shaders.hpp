#pragma once
// Private: the function orrery_embed_shaders() generates for libs/postfx/shaders.

#include <orrery/render/shader.hpp>

namespace orrery::postfx::detail {
const render::ShaderLibrary& postfx_shader_library();
} // namespace orrery::postfx::detail
