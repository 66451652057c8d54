#pragma once
// Procedural planet textures for the demo scene: equirectangular maps (u = longitude, v = latitude,
// row 0 at the north pole), made from 3D noise sampled on the unit sphere so that they have no seam
// at u = 0 and no pinching at the poles.

#include <cstdint>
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

/// A night sky for the demo's <skybox>: an equirectangular map (the layout Renderer::set_sky()
/// reads: u = longitude with -Z at the centre, row 0 looking up +Y) of `stars` stars spread
/// uniformly over the sphere (so denser rows near the poles of the map, as the projection
/// stretches them), brightness falling off as a power law, a few tinted blue or orange, over a
/// faint band of noise along a tilted great circle (a Milky Way). Black elsewhere. Depends only on
/// the arguments. Precondition: width >= 8, height >= 4, stars >= 0.
[[nodiscard]] render::Image star_field(int width, int height, int stars = 6000,
                                       std::uint32_t seed = 1);

/// Resamples `source` to width x height with a box filter (minification) or bilinear
/// interpolation (magnification), wrapping horizontally; alpha is set to 255.
[[nodiscard]] render::Image resample(const render::Image& source, int width, int height);

} // namespace orrery::demo
