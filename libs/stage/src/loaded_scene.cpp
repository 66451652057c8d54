#include <orrery/stage/loaded_scene.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <thread>

#include <fmt/format.h>

#include <orrery/render/renderer.hpp>
#include <orrery/scene/models.hpp>
#include <orrery/stage/image_file.hpp>

namespace orrery::stage {

namespace {

struct Decoded {
    std::vector<render::Image> images;
    std::vector<std::optional<Error>> errors; // per texture
};

// Every texture of the scene decoded, spread over the machine's cores (decoding a few large JPEGs
// is most of a scene's load time).
Decoded decode_textures(const scene::Scene& s) {
    const std::size_t count = s.textures.size();
    Decoded out{std::vector<render::Image>(count), std::vector<std::optional<Error>>(count)};
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < count; i = next++) {
            Result<render::Image> image = read_image(s.textures[i].path);
            if (image) {
                out.images[i] = std::move(image).value();
            } else {
                out.errors[i] = image.error();
            }
        }
    };
    const std::size_t threads =
        std::min<std::size_t>(count, std::max(1U, std::thread::hardware_concurrency()));
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < threads; ++t) {
        pool.emplace_back(work);
    }
    work();
    return out;
}

// The sky's images: each decoded, the cube faces square and of one size. Errors at the image's
// own line (the <skybox> element's).
std::vector<render::Image> decode_sky(const scene::Scene& s, std::vector<Error>& errors) {
    std::vector<render::Image> images;
    if (!s.skybox) {
        return images;
    }
    const std::string file = s.source.string();
    bool ok = true;
    for (const scene::FileEntry& entry : s.skybox->images) {
        Result<render::Image> image = read_image(entry.path);
        if (!image) {
            errors.push_back(
                Error{file, entry.line,
                      fmt::format("skybox image '{}': {}", entry.file, image.error().describe())});
            ok = false;
            continue;
        }
        images.push_back(std::move(image).value());
    }
    if (!ok) {
        return {};
    }
    if (s.skybox->cube()) {
        const render::Image& first = images.front();
        for (std::size_t i = 0; i < images.size(); ++i) {
            const render::Image& face = images[i];
            if (face.width != face.height || face.width != first.width) {
                errors.push_back(Error{
                    file, s.skybox->images[i].line,
                    fmt::format("skybox face '{}' is {}x{}: the six faces of a cube map must be "
                                "square and of one size ('{}' is {}x{})",
                                s.skybox->images[i].file, face.width, face.height,
                                s.skybox->images[0].file, first.width, first.height)});
                return {};
            }
        }
    }
    return images;
}

} // namespace

std::vector<Error> check_renderer_limits(const scene::Scene& s) {
    std::vector<Error> errors;
    const std::string file = s.source.string();
    std::array<int, 3> seen{};
    constexpr std::array<const char*, 3> kinds{"point", "directional", "spot"};
    for (const scene::Light& light : s.lights) {
        const auto kind = static_cast<std::size_t>(light.type);
        if (++seen[kind] == render::max_lights_per_kind + 1) {
            errors.push_back(Error{
                file, light.line,
                fmt::format("more than {} {} lights: the renderer draws at most {} of each kind",
                            render::max_lights_per_kind, kinds[kind],
                            render::max_lights_per_kind)});
        }
    }
    // Shadow maps: directional and spot lights share one limit, point lights have their own.
    int shadowed_2d = 0;
    int shadowed_cube = 0;
    for (const scene::Light& light : s.lights) {
        if (!light.shadows) {
            continue;
        }
        int& count = light.type == scene::LightType::Point ? shadowed_cube : shadowed_2d;
        if (++count == render::max_shadow_maps + 1) {
            errors.push_back(
                Error{file, light.line,
                      fmt::format(
                          "more than {} {} lights cast shadows: the renderer draws at most {} "
                          "shadow maps of that kind",
                          render::max_shadow_maps,
                          light.type == scene::LightType::Point ? "point" : "directional and spot",
                          render::max_shadow_maps)});
        }
    }
    if (s.textures.size() > static_cast<std::size_t>(render::max_texture_layers)) {
        const scene::FileEntry& first_over = s.textures[render::max_texture_layers];
        errors.push_back(Error{file, first_over.line,
                               fmt::format("more than {} distinct textures: the renderer holds at "
                                           "most {} (this is texture {})",
                                           render::max_texture_layers, render::max_texture_layers,
                                           render::max_texture_layers + 1)});
    }
    return errors;
}

LoadReport load_scene_report(const std::filesystem::path& xml) {
    scene::LoadReport parsed = scene::load_scene_report(xml);
    if (!parsed.ok()) {
        return {std::nullopt, std::move(parsed.errors)};
    }
    scene::Scene& s = *parsed.scene;
    LoadReport report;
    report.errors = check_renderer_limits(s);
    scene::ModelLoad models = scene::load_models(s);
    report.errors.insert(report.errors.end(), models.errors.begin(), models.errors.end());
    Decoded textures = decode_textures(s);
    for (std::size_t i = 0; i < s.textures.size(); ++i) {
        if (const auto& error = textures.errors[i]) {
            const scene::FileEntry& t = s.textures[i];
            report.errors.push_back(
                Error{s.source.string(), t.line,
                      fmt::format("texture '{}': {}", t.file, error->describe())});
        }
    }
    std::vector<render::Image> sky = decode_sky(s, report.errors);
    std::stable_sort(report.errors.begin(), report.errors.end(),
                     [](const Error& a, const Error& b) { return a.line < b.line; });
    if (report.errors.empty()) {
        report.scene = LoadedScene{std::move(s), std::move(models.meshes),
                                   std::move(textures.images), std::move(sky)};
    }
    return report;
}

Result<LoadedScene> load_scene(const std::filesystem::path& xml) {
    LoadReport report = load_scene_report(xml);
    if (!report.ok()) {
        return report.errors.front();
    }
    return std::move(*report.scene);
}

} // namespace orrery::stage
