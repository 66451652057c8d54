#pragma once
// An off-screen OpenGL core context made by OSMesa (Mesa's llvmpipe on a machine without a GPU),
// with the glad loader initialised for it. This is how every GL test, benchmark and `engine
// --headless` run gets a context.

#include <memory>
#include <string>

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

class HeadlessContext {
public:
    /// Creates a core-profile context of the newest version OSMesa offers (4.5 with Debian 12's
    /// Mesa, at least 3.3), with a width x height RGBA8 default framebuffer and a 24-bit depth
    /// buffer, makes it current and loads the GL functions. Fails with a message naming what OSMesa
    /// refused. Precondition: width and height in [1, 16384].
    static Result<HeadlessContext> create(int width, int height);

    HeadlessContext(HeadlessContext&&) noexcept;
    HeadlessContext& operator=(HeadlessContext&&) noexcept;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    ~HeadlessContext();

    [[nodiscard]] int width() const noexcept;
    [[nodiscard]] int height() const noexcept;
    /// Major * 10 + minor of the context, e.g. 45.
    [[nodiscard]] int gl_version() const noexcept;
    /// GL_VERSION and GL_RENDERER strings, e.g. "4.5 (Core Profile) Mesa 22.3.6", "llvmpipe (...)".
    [[nodiscard]] std::string version_string() const;
    [[nodiscard]] std::string renderer_string() const;

    /// Makes this context current on the calling thread (create() already did).
    void make_current();

    /// Reads the default framebuffer back as an image (top row first). Waits for rendering to
    /// finish.
    [[nodiscard]] Image read_default_framebuffer() const;

private:
    struct Impl;
    explicit HeadlessContext(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Reads back a rectangle of the framebuffer currently bound for reading (GL_READ_FRAMEBUFFER,
/// colour attachment 0 or the default back buffer), converting GL's bottom-up rows to top-down.
[[nodiscard]] Image read_framebuffer(int x, int y, int width, int height);

} // namespace orrery::render
