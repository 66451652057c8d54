#include <orrery/stage/loaded_scene.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <unordered_map>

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

using Embedded = std::shared_ptr<const std::vector<std::byte>>;

// Every texture of the scene decoded, spread over the machine's cores (decoding a few large JPEGs
// is most of a scene's load time). `embedded[i]`, when set, holds texture i's encoded bytes (an
// image inside a glTF file) instead of its file.
Decoded decode_textures(const scene::Scene& s, const std::vector<Embedded>& embedded) {
    const std::size_t count = s.textures.size();
    Decoded out{std::vector<render::Image>(count), std::vector<std::optional<Error>>(count)};
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < count; i = next++) {
            // An exception must not leave a worker thread (std::terminate): out of memory is
            // this texture's error.
            try {
                Result<render::Image> image = embedded[i]
                                                  ? decode_image(*embedded[i], s.textures[i].file)
                                                  : read_image(s.textures[i].path);
                if (image) {
                    out.images[i] = std::move(image).value();
                } else {
                    out.errors[i] = image.error();
                }
            } catch (const std::bad_alloc&) {
                out.images[i] = render::Image();
                out.errors[i] = Error{s.textures[i].path.string(), 0,
                                      "out of memory reading and decoding the image"};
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

namespace {

// The model files' parts as meshes of their own, and their textures as entries of the scene's
// texture table, so they are decoded, limited and uploaded like the XML's own.
struct Parts {
    std::vector<geometry::MeshData> meshes;
    std::vector<LoadedModel> models;
    std::vector<Embedded> embedded;          // per Scene::textures entry
    std::vector<std::string> texture_origin; // per entry: "" (the XML's) or the model's file
};

Parts split_models(scene::Scene& s, std::vector<geometry::ModelData>& files) {
    Parts out;
    out.models.resize(files.size());
    out.embedded.resize(s.textures.size());
    out.texture_origin.resize(s.textures.size());
    std::unordered_map<std::string, std::uint32_t> by_path;
    for (std::uint32_t i = 0; i < s.textures.size(); ++i) {
        by_path.emplace(s.textures[i].path.lexically_normal().string(), i);
    }
    const std::filesystem::path folder = s.source.parent_path();
    for (std::size_t m = 0; m < files.size(); ++m) {
        geometry::ModelData& file = files[m];
        const scene::FileEntry& entry = s.models[m];
        for (const geometry::MeshPart& part : file.parts) {
            ModelPart drawn;
            drawn.mesh = static_cast<std::uint32_t>(out.meshes.size());
            out.meshes.push_back(geometry::part_mesh(file, part));
            // MTL's -s / -o: the part's own texture coordinates carry them (the renderer has no
            // per-material uv transform).
            const geometry::TextureRef& uv = file.materials[part.material].diffuse_texture;
            if (uv.scale != glm::vec2(1.0f) || uv.offset != glm::vec2(0.0f)) {
                for (glm::vec2& t : out.meshes.back().uvs) {
                    t = t * uv.scale + uv.offset;
                }
            }
            // The part's textures as entries of the texture table: an embedded image's bytes
            // move there (the part keeps its label), a file is one entry however many use it.
            const auto add_texture =
                [&](geometry::TextureRef& texture) -> std::optional<std::uint32_t> {
                if (!texture.embedded.empty()) {
                    const auto index = static_cast<std::uint32_t>(s.textures.size());
                    s.textures.push_back({entry.path, texture.label, entry.line});
                    out.embedded.push_back(std::make_shared<const std::vector<std::byte>>(
                        std::move(texture.embedded)));
                    texture.embedded.clear();
                    out.texture_origin.push_back(entry.file);
                    return index;
                }
                if (texture.path.empty()) {
                    return std::nullopt;
                }
                const std::string key = texture.path.lexically_normal().string();
                auto [at, added] =
                    by_path.emplace(key, static_cast<std::uint32_t>(s.textures.size()));
                if (added) {
                    const std::filesystem::path relative = texture.path.lexically_relative(folder);
                    const bool inside = !relative.empty() && *relative.begin() != "..";
                    s.textures.push_back(
                        {texture.path, inside ? relative.generic_string() : texture.path.string(),
                         entry.line});
                    out.embedded.emplace_back();
                    out.texture_origin.push_back(entry.file);
                }
                return at->second;
            };
            drawn.texture = add_texture(file.materials[part.material].diffuse_texture);
            drawn.emissive_texture = add_texture(file.materials[part.material].emissive_texture);
            drawn.material = file.materials[part.material];
            out.models[m].parts.push_back(std::move(drawn));
        }
    }
    return out;
}

} // namespace

LoadReport load_scene_report(const std::filesystem::path& xml) {
    scene::LoadReport parsed = scene::load_scene_report(xml);
    if (!parsed.ok()) {
        return {std::nullopt, std::move(parsed.errors), {}};
    }
    scene::Scene& s = *parsed.scene;
    LoadReport report;
    scene::ModelLoad models = scene::load_models(s);
    report.errors.insert(report.errors.end(), models.errors.begin(), models.errors.end());
    for (std::size_t m = 0; m < models.models.size(); ++m) {
        for (const Error& warning : models.models[m].warnings) {
            report.warnings.push_back(
                Error{s.source.string(), s.models[m].line,
                      fmt::format("model '{}': {}", s.models[m].file, warning.describe())});
        }
    }
    Parts parts = split_models(s, models.models);
    // After the model files' textures joined the table: they count towards the limit too.
    const std::vector<Error> limits = check_renderer_limits(s);
    report.errors.insert(report.errors.end(), limits.begin(), limits.end());
    Decoded textures = decode_textures(s, parts.embedded);
    for (std::size_t i = 0; i < s.textures.size(); ++i) {
        if (const auto& error = textures.errors[i]) {
            const scene::FileEntry& t = s.textures[i];
            const std::string& origin = parts.texture_origin[i];
            report.errors.push_back(
                Error{s.source.string(), t.line,
                      origin.empty() ? fmt::format("texture '{}': {}", t.file, error->describe())
                                     : fmt::format("texture '{}' of model '{}': {}", t.file, origin,
                                                   error->describe())});
        }
    }
    std::vector<render::Image> sky = decode_sky(s, report.errors);
    std::stable_sort(report.errors.begin(), report.errors.end(),
                     [](const Error& a, const Error& b) { return a.line < b.line; });
    if (report.errors.empty()) {
        report.scene = LoadedScene{std::move(s), std::move(parts.meshes), std::move(parts.models),
                                   std::move(textures.images), std::move(sky)};
    }
    return report;
}

Result<LoadedScene> load_scene(const std::filesystem::path& xml) {
    std::vector<Error> warnings;
    return load_scene_with_warnings(xml, warnings);
}

Result<LoadedScene> load_scene_with_warnings(const std::filesystem::path& xml,
                                             std::vector<Error>& warnings) {
    LoadReport report = load_scene_report(xml);
    warnings = std::move(report.warnings);
    if (!report.ok()) {
        return report.errors.front();
    }
    return std::move(*report.scene);
}

} // namespace orrery::stage
