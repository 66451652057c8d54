#include "sky_pass.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <orrery/render/texture_array.hpp>

namespace orrery::render::detail {

namespace {

constexpr unsigned unit_sky = 3; // layout(binding = 3) in sky.frag

int mip_levels(int size) {
    int levels = 1;
    while ((size >> levels) > 0) {
        ++levels;
    }
    return levels;
}

} // namespace

Result<SkyPass> SkyPass::create() {
    SkyPass pass;
    const ShaderLibrary& library = render_shaders();
    auto cube = Program::compile(library, {"sky.vert", "sky.frag"}, {}, "sky (cube map)");
    if (!cube) {
        return cube.error();
    }
    auto equirect =
        Program::compile(library, {"sky.vert", "sky.frag"}, {"EQUIRECT"}, "sky (equirectangular)");
    if (!equirect) {
        return equirect.error();
    }
    pass.cube_ = std::move(*cube);
    pass.equirect_ = std::move(*equirect);
    pass.vertex_array_ = GlVertexArray::create("sky");
    return pass;
}

void SkyPass::set_images(std::span<const Image> images) {
    if (images.size() != 0 && images.size() != 1 && images.size() != 6) {
        throw PreconditionError(fmt::format(
            "render::Renderer::set_sky(): expected 0, 1 or 6 images, got {}", images.size()));
    }
    for (const Image& image : images) {
        if (image.width < 1 || image.height < 1 || image.width > max_texture_size ||
            image.height > max_texture_size) {
            throw PreconditionError(fmt::format("render::Renderer::set_sky(): expected images of "
                                                "1 to {} pixels a side, got {}x{}",
                                                max_texture_size, image.width, image.height));
        }
    }
    texture_.reset();
    cache_valid_ = false;
    last_width_ = 0;
    if (images.empty()) {
        return;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (images.size() == 1) {
        // Keep the shape; at most 2 * max_sky_size wide and max_sky_size high.
        const Image& source = images[0];
        const double scale =
            std::min({1.0, 2.0 * Renderer::max_sky_size / source.width,
                      static_cast<double>(Renderer::max_sky_size) / source.height});
        const int w = std::max(1, static_cast<int>(std::lround(source.width * scale)));
        const int h = std::max(1, static_cast<int>(std::lround(source.height * scale)));
        const Image image = scale < 1.0 ? resize_srgb(source, w, h) : source;
        texture_ = GlTexture::create("sky (equirectangular)", GL_TEXTURE_2D);
        glTextureStorage2D(texture_.id(), 1, GL_SRGB8_ALPHA8, image.width, image.height);
        glTextureSubImage2D(texture_.id(), 0, 0, 0, image.width, image.height, GL_RGBA,
                            GL_UNSIGNED_BYTE, image.rgba.data());
        glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        is_equirect_ = true;
        return;
    }
    const int side = images[0].width;
    for (const Image& face : images) {
        if (face.width != side || face.height != side) {
            throw PreconditionError(fmt::format(
                "render::Renderer::set_sky(): expected six square faces of one size, got {}x{} "
                "and {}x{}",
                side, images[0].height, face.width, face.height));
        }
    }
    const int size = std::min(side, Renderer::max_sky_size);
    texture_ = GlTexture::create("sky (cube map)", GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(texture_.id(), mip_levels(size), GL_SRGB8_ALPHA8, size, size);
    for (int face = 0; face < 6; ++face) {
        const Image& source = images[static_cast<std::size_t>(face)];
        const Image image = size < side ? resize_srgb(source, size, size) : source;
        glTextureSubImage3D(texture_.id(), 0, 0, 0, face, size, size, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                            image.rgba.data());
    }
    glGenerateTextureMipmap(texture_.id());
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    is_equirect_ = false;
}

void SkyPass::draw_sky(const glm::mat4& inverse_rotation_projection, int width, int height) const {
    const Program& program = is_equirect_ ? equirect_ : cube_;
    program.use();
    program.set("u_InverseRotationProjection", inverse_rotation_projection);
    program.set("u_Viewport", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
    glBindTextureUnit(unit_sky, texture_.id());
    if (!is_equirect_) {
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

bool SkyPass::prepare(const Camera& camera, const RenderTarget& target) {
    // The view's rotation alone: the sky does not move when the camera does.
    const glm::mat4 rotation(glm::mat3(camera.view));
    const glm::mat4 key = glm::inverse(camera.projection * rotation);
    const int width = target.width();
    const int height = target.height();
    const bool still = key == last_key_ && width == last_width_ && height == last_height_;
    last_key_ = key;
    last_width_ = width;
    last_height_ = height;
    if (!texture_ || !still) {
        return false;
    }
    const bool fits = cache_.framebuffer() != 0 && cache_.width() == width &&
                      cache_.height() == height && cache_.color_format(0) == target.color_format(0);
    if (!fits) {
        Result<RenderTarget> cache = RenderTarget::create({.width = width,
                                                           .height = height,
                                                           .colors = {target.color_format(0)},
                                                           .depth = false,
                                                           .label = "sky (cache)"});
        if (!cache) {
            return false; // out of memory for the cache: drawn behind the meshes as when turning
        }
        cache_ = std::move(*cache);
        cache_valid_ = false;
    }
    if (!cache_valid_ || cache_key_ != key) {
        // A second frame with the same view of the sky: drawn whole into the cache (no depth
        // there, every pixel), then copied now and while the view stays.
        cache_.bind();
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glBindVertexArray(vertex_array_.id());
        draw_sky(key, width, height);
        cache_key_ = key;
        cache_valid_ = true;
    }
    return true;
}

void SkyPass::copy_into(const RenderTarget& target) const {
    glCopyImageSubData(cache_.color_texture(0), GL_TEXTURE_2D, 0, 0, 0, 0, target.color_texture(0),
                       GL_TEXTURE_2D, 0, 0, 0, 0, target.width(), target.height(), 1);
}

void SkyPass::draw_behind(int width, int height) const {
    if (!texture_) {
        return;
    }
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vertex_array_.id());
    draw_sky(last_key_, width, height);
    glEnable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

} // namespace orrery::render::detail
