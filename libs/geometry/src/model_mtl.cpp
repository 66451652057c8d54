// MTL material libraries and read_obj, which puts an OBJ together with them. docs/formats.md
// lists the statements read, those ignored, and what is an error or a warning.
#include <orrery/geometry/model.hpp>

#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/model_file.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <system_error>

#include "obj.hpp"
#include "text.hpp"

namespace orrery::geometry {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool one_of(std::string_view word, std::initializer_list<std::string_view> list) {
    return std::find(list.begin(), list.end(), word) != list.end();
}

// Statements of the MTL format (and its common PBR extension) that Orrery reads past: illumination
// model, refraction, transmission, and the texture maps it has no use for.
bool ignored_statement(std::string_view tag) {
    return one_of(tag,
                  {"illum", "ni",       "tf",       "sharpness", "map_ka", "map_ks",   "map_ns",
                   "map_d", "map_tr",   "map_bump", "bump",      "disp",   "decal",    "refl",
                   "norm",  "map_refl", "pr",       "pm",        "ps",     "pc",       "pcr",
                   "aniso", "anisor",   "map_pr",   "map_pm",    "map_ps", "map_norm", "map_disp"});
}

std::optional<std::string> parse_number(std::string_view token, float& out, float lo, float hi,
                                        const char* range) {
    if (auto err = text::parse_float(token, out)) {
        return err;
    }
    if (out < lo || out > hi) {
        return "value " + text::quote(token) + " is outside " + range;
    }
    return std::nullopt;
}

bool is_windows_absolute(std::string_view name) {
    return name.size() >= 3 && std::isalpha(static_cast<unsigned char>(name[0])) &&
           name[1] == ':' && name[2] == '/';
}

// A texture statement's options and file name: `map_Kd [-option args...] file name.png`.
std::optional<std::string> parse_texture(std::string_view rest, const fs::path& folder,
                                         TextureRef& out, std::string& name_out) {
    for (;;) {
        std::string_view look = rest;
        const std::string_view option = text::next_word(look);
        if (option.size() < 2 || option.front() != '-') {
            break;
        }
        rest = look;
        const std::string o = lower(option);
        if (one_of(o, {"-blendu", "-blendv", "-cc", "-clamp"})) {
            const std::string value = lower(text::next_word(rest));
            if (value != "on" && value != "off") {
                return "texture option '" + o + "' takes 'on' or 'off', got " + text::quote(value);
            }
        } else if (one_of(o, {"-bm", "-boost", "-texres", "-mm", "-imfchan", "-type"})) {
            const int count = o == "-mm" ? 2 : 1;
            for (int k = 0; k < count; ++k) {
                const std::string_view value = text::next_word(rest);
                float ignored = 0.0f;
                if (value.empty()) {
                    return "texture option '" + o + "' needs " + std::to_string(count) +
                           (count == 1 ? " value" : " values");
                }
                if (o != "-imfchan" && o != "-type") {
                    if (auto err = text::parse_float(value, ignored)) {
                        return "texture option '" + o + "': " + *err;
                    }
                }
            }
        } else if (one_of(o, {"-o", "-s", "-t"})) {
            // 1 to 3 numbers (u [v [w]]): as many of the following words as read as numbers.
            float value[3] = {o == "-s" ? 1.0f : 0.0f, o == "-s" ? 1.0f : 0.0f, 0.0f};
            int count = 0;
            while (count < 3) {
                std::string_view peek = rest;
                const std::string_view word = text::next_word(peek);
                float f = 0.0f;
                if (word.empty() || text::parse_float(word, f)) {
                    break;
                }
                value[count++] = f;
                rest = peek;
            }
            if (count == 0) {
                return "texture option '" + o + "' needs 1 to 3 numbers";
            }
            if (o == "-o") {
                out.offset = {value[0], value[1]};
            } else if (o == "-s") {
                out.scale = {value[0], value[1]};
            }
        } else {
            return "unknown texture option " + text::quote(option);
        }
    }
    std::string name(text::trim(rest));
    if (name.empty()) {
        return std::string("texture statement needs a file name");
    }
    std::replace(name.begin(), name.end(), '\\', '/');
    name_out = name;
    const fs::path written(name);
    out.path = written.is_absolute() || is_windows_absolute(name)
                   ? written
                   : (folder / written).lexically_normal();
    return std::nullopt;
}

} // namespace

Result<MaterialLibrary> parse_mtl(std::string_view content, const std::string& file,
                                  const fs::path& folder) {
    text::Lines lines(content);
    MaterialLibrary library;
    Material* current = nullptr;
    bool has_d = false;
    auto fail = [&](std::string message) { return Error{file, lines.line(), std::move(message)}; };
    auto warn = [&](std::string message) {
        detail::add_warning(library.warnings, Error{file, lines.line(), std::move(message)});
    };
    // The current material's map_Kd and map_Ke lines (0: none yet).
    int kd_line = 0;
    int ke_line = 0;
    // At the end of a material: the renderer has one texture-coordinate transform per part,
    // map_Kd's (the part's coordinates carry it), so a map_Ke with other -s / -o is drawn with
    // map_Kd's. Said at the later of the two statements, in file order among the warnings.
    auto end_material = [&] {
        if (current != nullptr && ke_line > 0) {
            const TextureRef& kd = current->diffuse_texture;
            const TextureRef& ke = current->emissive_texture;
            if (ke.scale != kd.scale || ke.offset != kd.offset) {
                const int line = std::max(kd_line, ke_line);
                const std::size_t before = library.warnings.size();
                detail::add_warning(library.warnings,
                                    Error{file, line,
                                          "map_Ke's -s / -o differ from map_Kd's and are not "
                                          "applied: both textures use map_Kd's texture "
                                          "coordinates"});
                if (library.warnings.size() > before && library.warnings.back().line == line) {
                    const auto at =
                        std::upper_bound(library.warnings.begin(), library.warnings.end() - 1, line,
                                         [](int l, const Error& e) { return l < e.line; });
                    std::rotate(at, library.warnings.end() - 1, library.warnings.end());
                }
            }
        }
        kd_line = 0;
        ke_line = 0;
    };
    while (const auto raw = lines.next()) {
        std::string_view rest = *raw;
        if (const auto hash = rest.find('#'); hash != std::string_view::npos) {
            rest = rest.substr(0, hash);
        }
        const std::string_view word = text::next_word(rest);
        if (word.empty()) {
            continue;
        }
        const std::string tag = lower(word); // exporters disagree on case (map_Kd, map_kd)
        if (tag == "newmtl") {
            const std::string_view name = text::trim(rest);
            if (name.empty()) {
                return fail("'newmtl' needs a material name");
            }
            end_material();
            Material m;
            m.name = std::string(name);
            m.defined = true;
            library.materials.push_back(std::move(m));
            current = &library.materials.back();
            has_d = false;
            continue;
        }
        const bool known =
            one_of(tag, {"ka", "kd", "ks", "ke", "ns", "d", "tr", "map_kd", "map_ke"}) ||
            ignored_statement(tag);
        if (!known) {
            warn("unknown MTL statement " + text::quote(word) + " ignored");
            continue;
        }
        if (current == nullptr) {
            warn(text::quote(word) + " before any 'newmtl' ignored");
            continue;
        }
        if (ignored_statement(tag)) {
            continue;
        }
        if (tag == "ka" || tag == "kd" || tag == "ks" || tag == "ke") {
            std::string_view args = rest;
            const std::string first = lower(text::next_word(args));
            if (first == "spectral" || first == "xyz") {
                warn(text::quote(word) + " " + first + " colours are not supported; ignored");
                continue;
            }
            float c[3] = {0, 0, 0};
            int count = 0;
            for (std::string_view token = text::next_word(rest); !token.empty();
                 token = text::next_word(rest)) {
                if (count == 3) {
                    return fail(text::quote(word) + " takes 1 or 3 numbers, got more");
                }
                if (auto err = parse_number(token, c[count], 0.0f, 3.0e38f, "[0, inf)")) {
                    return fail(text::quote(word) + ": " + *err);
                }
                ++count;
            }
            if (count != 1 && count != 3) {
                return fail(text::quote(word) + " takes 1 or 3 numbers, got " +
                            std::to_string(count));
            }
            const glm::vec3 colour = count == 1 ? glm::vec3(c[0]) : glm::vec3(c[0], c[1], c[2]);
            (tag == "ka"   ? current->ambient
             : tag == "kd" ? current->diffuse
             : tag == "ks" ? current->specular
                           : current->emissive) = colour;
            continue;
        }
        if (tag == "ns" || tag == "d" || tag == "tr") {
            std::string_view token = text::next_word(rest);
            if (tag == "d" && lower(token) == "-halo") {
                token = text::next_word(rest); // the halo variant: read as plain d
            }
            float value = 0.0f;
            const bool shininess = tag == "ns";
            if (auto err = parse_number(token, value, 0.0f, shininess ? 3.0e38f : 1.0f,
                                        shininess ? "[0, inf)" : "[0, 1]")) {
                return fail(text::quote(word) + ": " + *err);
            }
            if (!text::trim(rest).empty()) {
                return fail(text::quote(word) + " takes 1 number, got more");
            }
            if (shininess) {
                current->shininess = value;
            } else if (tag == "d") {
                current->opacity = value;
                has_d = true;
            } else if (!has_d) {
                current->opacity = 1.0f - value; // Tr is transparency; d wins when both are given
            }
            continue;
        }
        // map_Kd or map_Ke.
        TextureRef texture;
        std::string name;
        if (auto err = parse_texture(rest, folder, texture, name)) {
            return fail(text::quote(word) + ": " + *err);
        }
        std::error_code ec;
        if (!fs::exists(texture.path, ec)) {
            // Files exported on another machine name its absolute paths (C:/Users/...): use the
            // image of that name next to the .mtl when there is one, and say so.
            const fs::path beside = folder / fs::path(name).filename();
            if (fs::exists(beside, ec) && !fs::is_directory(beside, ec)) {
                warn("texture '" + name + "' not found; using '" + beside.filename().string() +
                     "' from the library's folder");
                texture.path = beside.lexically_normal();
            }
        }
        (tag == "map_kd" ? current->diffuse_texture : current->emissive_texture) = texture;
        (tag == "map_kd" ? kd_line : ke_line) = lines.line();
    }
    end_material();
    for (Material& m : library.materials) {
        m.alpha_mode = m.opacity < 1.0f ? AlphaMode::Blend : AlphaMode::Opaque;
    }
    return library;
}

Result<ModelData> read_obj(const fs::path& path) {
    std::string content;
    if (Status s = read_text_file(path, content, max_model_file_bytes); !s) {
        return s.error();
    }
    const std::string file = path.string();
    auto parsed = detail::parse_obj_text(content, file);
    if (!parsed) {
        return parsed.error();
    }
    ModelData& model = parsed->model;
    const fs::path folder = path.parent_path();
    std::map<std::string, Material> defined;
    std::vector<fs::path> loaded;
    std::error_code ec;
    for (const detail::ObjStatement& statement : parsed->mtllibs) {
        // `mtllib a.mtl b.mtl` names two libraries, but Blender writes `mtllib my model.mtl` for
        // a file with a space: the whole text when it names a file, else its words.
        std::string whole = statement.text;
        std::replace(whole.begin(), whole.end(), '\\', '/');
        std::vector<std::string> names;
        if (fs::is_regular_file(folder / whole, ec)) {
            names.push_back(whole);
        } else {
            std::string_view rest = whole;
            for (std::string_view w = text::next_word(rest); !w.empty();
                 w = text::next_word(rest)) {
                names.emplace_back(w);
            }
        }
        for (const std::string& name : names) {
            const fs::path library_path = (folder / name).lexically_normal();
            if (std::find(loaded.begin(), loaded.end(), library_path) != loaded.end()) {
                continue;
            }
            loaded.push_back(library_path);
            std::string text;
            if (Status s = read_text_file(library_path, text, max_material_file_bytes); !s) {
                return Error{file, statement.line,
                             "cannot open material library " + text::quote(name) + ": " +
                                 s.error().message};
            }
            auto library = parse_mtl(text, library_path.string(), library_path.parent_path());
            if (!library) {
                return library.error();
            }
            for (Error& w : library->warnings) {
                detail::add_warning(model.warnings, std::move(w));
            }
            for (Material& m : library->materials) {
                defined.try_emplace(m.name, std::move(m)); // the first definition wins
            }
        }
    }
    for (std::size_t k = 0; k < model.materials.size(); ++k) {
        Material& m = model.materials[k];
        if (m.name.empty()) {
            continue; // faces before any usemtl: the default material
        }
        if (const auto it = defined.find(m.name); it != defined.end()) {
            m = it->second;
            continue;
        }
        detail::add_warning(
            model.warnings,
            Error{file, parsed->material_lines[k],
                  "material '" + m.name + "' is not defined" +
                      (parsed->mtllibs.empty() ? " (no mtllib)" : " in the material libraries") +
                      "; drawn with the default material"});
    }
    return std::move(model);
}

Status validate(const ModelData& model) {
    if (Status s = validate(model.mesh); !s) {
        return s;
    }
    std::size_t next = 0;
    std::vector<char> used(model.materials.size(), 0);
    for (std::size_t k = 0; k < model.parts.size(); ++k) {
        const MeshPart& p = model.parts[k];
        const std::string which = "part " + std::to_string(k);
        if (p.first_index != next) {
            return Error{"", 0,
                         which + " starts at index " + std::to_string(p.first_index) +
                             ", expected " + std::to_string(next)};
        }
        if (p.index_count == 0 || p.index_count % 3 != 0) {
            return Error{"", 0,
                         which + " has " + std::to_string(p.index_count) +
                             " indices, expected a positive multiple of 3"};
        }
        if (p.material >= model.materials.size()) {
            return Error{"", 0,
                         which + " uses material " + std::to_string(p.material) + " of " +
                             std::to_string(model.materials.size())};
        }
        if (used[p.material] != 0) {
            return Error{"", 0,
                         which + " uses material " + std::to_string(p.material) +
                             " which an earlier part uses too"};
        }
        used[p.material] = 1;
        next += p.index_count;
    }
    if (next != model.mesh.indices.size()) {
        return Error{"", 0,
                     "parts cover " + std::to_string(next) + " of " +
                         std::to_string(model.mesh.indices.size()) + " indices"};
    }
    if (std::find(used.begin(), used.end(), 0) != used.end()) {
        return Error{"", 0, "a material is used by no part"};
    }
    return Ok{};
}

} // namespace orrery::geometry
