#include <orrery/render/shader.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>

namespace orrery::render {

const ShaderSource* ShaderLibrary::find(std::string_view file_name) const noexcept {
    for (const ShaderSource& source : sources_) {
        if (source.name == file_name) {
            return &source;
        }
    }
    return nullptr;
}

namespace {

GLenum stage_of(std::string_view name) {
    const auto ends_with = [&](std::string_view suffix) { return name.ends_with(suffix); };
    if (ends_with(".vert")) {
        return GL_VERTEX_SHADER;
    }
    if (ends_with(".geom")) {
        return GL_GEOMETRY_SHADER;
    }
    if (ends_with(".frag")) {
        return GL_FRAGMENT_SHADER;
    }
    if (ends_with(".comp")) {
        return GL_COMPUTE_SHADER;
    }
    throw PreconditionError("render::Program::compile(): '" + std::string(name) +
                            "' has no shader stage extension (.vert, .geom, .frag, .comp)");
}

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    if (is_program) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (is_program) {
        glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n' || log.back() == ' ')) {
        log.pop_back();
    }
    return log;
}

// Parses a decimal number at `pos`; returns false if there is none.
bool parse_int(std::string_view text, std::size_t& pos, int& value) {
    const char* begin = text.data() + pos;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc{} || ptr == begin) {
        return false;
    }
    pos += static_cast<std::size_t>(ptr - begin);
    return true;
}

} // namespace

std::string detail::assemble_shader(std::string_view source, std::span<const std::string> defines) {
    const std::size_t eol = source.find('\n');
    std::string out;
    out.reserve(source.size() + 64 * (defines.size() + 1));
    if (eol == std::string_view::npos) {
        out.append(source);
        out += '\n';
    } else {
        out.append(source.substr(0, eol + 1));
    }
    for (const std::string& define : defines) {
        out += "#define ";
        out += define;
        out += '\n';
    }
    out += "#line 2\n";
    if (eol != std::string_view::npos) {
        out.append(source.substr(eol + 1));
    }
    return out;
}

std::string detail::rewrite_shader_log(std::string_view log, std::string_view file,
                                       int& first_line) {
    first_line = 0;
    std::string out;
    std::size_t start = 0;
    while (start < log.size()) {
        std::size_t end = log.find('\n', start);
        if (end == std::string_view::npos) {
            end = log.size();
        }
        std::string_view line = log.substr(start, end - start);
        start = end + 1;
        // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ..."; AMD/others: "ERROR: 0:12: ...".
        std::string prefix;
        std::string_view rest = line;
        if (rest.starts_with("ERROR: ") || rest.starts_with("WARNING: ")) {
            const std::size_t colon = rest.find(": ");
            prefix = std::string(rest.substr(0, colon)) + ": ";
            for (char& c : prefix) {
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            }
            rest.remove_prefix(colon + 2);
        }
        std::size_t pos = 0;
        int source_number = 0;
        int line_number = 0;
        bool matched = false;
        if (parse_int(rest, pos, source_number) && pos < rest.size() &&
            (rest[pos] == ':' || rest[pos] == '(')) {
            const char open = rest[pos];
            ++pos;
            if (parse_int(rest, pos, line_number)) {
                if (open == '(' && pos < rest.size() && rest[pos] == ')') {
                    ++pos;
                }
                if (pos < rest.size() && rest[pos] == '(') { // Mesa's column
                    const std::size_t close = rest.find(')', pos);
                    pos = close == std::string_view::npos ? rest.size() : close + 1;
                }
                while (pos < rest.size() && (rest[pos] == ':' || rest[pos] == ' ')) {
                    ++pos;
                }
                matched = true;
            }
        }
        if (matched) {
            if (first_line == 0) {
                first_line = line_number;
            }
            out += fmt::format("{}:{}: {}{}", file, line_number, prefix, rest.substr(pos));
        } else {
            out += std::string(line);
        }
        out += '\n';
    }
    while (!out.empty() && out.back() == '\n') {
        out.pop_back();
    }
    return out;
}

Result<Program> Program::from_sources(std::span<const ShaderSource> stages,
                                      std::span<const std::string> defines,
                                      std::string_view label) {
    if (stages.empty()) {
        throw PreconditionError("render::Program::compile(): expected at least one shader stage");
    }
    std::vector<GlShader> shaders;
    shaders.reserve(stages.size());
    for (const ShaderSource& stage : stages) {
        const GLenum kind = stage_of(stage.name);
        GlShader shader = GlShader::create(stage.name, kind);
        const std::string text = detail::assemble_shader(stage.text, defines);
        const char* text_ptr = text.c_str();
        const auto length = static_cast<GLint>(text.size());
        glShaderSource(shader.id(), 1, &text_ptr, &length);
        glCompileShader(shader.id());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (ok == GL_FALSE) {
            int line = 0;
            const std::string log =
                detail::rewrite_shader_log(info_log(shader.id(), false), stage.name, line);
            std::string message = "shader does not compile";
            if (!defines.empty()) {
                message += " (defines:";
                for (const std::string& define : defines) {
                    message += ' ' + define;
                }
                message += ')';
            }
            return Error{std::string(stage.name), line, message + ":\n" + log};
        }
        shaders.push_back(std::move(shader));
    }
    GlProgram program = GlProgram::create(label);
    for (const GlShader& shader : shaders) {
        glAttachShader(program.id(), shader.id());
    }
    glLinkProgram(program.id());
    for (const GlShader& shader : shaders) {
        glDetachShader(program.id(), shader.id());
    }
    GLint linked = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    if (linked == GL_FALSE) {
        std::string names;
        for (const ShaderSource& stage : stages) {
            names += names.empty() ? "" : " + ";
            names += stage.name;
        }
        return Error{label.empty() ? names : std::string(label), 0,
                     "program (" + names + ") does not link:\n" + info_log(program.id(), true)};
    }
    return Program(std::move(program));
}

Result<Program> Program::compile(const ShaderLibrary& library,
                                 std::span<const std::string_view> files,
                                 std::span<const std::string> defines, std::string_view label) {
    std::vector<std::string> names;
    std::vector<ShaderSource> stages;
    names.reserve(files.size());
    for (std::string_view file : files) {
        const ShaderSource* source = library.find(file);
        if (source == nullptr) {
            throw PreconditionError(
                fmt::format("render::Program::compile(): no shader '{}' in library '{}'", file,
                            library.name()));
        }
        names.push_back(std::string(library.name()) + "/" + std::string(file));
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        stages.push_back({names[i], library.find(files[i])->text});
    }
    return from_sources(stages, defines, label);
}

Result<Program> Program::compile(const ShaderLibrary& library,
                                 std::initializer_list<std::string_view> files,
                                 std::initializer_list<std::string> defines,
                                 std::string_view label) {
    const std::vector<std::string> define_list(defines);
    return compile(library, std::span<const std::string_view>(files.begin(), files.size()),
                   std::span<const std::string>(define_list), label);
}

void Program::use() const {
    glUseProgram(program_.id());
}

int Program::uniform_location(std::string_view name) const {
    std::string key(name);
    const auto found = locations_.find(key);
    if (found != locations_.end()) {
        return found->second;
    }
    const int location = glGetUniformLocation(program_.id(), key.c_str());
    locations_.emplace(std::move(key), location);
    return location;
}

void Program::set(std::string_view name, int value) const {
    glProgramUniform1i(program_.id(), uniform_location(name), value);
}
void Program::set(std::string_view name, unsigned value) const {
    glProgramUniform1ui(program_.id(), uniform_location(name), value);
}
void Program::set(std::string_view name, float value) const {
    glProgramUniform1f(program_.id(), uniform_location(name), value);
}
void Program::set(std::string_view name, glm::vec2 value) const {
    glProgramUniform2fv(program_.id(), uniform_location(name), 1, glm::value_ptr(value));
}
void Program::set(std::string_view name, glm::vec3 value) const {
    glProgramUniform3fv(program_.id(), uniform_location(name), 1, glm::value_ptr(value));
}
void Program::set(std::string_view name, glm::vec4 value) const {
    glProgramUniform4fv(program_.id(), uniform_location(name), 1, glm::value_ptr(value));
}
void Program::set(std::string_view name, const glm::mat3& value) const {
    glProgramUniformMatrix3fv(program_.id(), uniform_location(name), 1, GL_FALSE,
                              glm::value_ptr(value));
}
void Program::set(std::string_view name, const glm::mat4& value) const {
    glProgramUniformMatrix4fv(program_.id(), uniform_location(name), 1, GL_FALSE,
                              glm::value_ptr(value));
}

} // namespace orrery::render
