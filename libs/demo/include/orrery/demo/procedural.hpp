#pragma once
// Procedural planet textures for the demo scene: equirectangular maps (u = longitude, v = latitude,
// row 0 at the north pole), made from 3D noise sampled on the unit sphere so that they have no seam
// at u = 0 and no pinching at the poles.

#include <string>
#include <string_view>
#include <vector>

#include <orrery/render/image.hpp>

namespace orrery::demo {

/// The names of the textures procedural_texture() knows, in a stable order.
[[nodiscard]] const std::vector<std::string>& procedural_texture_names();

/// Renders the texture called `name` (one of procedural_texture_names()) at width x height.
/// The result depends only on the name and the size. Precondition: a known name, width >= 8,
/// height >= 4.
[[nodiscard]] render::Image procedural_texture(std::string_view name, int width, int height);

/// Resamples `source` to width x height with a box filter (minification) or bilinear
/// interpolation (magnification), wrapping horizontally; alpha is set to 255.
[[nodiscard]] render::Image resample(const render::Image& source, int width, int height);

} // namespace orrery::demo
