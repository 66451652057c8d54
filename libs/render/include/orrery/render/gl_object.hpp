#pragma once
// Move-only owners of OpenGL object names. One template, one traits struct per kind of object:
// the traits say how to create and delete a name and which GL namespace its debug label lives in.
// Public headers never include glad, so GL names are `unsigned int` here (GLuint is exactly that).

#include <string_view>
#include <utility>

namespace orrery::render {

namespace detail {
/// glObjectLabel(kind, id, label), skipped when the context lacks KHR_debug (it is core in 4.3).
void label_gl_object(unsigned kind, unsigned id, std::string_view label) noexcept;
} // namespace detail

/// Owns one GL object name. Copying is deleted; moving transfers ownership and leaves the source
/// empty (id() == 0). The destructor deletes the object; a GL context must be current then.
template <class Traits>
class GlObject {
public:
    GlObject() noexcept = default;
    /// Takes ownership of an existing name (0 = empty).
    explicit GlObject(unsigned id) noexcept : id_(id) {}
    ~GlObject() { reset(); }

    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0u)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0u);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    /// Creates a new object (Traits::create(unsigned(args)...), e.g. a GL target enum) and names it
    /// `label` for debuggers and GL debug messages.
    template <class... Args>
    [[nodiscard]] static GlObject create(std::string_view label, Args... args) {
        GlObject object(Traits::create(static_cast<unsigned>(args)...));
        object.set_label(label);
        return object;
    }

    [[nodiscard]] unsigned id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }

    void set_label(std::string_view label) const noexcept {
        if (id_ != 0 && !label.empty()) {
            detail::label_gl_object(Traits::label_kind, id_, label);
        }
    }
    /// Deletes the object now (no-op when empty).
    void reset() noexcept {
        if (id_ != 0) {
            Traits::destroy(id_);
            id_ = 0;
        }
    }
    /// Gives up ownership without deleting.
    [[nodiscard]] unsigned release() noexcept { return std::exchange(id_, 0u); }

private:
    unsigned id_ = 0;
};

// The label kinds are the GL enums GL_BUFFER, GL_VERTEX_ARRAY, GL_TEXTURE, GL_FRAMEBUFFER,
// GL_RENDERBUFFER, GL_SHADER, GL_PROGRAM, GL_QUERY (checked against glad in gl_object.cpp).
struct BufferTraits {
    static unsigned create();
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x82E0;
};
struct VertexArrayTraits {
    static unsigned create();
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x8074;
};
struct TextureTraits {
    /// `target` e.g. GL_TEXTURE_2D_ARRAY (glCreateTextures).
    static unsigned create(unsigned target);
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x1702;
};
struct FramebufferTraits {
    static unsigned create();
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x8D40;
};
struct RenderbufferTraits {
    static unsigned create();
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x8D41;
};
struct ShaderTraits {
    /// `stage` e.g. GL_VERTEX_SHADER.
    static unsigned create(unsigned stage);
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x82E1;
};
struct ProgramTraits {
    static unsigned create();
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x82E2;
};
struct QueryTraits {
    /// `target` e.g. GL_TIME_ELAPSED (glCreateQueries).
    static unsigned create(unsigned target);
    static void destroy(unsigned id) noexcept;
    static constexpr unsigned label_kind = 0x82E3;
};

using GlBuffer = GlObject<BufferTraits>;
using GlVertexArray = GlObject<VertexArrayTraits>;
using GlTexture = GlObject<TextureTraits>;
using GlFramebuffer = GlObject<FramebufferTraits>;
using GlRenderbuffer = GlObject<RenderbufferTraits>;
using GlShader = GlObject<ShaderTraits>;
using GlProgram = GlObject<ProgramTraits>;
using GlQuery = GlObject<QueryTraits>;

} // namespace orrery::render
