#include <orrery/render/srgb_resolve.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <orrery/render/framebuffer.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/shader.hpp>

namespace orrery::render {

struct SrgbResolve::Impl {
    // Per ENCODING (resolve.frag): 0 the sRGB curve, 1 none, 2 a power; compiled at first use.
    Program programs[3];
    GlVertexArray empty_vao;
    float gamma = 0.0f;

    Result<const Program*> program(int encoding) {
        Program& p = programs[encoding];
        if (!p) {
            Result<Program> compiled =
                Program::compile(render_shaders(), {"fullscreen.vert", "resolve.frag"},
                                 {fmt::format("ENCODING {}", encoding)}, "resolve");
            if (!compiled) {
                return compiled.error();
            }
            p = std::move(compiled).value();
        }
        return &p;
    }
};

SrgbResolve::SrgbResolve(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SrgbResolve::SrgbResolve(SrgbResolve&&) noexcept = default;
SrgbResolve& SrgbResolve::operator=(SrgbResolve&&) noexcept = default;
SrgbResolve::~SrgbResolve() = default;

Result<SrgbResolve> SrgbResolve::create(float gamma) {
    auto impl = std::make_unique<Impl>();
    impl->gamma = gamma;
    // The variant for a linear destination, compiled now so that a shader error shows here.
    if (Result<const Program*> program = impl->program(display_encoding(gamma, 0).shader);
        !program) {
        return program.error();
    }
    impl->empty_vao = GlVertexArray::create("fullscreen triangle");
    return SrgbResolve(std::move(impl));
}

Status SrgbResolve::resolve(const RenderTarget& scene, unsigned destination, int width,
                            int height) {
    if (width != scene.width() || height != scene.height()) {
        throw PreconditionError(
            fmt::format("render::SrgbResolve::resolve(): scene is {}x{}, destination {}x{}",
                        scene.width(), scene.height(), width, height));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, destination);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBindTextureUnit(0, scene.color_texture(0));
    const DisplayEncoding encoding = display_encoding(impl_->gamma, destination);
    const Result<const Program*> program = impl_->program(encoding.shader);
    if (!program) {
        return program.error();
    }
    (*program)->use();
    if (encoding.shader == 2) {
        (*program)->set("u_Gamma", impl_->gamma);
    }
    if (encoding.hardware_srgb) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
    glBindVertexArray(impl_->empty_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    if (encoding.hardware_srgb) {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    return Ok{};
}

} // namespace orrery::render
