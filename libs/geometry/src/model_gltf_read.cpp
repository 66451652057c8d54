// glTF 2.0 import (docs/formats.md, "glTF"): tinygltf (Debian's libtinygltf-dev, its shared
// library) parses the JSON, the GLB container and the buffers; everything it hands over is checked
// here before a byte is read (tinygltf leaves accessor ranges to the caller), so a hostile file is
// an Error naming the JSON element, never an out-of-range read. tinygltf decodes no image (our
// image callback keeps the encoded bytes) and reads files only through our callbacks (regular
// files, bounded, no shell expansion of names); images go to the caller's texture loading, as
// paths (external files) or encoded bytes (data URIs, buffer views).
#include <orrery/geometry/model.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <orrery/geometry/input_text.hpp>

#include "gltf_reader.hpp"

namespace orrery::geometry {

namespace fs = std::filesystem;

namespace {

Result<ModelData> read_gltf_tinygltf(const fs::path& path);

constexpr int mode_triangles = 4;
constexpr int mode_strip = 5;
constexpr int mode_fan = 6;

using gltf::Bad;
using gltf::element;
using gltf::Reader;
using gltf::View;

// Reading files for tinygltf (the external .bin buffers): regular files only, bounded, and no
// shell-style expansion of names (tinygltf's default ExpandFilePath runs wordexp() on them).
bool read_whole(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                void* /*user*/) {
    std::string bytes;
    if (Status s = read_text_file(path, bytes, max_gltf_file_bytes); !s) {
        *err += s.error().describe();
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool file_exists(const std::string& path, void* /*user*/) {
    std::error_code ec;
    return fs::exists(path, ec);
}

std::string same_path(const std::string& path, void* /*user*/) {
    return path;
}

bool no_write(std::string* err, const std::string& /*path*/,
              const std::vector<unsigned char>& /*bytes*/, void* /*user*/) {
    *err += "the glTF reader writes no file";
    return false;
}

// Keeps an embedded image's encoded bytes in image->image (width -1: not decoded).
bool keep_encoded(tinygltf::Image* image, const int /*index*/, std::string* /*err*/,
                  std::string* /*warn*/, int /*req_width*/, int /*req_height*/,
                  const unsigned char* bytes, int size, void* /*user*/) {
    image->image.assign(bytes, bytes + size);
    image->width = -1;
    image->height = -1;
    return true;
}

} // namespace

namespace gltf {

View Reader::accessor(int index, const std::string& user, std::initializer_list<int> types,
                      std::initializer_list<int> component_types) const {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size()) {
        throw Bad{user + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                  std::to_string(m_.accessors.size()) + ")"};
    }
    const auto ai = static_cast<std::size_t>(index);
    const tinygltf::Accessor& a = m_.accessors[ai];
    const std::string where = element("accessors", ai);
    if (std::find(types.begin(), types.end(), a.type) == types.end()) {
        throw Bad{where + " (" + user + "): type " + std::to_string(a.type) +
                  " is not one this attribute may have"};
    }
    if (std::find(component_types.begin(), component_types.end(), a.componentType) ==
        component_types.end()) {
        throw Bad{where + " (" + user + "): componentType " + std::to_string(a.componentType) +
                  " is not one this attribute may have"};
    }
    if (a.sparse.isSparse) {
        throw Bad{where + ": sparse accessors are not read"};
    }
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size()) {
        throw Bad{
            where + ": bufferView " + std::to_string(a.bufferView) +
            (a.bufferView < 0 ? " (none: an all-zero accessor) is not read" : " does not exist")};
    }
    const auto vi = static_cast<std::size_t>(a.bufferView);
    const tinygltf::BufferView& v = m_.bufferViews[vi];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m_.buffers.size()) {
        throw Bad{element("bufferViews", vi) + ": buffer " + std::to_string(v.buffer) +
                  " does not exist"};
    }
    const std::vector<unsigned char>& buffer = m_.buffers[static_cast<std::size_t>(v.buffer)].data;
    // Sizes as 64-bit sums of values each below 2^63: no overflow.
    if (v.byteOffset > buffer.size() || v.byteLength > buffer.size() - v.byteOffset) {
        throw Bad{element("bufferViews", vi) + ": bytes " + std::to_string(v.byteOffset) + " to " +
                  std::to_string(std::uint64_t{v.byteOffset} + v.byteLength) + " lie outside " +
                  element("buffers", static_cast<std::size_t>(v.buffer)) + " of " +
                  std::to_string(buffer.size()) + " bytes (a truncated buffer?)"};
    }
    View out;
    out.component_type = a.componentType;
    out.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    out.normalized = a.normalized;
    out.count = a.count;
    const std::size_t element_bytes =
        component_size(a.componentType) * static_cast<std::size_t>(out.components);
    out.stride = v.byteStride != 0 ? v.byteStride : element_bytes;
    if (out.stride < element_bytes) {
        throw Bad{element("bufferViews", vi) + ": byteStride " + std::to_string(v.byteStride) +
                  " is smaller than " + where + "'s elements of " + std::to_string(element_bytes) +
                  " bytes"};
    }
    if (a.count > (std::uint64_t{1} << 32)) {
        throw Bad{where + ": count " + std::to_string(a.count) + " is more than Orrery reads"};
    }
    const std::uint64_t needed =
        a.count == 0 ? 0 : a.byteOffset + (a.count - 1) * std::uint64_t{out.stride} + element_bytes;
    if (a.byteOffset > v.byteLength || needed > v.byteLength) {
        throw Bad{where + ": " + std::to_string(a.count) + " elements from byte " +
                  std::to_string(a.byteOffset) + " need " + std::to_string(needed) + " bytes, " +
                  element("bufferViews", vi) + " has " + std::to_string(v.byteLength) +
                  " (accessor out of range)"};
    }
    out.data = buffer.data() + v.byteOffset + a.byteOffset;
    return out;
}

void Reader::primitive(const tinygltf::Primitive& p, const std::string& where,
                       const glm::mat4& world) {
    const int mode = p.mode < 0 ? mode_triangles : p.mode;
    if (mode != mode_triangles && mode != mode_strip && mode != mode_fan) {
        static constexpr const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
        warn(where + ": mode " + std::to_string(mode) +
             (mode >= 0 && mode < 4 ? std::string(" (") + names[mode] + ")" : std::string()) +
             " is not drawn: Orrery draws triangles (modes 4, 5 and 6)");
        ++skipped_primitives_;
        return;
    }
    const auto attribute = [&](const char* name) {
        const auto it = p.attributes.find(name);
        return it == p.attributes.end() ? -1 : it->second;
    };
    const int position_index = attribute("POSITION");
    if (position_index < 0) {
        throw Bad{where + ": no POSITION attribute"};
    }
    using C = std::initializer_list<int>;
    // KHR_mesh_quantization (gltfpack's default output) adds integer types to each attribute.
    const C quantized{TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
    const View positions =
        accessor(position_index, where + ".attributes.POSITION", {TINYGLTF_TYPE_VEC3}, quantized);
    const std::size_t n = positions.count;
    std::optional<View> normals;
    if (const int k = attribute("NORMAL"); k >= 0) {
        normals = accessor(k, where + ".attributes.NORMAL", {TINYGLTF_TYPE_VEC3}, quantized);
    }
    std::optional<View> uvs;
    if (const int k = attribute("TEXCOORD_0"); k >= 0) {
        uvs = accessor(k, where + ".attributes.TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, quantized);
    }
    for (const auto& [name, view] :
         {std::pair{"NORMAL", &normals}, std::pair{"TEXCOORD_0", &uvs}}) {
        if (*view && (*view)->count != n) {
            throw Bad{where + ".attributes." + name + ": " + std::to_string((*view)->count) +
                      " elements, POSITION has " + std::to_string(n)};
        }
    }
    // The corner list, as triangles.
    std::vector<std::uint32_t> corners;
    if (p.indices >= 0) {
        const View idx =
            accessor(p.indices, where + ".indices", {TINYGLTF_TYPE_SCALAR},
                     {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
        corners.resize(idx.count);
        for (std::size_t i = 0; i < idx.count; ++i) {
            const std::uint32_t v = idx.index(i);
            if (v >= n) {
                throw Bad{element("accessors", static_cast<std::size_t>(p.indices)) + " (" + where +
                          ".indices): index " + std::to_string(v) + " at position " +
                          std::to_string(i) + " is out of range: the primitive has " +
                          std::to_string(n) + " vertices"};
            }
            corners[i] = v;
        }
    } else {
        corners.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            corners[i] = static_cast<std::uint32_t>(i);
        }
    }
    if (mode == mode_strip || mode == mode_fan) {
        std::vector<std::uint32_t> list;
        for (std::size_t i = 0; i + 2 < corners.size(); ++i) {
            if (mode == mode_fan) {
                list.insert(list.end(), {corners[0], corners[i + 1], corners[i + 2]});
            } else if (i % 2 == 0) {
                list.insert(list.end(), {corners[i], corners[i + 1], corners[i + 2]});
            } else {
                list.insert(list.end(), {corners[i + 1], corners[i], corners[i + 2]});
            }
        }
        corners = std::move(list);
    } else if (corners.size() % 3 != 0) {
        throw Bad{where + ": " + std::to_string(corners.size()) +
                  " corners, not a multiple of 3 (mode TRIANGLES)"};
    }
    const std::uint32_t mat = material(p.material);
    Bucket& bucket = buckets_[mat];
    MeshData& out = bucket.mesh;
    if (out.positions.size() + (normals ? n : corners.size()) >
        std::numeric_limits<std::uint32_t>::max()) {
        throw Bad{where + ": more vertices than 32-bit indices address"};
    }
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    const bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
    const bool identity = world == glm::mat4(1.0f);
    const auto uv_at = [&](std::size_t i) {
        glm::vec2 uv = uvs ? uvs->vec<2>(i) : glm::vec2(0.0f);
        if (const auto t = uv_transform_.find(static_cast<int>(mat)); t != uv_transform_.end()) {
            uv = uv * glm::vec2(t->second.x, t->second.y) + glm::vec2(t->second.z, t->second.w);
        }
        return glm::vec2(uv.x, 1.0f - uv.y); // glTF's origin is the image's top-left
    };
    const auto position_at = [&](std::size_t i) {
        const glm::vec3 v = positions.vec<3>(i);
        return identity ? v : glm::vec3(world * glm::vec4(v, 1.0f));
    };
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    if (normals) {
        out.positions.resize(base + n);
        out.normals.resize(base + n);
        out.uvs.resize(base + n);
        for (std::size_t i = 0; i < n; ++i) {
            out.positions[base + i] = position_at(i);
            const glm::vec3 nv = identity ? normals->vec<3>(i) : normal_matrix * normals->vec<3>(i);
            const float len = glm::length(nv);
            out.normals[base + i] =
                len > 0.0f && std::isfinite(len) ? nv / len : glm::vec3(0, 1, 0);
            out.uvs[base + i] = uv_at(i);
        }
        const std::size_t first = out.indices.size();
        out.indices.resize(first + corners.size());
        std::uint32_t* to = out.indices.data() + first;
        const std::size_t second = mirrored ? 2 : 1;
        const std::size_t third = mirrored ? 1 : 2;
        for (std::size_t t = 0; t < corners.size(); t += 3) {
            to[t] = base + corners[t];
            to[t + 1] = base + corners[t + second];
            to[t + 2] = base + corners[t + third];
        }
    } else {
        // No normals: flat shading, as the specification asks (each triangle its own corners).
        for (std::size_t t = 0; t < corners.size(); t += 3) {
            const std::uint32_t c[3] = {corners[t], corners[t + (mirrored ? 2 : 1)],
                                        corners[t + (mirrored ? 1 : 2)]};
            const glm::vec3 a = position_at(c[0]);
            const glm::vec3 b = position_at(c[1]);
            const glm::vec3 d = position_at(c[2]);
            glm::vec3 face = glm::cross(b - a, d - a);
            const float len = glm::length(face);
            face = len > 0.0f && std::isfinite(len) ? face / len : glm::vec3(0, 1, 0);
            for (int k = 0; k < 3; ++k) {
                out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
                out.positions.push_back(k == 0 ? a : k == 1 ? b : d);
                out.normals.push_back(face);
                out.uvs.push_back(uv_at(c[k]));
            }
        }
    }
    // Positions and texture coordinates must be finite (as the .3d and OBJ readers require):
    // checked after the world transform, which can overflow too.
    for (std::size_t i = base; i < out.positions.size(); ++i) {
        const glm::vec3& v = out.positions[i];
        const glm::vec2& t = out.uvs[i];
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) ||
            !std::isfinite(t.x) || !std::isfinite(t.y)) {
            throw Bad{where + ": vertex " + std::to_string(i - base) +
                      " has a non-finite position or texture coordinate"};
        }
    }
    if (p.material >= 0 && m_.materials[static_cast<std::size_t>(p.material)].doubleSided) {
        // Orrery culls back faces: a double-sided surface gets its back as triangles of its own.
        const std::size_t first_new = base;
        const std::size_t end = out.positions.size();
        const auto flipped = static_cast<std::uint32_t>(end - first_new);
        for (std::size_t i = first_new; i < end; ++i) {
            out.positions.push_back(out.positions[i]);
            out.normals.push_back(-out.normals[i]);
            out.uvs.push_back(out.uvs[i]);
        }
        const std::size_t index_end = out.indices.size();
        std::size_t t = index_end;
        while (t > 0 && out.indices[t - 1] >= base) {
            --t; // this primitive's indices are the last ones added
        }
        t -= (index_end - t) % 3;
        for (std::size_t k = t; k < index_end; k += 3) {
            out.indices.push_back(out.indices[k] + flipped);
            out.indices.push_back(out.indices[k + 2] + flipped);
            out.indices.push_back(out.indices[k + 1] + flipped);
        }
    }
}

void Reader::node(int index, const glm::mat4& parent, int depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.nodes.size()) {
        throw Bad{"node " + std::to_string(index) + " does not exist (the file has " +
                  std::to_string(m_.nodes.size()) + ")"};
    }
    const auto ni = static_cast<std::size_t>(index);
    const std::string where = element("nodes", ni);
    if (visiting_[ni] != 0) {
        throw Bad{where + ": the node hierarchy has a cycle"};
    }
    if (depth > 1000) {
        throw Bad{where + ": the node hierarchy is deeper than 1000 levels"};
    }
    visiting_[ni] = 1;
    const tinygltf::Node& n = m_.nodes[ni];
    glm::mat4 local(1.0f);
    if (n.matrix.size() == 16) {
        for (int k = 0; k < 16; ++k) {
            glm::value_ptr(local)[k] = static_cast<float>(n.matrix[static_cast<std::size_t>(k)]);
        }
    } else {
        glm::vec3 t(0.0f);
        glm::vec3 s(1.0f);
        glm::quat r(1.0f, 0.0f, 0.0f, 0.0f);
        if (n.translation.size() == 3) {
            t = {n.translation[0], n.translation[1], n.translation[2]};
        }
        if (n.scale.size() == 3) {
            s = {n.scale[0], n.scale[1], n.scale[2]};
        }
        if (n.rotation.size() == 4) { // glTF: x, y, z, w
            r = glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                          static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
        }
        local = glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(glm::normalize(r)) *
                glm::scale(glm::mat4(1.0f), s);
    }
    const glm::mat4 world = parent * local;
    if (n.mesh >= 0) {
        if (static_cast<std::size_t>(n.mesh) >= m_.meshes.size()) {
            throw Bad{where + ": mesh " + std::to_string(n.mesh) + " does not exist"};
        }
        const auto mi = static_cast<std::size_t>(n.mesh);
        const tinygltf::Mesh& mesh = m_.meshes[mi];
        for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
            primitive(mesh.primitives[k], element("meshes", mi) + "." + element("primitives", k),
                      world);
        }
    }
    for (const int child : n.children) {
        node(child, world, depth + 1);
    }
    visiting_[ni] = 0;
}

ModelData Reader::read() {
    visiting_.assign(m_.nodes.size(), 0);
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
        const std::size_t s =
            m_.defaultScene >= 0 && static_cast<std::size_t>(m_.defaultScene) < m_.scenes.size()
                ? static_cast<std::size_t>(m_.defaultScene)
                : 0;
        roots = m_.scenes[s].nodes;
    } else {
        std::vector<char> child(m_.nodes.size(), 0);
        for (const tinygltf::Node& n : m_.nodes) {
            for (const int c : n.children) {
                if (c >= 0 && static_cast<std::size_t>(c) < child.size()) {
                    child[static_cast<std::size_t>(c)] = 1;
                }
            }
        }
        for (std::size_t i = 0; i < child.size(); ++i) {
            if (child[i] == 0) {
                roots.push_back(static_cast<int>(i));
            }
        }
    }
    for (const int root : roots) {
        node(root, glm::mat4(1.0f), 0);
    }
    if (!m_.cameras.empty()) {
        warn(std::to_string(m_.cameras.size()) +
             " camera(s) not read: the scene's <camera> is used");
    }
    for (const std::string& e : m_.extensionsUsed) {
        if (e == "KHR_lights_punctual") {
            warn("KHR_lights_punctual lights not read: the scene's <lights> are used");
        } else if (e != "KHR_mesh_quantization" && e != "KHR_texture_transform" &&
                   e != "KHR_materials_emissive_strength") {
            // Blender writes KHR_materials_specular, _ior, _transmission, ... for its
            // Principled BSDF: the core material is drawn without them.
            warn("extensionsUsed: " + geometry::quoted(e, 80) + " is not read (ignored)");
        }
    }
    if (!m_.animations.empty() || !m_.skins.empty()) {
        warn("animations and skins are not read: the model is drawn in its rest pose");
    }
    ModelData out;
    // Opaque and masked materials first, blended ones last (drawn after the opaque ones).
    std::vector<std::uint32_t> order;
    for (std::uint32_t k = 0; k < buckets_.size(); ++k) {
        if (!buckets_[k].mesh.indices.empty()) {
            order.push_back(k);
        }
    }
    std::stable_partition(order.begin(), order.end(), [&](std::uint32_t k) {
        return materials_[k].alpha_mode != AlphaMode::Blend;
    });
    for (const std::uint32_t k : order) {
        MeshData& from = buckets_[k].mesh;
        const auto base = static_cast<std::uint32_t>(out.mesh.positions.size());
        const auto first = static_cast<std::uint32_t>(out.mesh.indices.size());
        if (out.mesh.positions.empty()) {
            out.mesh = std::move(from); // the common case, one material: no copy
        } else {
            out.mesh.positions.insert(out.mesh.positions.end(), from.positions.begin(),
                                      from.positions.end());
            out.mesh.normals.insert(out.mesh.normals.end(), from.normals.begin(),
                                    from.normals.end());
            out.mesh.uvs.insert(out.mesh.uvs.end(), from.uvs.begin(), from.uvs.end());
            for (const std::uint32_t i : from.indices) {
                out.mesh.indices.push_back(base + i);
            }
        }
        out.parts.push_back({first, static_cast<std::uint32_t>(out.mesh.indices.size()) - first,
                             static_cast<std::uint32_t>(out.materials.size())});
        out.materials.push_back(std::move(materials_[k]));
    }
    if (out.mesh.indices.empty()) {
        throw Bad{skipped_primitives_ > 0
                      ? "no triangles: every primitive is points or lines"
                      : "no triangles: the scene has no mesh (or only empty ones)"};
    }
    out.warnings = std::move(warnings_);
    return out;
}

} // namespace gltf

Result<ModelData> read_gltf(const fs::path& path) {
    ModelData out;
    if (Status s = read_gltf_into(path, out); !s) {
        return s.error();
    }
    return out;
}

Status read_gltf_into(const fs::path& path, ModelData& out, GltfReader reader) {
    if (reader != GltfReader::Tinygltf && gltf::read_glb_direct(path, out)) {
        return Ok{};
    }
    if (reader == GltfReader::Direct) {
        return Error{path.string(), 0,
                     "not in the direct .glb reader's subset (docs/formats.md, \"Fast .glb "
                     "loading\")"};
    }
    Result<ModelData> read = read_gltf_tinygltf(path);
    if (!read) {
        return read.error();
    }
    out = std::move(read).value();
    return Ok{};
}

namespace {

Result<ModelData> read_gltf_tinygltf(const fs::path& path) {
    const std::string file = path.string();
    std::string bytes;
    if (Status s = read_text_file(path, bytes, max_gltf_file_bytes); !s) {
        return s.error();
    }
    const bool glb_magic = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".glb" && !glb_magic) {
        return Error{file, 0,
                     "not a GLB file: it starts with " + geometry::quoted(bytes.substr(0, 4)) +
                         ", not the magic 'glTF'"};
    }
    if (glb_magic && bytes.size() >= 12) {
        // tinygltf says only "Invalid glTF binary." for a file cut short: say by how much.
        std::uint32_t total = 0;
        std::memcpy(&total, bytes.data() + 8, 4);
        if (total > bytes.size()) {
            return Error{file, 0,
                         "truncated GLB: its header says " + std::to_string(total) +
                             " bytes, the file has " + std::to_string(bytes.size())};
        }
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_encoded, nullptr);
    loader.SetFsCallbacks({file_exists, same_path, read_whole, no_write, nullptr});
    tinygltf::Model model;
    std::string err;
    std::string warn;
    const std::string folder = path.parent_path().string();
    const bool loaded =
        glb_magic
            ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size()), folder)
            : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                         static_cast<unsigned int>(bytes.size()), folder);
    if (!loaded) {
        while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) {
            err.pop_back();
        }
        std::replace(err.begin(), err.end(), '\n', ';');
        // tinygltf quotes a data URI it cannot decode whole: keep its first characters.
        for (std::size_t at = err.find(";base64,"); at != std::string::npos;
             at = err.find(";base64,", at + 1)) {
            const std::size_t start = at + 8;
            std::size_t end = start;
            while (end < err.size() && (std::isalnum(static_cast<unsigned char>(err[end])) != 0 ||
                                        err[end] == '+' || err[end] == '/' || err[end] == '=')) {
                ++end;
            }
            if (end - start > 16) {
                err.replace(start + 12, end - start - 12, "...");
            }
        }
        return Error{file, 0, "not a valid glTF file: " + printable(err, 400)};
    }
    for (const std::string& required : model.extensionsRequired) {
        if (required != "KHR_mesh_quantization" && required != "KHR_texture_transform" &&
            required != "KHR_materials_emissive_strength") {
            return Error{file, 0,
                         "extensionsRequired: " + geometry::quoted(required, 80) +
                             " is not supported (Orrery reads KHR_mesh_quantization and "
                             "KHR_texture_transform)"};
        }
    }
    try {
        return Reader(model, path).read();
    } catch (const Bad& bad) {
        return Error{file, 0, bad.message};
    }
}

} // namespace

} // namespace orrery::geometry
