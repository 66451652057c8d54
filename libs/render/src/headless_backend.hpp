#pragma once
// What each headless backend (headless_egl.cpp, headless_osmesa.cpp) gives HeadlessContext: a
// current context with a width x height RGBA8 default framebuffer (24-bit depth, 8-bit stencil)
// and the function glad loads the GL entry points with.

#include <glad/gl.h>

#include <memory>
#include <string>

#include <orrery/geometry/result.hpp>

namespace orrery::render::detail {

class ContextBackend {
public:
    virtual ~ContextBackend() = default;
    /// Makes the context current on the calling thread.
    virtual void make_current() = 0;
    /// Where the context comes from (HeadlessContext::platform()).
    [[nodiscard]] virtual std::string platform() const = 0;
    /// The loader glad resolves GL functions with.
    [[nodiscard]] virtual GLADloadfunc loader() const noexcept = 0;
};

/// An EGL 4.5 core context on a pbuffer, current. Error: what EGL refused, per display tried.
Result<std::unique_ptr<ContextBackend>> create_egl_context(int width, int height);
/// An OSMesa core context (the newest version offered, >= 3.3), current, y pointing up.
Result<std::unique_ptr<ContextBackend>> create_osmesa_context(int width, int height);

} // namespace orrery::render::detail
