#include <orrery/render/pixel_probe.hpp>

#include <glad/gl.h>

#include <cstring>
#include <utility>

#include <fmt/format.h>

#include <orrery/geometry/result.hpp>

namespace orrery::render {

namespace {

// The buffer holds the id (4 bytes) then the depth (a float, 4 bytes).
constexpr GLsizeiptr probe_bytes = 8;

void check_pixel(std::string_view function, const RenderTarget& target, std::size_t attachment,
                 int x, int y) {
    if (attachment >= target.color_count() ||
        target.color_format(attachment) != ColorFormat::R32Ui || !target.has_depth()) {
        throw PreconditionError(
            fmt::format("render::{}(): expected an R32Ui colour attachment {} and a depth buffer",
                        function, attachment));
    }
    if (x < 0 || y < 0 || x >= target.width() || y >= target.height()) {
        throw PreconditionError(fmt::format("render::{}(): pixel ({}, {}) outside the {}x{} target",
                                            function, x, y, target.width(), target.height()));
    }
}

// Queues the reads of the id and the depth of (x, y) into whatever is bound to
// GL_PIXEL_PACK_BUFFER (offsets 0 and 4), or into `out` when nothing is.
void read_into(const RenderTarget& target, std::size_t attachment, int x, int y, void* id_out,
               void* depth_out) {
    const int gl_y = target.height() - 1 - y; // GL's rows run bottom-up
    GLint previous_read = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer());
    glReadBuffer(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + attachment));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, gl_y, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, id_out);
    glReadPixels(x, gl_y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth_out);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read));
}

} // namespace

PixelSample read_pixel_sample(const RenderTarget& target, std::size_t id_attachment, int x, int y) {
    check_pixel("read_pixel_sample", target, id_attachment, x, y);
    PixelSample sample;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    read_into(target, id_attachment, x, y, &sample.object, &sample.depth);
    return sample;
}

PixelProbe PixelProbe::create(std::string_view label) {
    PixelProbe probe;
    probe.buffer_ = GlBuffer::create(label);
    glNamedBufferStorage(probe.buffer_.id(), probe_bytes, nullptr, GL_MAP_READ_BIT);
    return probe;
}

PixelProbe::PixelProbe(PixelProbe&& other) noexcept
    : buffer_(std::move(other.buffer_)), fence_(std::exchange(other.fence_, nullptr)) {}

PixelProbe& PixelProbe::operator=(PixelProbe&& other) noexcept {
    if (this != &other) {
        cancel();
        buffer_ = std::move(other.buffer_);
        fence_ = std::exchange(other.fence_, nullptr);
    }
    return *this;
}

PixelProbe::~PixelProbe() {
    cancel();
}

void PixelProbe::cancel() noexcept {
    if (fence_ != nullptr) {
        glDeleteSync(static_cast<GLsync>(fence_));
        fence_ = nullptr;
    }
}

void PixelProbe::request(const RenderTarget& target, std::size_t id_attachment, int x, int y) {
    check_pixel("PixelProbe::request", target, id_attachment, x, y);
    cancel();
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer_.id());
    // With a pack buffer bound, the "pointers" are offsets into it.
    read_into(target, id_attachment, x, y, nullptr, reinterpret_cast<void*>(std::uintptr_t{4}));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush(); // the fence must reach the GPU, or polling could wait for ever
}

std::optional<PixelSample> PixelProbe::poll() {
    if (fence_ == nullptr) {
        return std::nullopt;
    }
    const GLenum state = glClientWaitSync(static_cast<GLsync>(fence_), 0, 0);
    if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) {
        return std::nullopt;
    }
    cancel();
    std::uint32_t words[2] = {0, 0};
    glGetNamedBufferSubData(buffer_.id(), 0, probe_bytes, words);
    PixelSample sample;
    sample.object = words[0];
    std::memcpy(&sample.depth, &words[1], sizeof sample.depth);
    return sample;
}

} // namespace orrery::render
