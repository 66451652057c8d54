#pragma once
// GLSL programs built from shader files embedded at build time (cmake/OrreryShaders.cmake).
//
// A library embeds its shaders/ folder with orrery_embed_shaders(), which generates a function
// returning a ShaderLibrary; Program::compile() picks files from it by name, inserts `#define`s
// after the `#version` line followed by `#line 2`, so every driver message points at the right
// line of the right file, and reports failures as `file:line: message`.

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/render/gl_object.hpp>

namespace orrery::render {

/// One shader file: its file name (the stage comes from the extension: .vert, .geom, .frag,
/// .comp) and its full text, starting with `#version`.
struct ShaderSource {
    std::string_view name;
    std::string_view text;
};

/// The embedded shader files of one library (what orrery_embed_shaders() generates).
class ShaderLibrary {
public:
    ShaderLibrary(std::string_view name, std::span<const ShaderSource> sources) noexcept
        : name_(name), sources_(sources) {}
    /// The library's name, e.g. "render" (used in error messages: "render/mesh.frag:12: ...").
    [[nodiscard]] std::string_view name() const noexcept { return name_; }
    [[nodiscard]] std::span<const ShaderSource> sources() const noexcept { return sources_; }
    /// The file called `file_name`, or nullptr.
    [[nodiscard]] const ShaderSource* find(std::string_view file_name) const noexcept;

private:
    std::string_view name_;
    std::span<const ShaderSource> sources_;
};

/// The shaders of libs/render itself (mesh, lines, normals, resolve).
[[nodiscard]] const ShaderLibrary& render_shaders();

/// A linked GLSL program. Move-only. Uniform locations are looked up once and cached.
class Program {
public:
    Program() = default;

    /// Compiles the named files of `library` (one per stage, e.g. {"mesh.vert", "mesh.frag"}) with
    /// `defines` ("NAME" or "NAME VALUE") prepended, and links them. A file that does not compile
    /// yields an Error whose file is "<library>/<file>" and whose line is the driver's first
    /// error line in that file; a link error names the program `label`. Precondition: every
    /// name exists in `library` and has a known stage extension.
    [[nodiscard]] static Result<Program> compile(const ShaderLibrary& library,
                                                 std::span<const std::string_view> files,
                                                 std::span<const std::string> defines = {},
                                                 std::string_view label = {});
    [[nodiscard]] static Result<Program> compile(const ShaderLibrary& library,
                                                 std::initializer_list<std::string_view> files,
                                                 std::initializer_list<std::string> defines = {},
                                                 std::string_view label = {});
    /// Same from free-standing sources (the name is used in messages and for the stage).
    [[nodiscard]] static Result<Program> from_sources(std::span<const ShaderSource> stages,
                                                      std::span<const std::string> defines = {},
                                                      std::string_view label = {});

    [[nodiscard]] unsigned id() const noexcept { return program_.id(); }
    explicit operator bool() const noexcept { return static_cast<bool>(program_); }
    /// glUseProgram.
    void use() const;

    /// Location of a uniform (-1 when the linker removed or never had it; setting it is a no-op).
    [[nodiscard]] int uniform_location(std::string_view name) const;

    // Uniform setters (glProgramUniform*: no need to use() first).
    void set(std::string_view name, int value) const;
    void set(std::string_view name, unsigned value) const;
    void set(std::string_view name, float value) const;
    void set(std::string_view name, glm::vec2 value) const;
    void set(std::string_view name, glm::vec3 value) const;
    void set(std::string_view name, glm::vec4 value) const;
    void set(std::string_view name, const glm::mat3& value) const;
    void set(std::string_view name, const glm::mat4& value) const;

private:
    explicit Program(GlProgram program) : program_(std::move(program)) {}
    GlProgram program_;
    mutable std::unordered_map<std::string, int> locations_;
};

namespace detail {
/// The text handed to the driver: `source` with `defines` inserted after its first line
/// (`#version`) and `#line 2` after them. Exposed for tests.
[[nodiscard]] std::string assemble_shader(std::string_view source,
                                          std::span<const std::string> defines);
/// Rewrites driver log lines "0:12(5): error: x" / "ERROR: 0:12: x" to "file:12: error: x";
/// `first_line` receives the first line number found (0 if none).
[[nodiscard]] std::string rewrite_shader_log(std::string_view log, std::string_view file,
                                             int& first_line);
} // namespace detail

} // namespace orrery::render
