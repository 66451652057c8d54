#include <orrery/stage/picking.hpp>

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace orrery::stage {

glm::vec3 unproject(glm::vec2 pixel, float depth, int width, int height, const glm::mat4& view,
                    const glm::mat4& projection) {
    const glm::vec4 ndc(2.0f * pixel.x / static_cast<float>(width) - 1.0f,
                        1.0f - 2.0f * pixel.y / static_cast<float>(height), 2.0f * depth - 1.0f,
                        1.0f);
    const glm::vec4 world = glm::inverse(projection * view) * ndc;
    return glm::vec3(world) / world.w;
}

std::optional<PickHit> resolve_pick(const scene::Scene& scene,
                                    const std::vector<scene::Draw>& draws,
                                    const scene::CameraFrame& camera,
                                    const render::PixelSample& sample, int x, int y, int width,
                                    int height) {
    if (sample.object == render::no_object || sample.object > draws.size()) {
        return std::nullopt;
    }
    const std::size_t index = sample.object - 1;
    const scene::Draw& draw = draws[index];
    PickHit hit;
    hit.draw = index;
    hit.node = draw.node;
    hit.model = draw.model;
    hit.line = draw.instance < scene.instances.size() ? scene.instances[draw.instance].line : 0;
    hit.depth = sample.depth;
    const glm::vec2 centre(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    hit.world = unproject(centre, sample.depth, width, height, camera.view, camera.projection);
    hit.view_depth = -(camera.view * glm::vec4(hit.world, 1.0f)).z;
    return hit;
}

} // namespace orrery::stage
