// glTF materials and images for the reader (model_gltf_read.cpp): the metallic-roughness to
// Blinn-Phong rule of docs/formats.md ("glTF"), the base colour and emissive textures as paths or
// as bytes.
#include "gltf_reader.hpp"

#include <algorithm>
#include <cctype>

#include <glm/common.hpp>

#include <orrery/geometry/input_text.hpp>

namespace orrery::geometry::gltf {

namespace fs = std::filesystem;

TextureRef Reader::texture(const tinygltf::TextureInfo& info, const std::string& where) {
    TextureRef out;
    if (info.index < 0) {
        return out;
    }
    if (static_cast<std::size_t>(info.index) >= m_.textures.size()) {
        throw Bad{where + ": texture " + std::to_string(info.index) + " does not exist"};
    }
    const tinygltf::Texture& t = m_.textures[static_cast<std::size_t>(info.index)];
    if (t.source < 0 || static_cast<std::size_t>(t.source) >= m_.images.size()) {
        throw Bad{element("textures", static_cast<std::size_t>(info.index)) + ": source " +
                  std::to_string(t.source) + " is not an image of the file"};
    }
    const auto ii = static_cast<std::size_t>(t.source);
    const tinygltf::Image& image = m_.images[ii];
    if (info.texCoord != 0) {
        warn(where + ": uses TEXCOORD_" + std::to_string(info.texCoord) +
             "; Orrery draws every texture with TEXCOORD_0");
    }
    const bool external = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
    if (!external && !image.image.empty()) {
        out.embedded.assign(
            reinterpret_cast<const std::byte*>(image.image.data()),
            reinterpret_cast<const std::byte*>(image.image.data() + image.image.size()));
        out.label = path_.filename().string() + ": " + element("images", ii);
        return out;
    }
    if (!external) {
        throw Bad{element("images", ii) + ": no image data (an empty data URI or buffer view)"};
    }
    // An external image is left to the caller's texture loading (one decode, shared with the
    // scene's other uses of the file); tinygltf keeps its uri as written: percent-decode the
    // escapes exporters write (a space as %20).
    std::string name;
    for (std::size_t k = 0; k < image.uri.size(); ++k) {
        const char c = image.uri[k];
        if (c == '%' && k + 2 < image.uri.size() &&
            std::isxdigit(static_cast<unsigned char>(image.uri[k + 1])) &&
            std::isxdigit(static_cast<unsigned char>(image.uri[k + 2]))) {
            name += static_cast<char>(std::stoi(image.uri.substr(k + 1, 2), nullptr, 16));
            k += 2;
        } else {
            name += c == '\\' ? '/' : c;
        }
    }
    const fs::path resolved = (folder_ / name).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) {
        throw Bad{element("images", ii) + ": image " + geometry::quoted(image.uri) +
                  " not found (looked for " + geometry::quoted(resolved.string(), 400) + ")"};
    }
    out.path = resolved;
    return out;
}

std::uint32_t Reader::material(int index) {
    if (const auto found = material_of_.find(index); found != material_of_.end()) {
        return found->second;
    }
    Material out; // no material: the course's defaults (the XML's <color> is used)
    if (index >= 0) {
        if (static_cast<std::size_t>(index) >= m_.materials.size()) {
            throw Bad{"a primitive uses material " + std::to_string(index) + " of " +
                      std::to_string(m_.materials.size())};
        }
        const auto mi = static_cast<std::size_t>(index);
        const tinygltf::Material& g = m_.materials[mi];
        const std::string where = element("materials", mi);
        const auto& pbr = g.pbrMetallicRoughness;
        glm::vec4 base(1.0f);
        for (std::size_t k = 0; k < 4 && k < pbr.baseColorFactor.size(); ++k) {
            base[static_cast<int>(k)] = static_cast<float>(pbr.baseColorFactor[k]);
        }
        const float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
        const float roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.0f, 1.0f);
        const glm::vec3 rgb(base);
        // The metallic-roughness to Blinn-Phong rule (docs/formats.md, "glTF").
        out.diffuse = rgb * (1.0f - metallic);
        out.ambient = rgb * 0.25f;
        out.specular = glm::mix(glm::vec3(0.04f), rgb, metallic) * (1.0f - roughness);
        const float r4 = roughness * roughness * roughness * roughness;
        out.shininess = std::min(1000.0f, 2.0f / std::max(r4, 1e-6f) - 2.0f);
        for (std::size_t k = 0; k < 3 && k < g.emissiveFactor.size(); ++k) {
            out.emissive[static_cast<int>(k)] = static_cast<float>(g.emissiveFactor[k]);
        }
        if (const auto e = g.extensions.find("KHR_materials_emissive_strength");
            e != g.extensions.end() && e->second.Has("emissiveStrength")) {
            out.emissive *=
                static_cast<float>(e->second.Get("emissiveStrength").GetNumberAsDouble());
        }
        out.opacity = std::clamp(base.a, 0.0f, 1.0f);
        out.alpha_mode = g.alphaMode == "MASK"    ? AlphaMode::Mask
                         : g.alphaMode == "BLEND" ? AlphaMode::Blend
                                                  : AlphaMode::Opaque;
        out.alpha_cutoff = static_cast<float>(g.alphaCutoff);
        out.diffuse_texture =
            texture(pbr.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture");
        // emissive = emissiveFactor (x strength) x emissiveTexture, as the specification says.
        out.emissive_texture = texture(g.emissiveTexture, where + ".emissiveTexture");
        if (g.emissiveTexture.index >= 0 &&
            g.emissiveTexture.extensions.count("KHR_texture_transform") != 0) {
            warn(where + ".emissiveTexture: KHR_texture_transform is not applied (Orrery applies "
                         "the base colour texture's transform to the texture coordinates)");
        }
        out.name = g.name;
        out.defined = true;
        out.linear = true;
        if (const auto t = pbr.baseColorTexture.extensions.find("KHR_texture_transform");
            t != pbr.baseColorTexture.extensions.end()) {
            glm::vec4 st(1.0f, 1.0f, 0.0f, 0.0f);
            const tinygltf::Value& v = t->second;
            if (v.Has("scale") && v.Get("scale").ArrayLen() == 2) {
                st.x = static_cast<float>(v.Get("scale").Get(0).GetNumberAsDouble());
                st.y = static_cast<float>(v.Get("scale").Get(1).GetNumberAsDouble());
            }
            if (v.Has("offset") && v.Get("offset").ArrayLen() == 2) {
                st.z = static_cast<float>(v.Get("offset").Get(0).GetNumberAsDouble());
                st.w = static_cast<float>(v.Get("offset").Get(1).GetNumberAsDouble());
            }
            if (v.Has("rotation") && v.Get("rotation").GetNumberAsDouble() != 0.0) {
                warn(where + ": KHR_texture_transform rotation is not applied");
            }
            uv_transform_[static_cast<int>(materials_.size())] = st;
        }
    }
    const auto id = static_cast<std::uint32_t>(materials_.size());
    materials_.push_back(std::move(out));
    buckets_.push_back({{}, id});
    material_of_.emplace(index, id);
    return id;
}

} // namespace orrery::geometry::gltf
