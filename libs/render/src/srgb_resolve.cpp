#include <orrery/render/srgb_resolve.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <orrery/render/gl_object.hpp>
#include <orrery/render/shader.hpp>

namespace orrery::render {

struct SrgbResolve::Impl {
    Program program;
    GlVertexArray empty_vao;
    float gamma = 0.0f;
};

SrgbResolve::SrgbResolve(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SrgbResolve::SrgbResolve(SrgbResolve&&) noexcept = default;
SrgbResolve& SrgbResolve::operator=(SrgbResolve&&) noexcept = default;
SrgbResolve::~SrgbResolve() = default;

Result<SrgbResolve> SrgbResolve::create(float gamma) {
    auto impl = std::make_unique<Impl>();
    Result<Program> program =
        Program::compile(render_shaders(), {"fullscreen.vert", "resolve.frag"}, {}, "resolve");
    if (!program) {
        return program.error();
    }
    impl->program = std::move(program).value();
    impl->empty_vao = GlVertexArray::create("fullscreen triangle");
    impl->gamma = gamma;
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
    impl_->program.use();
    impl_->program.set("u_Gamma", impl_->gamma);
    glBindVertexArray(impl_->empty_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    return Ok{};
}

} // namespace orrery::render
