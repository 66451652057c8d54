#pragma once
// Shared helpers for the postfx GL tests: a headless context, a pipeline, an RGBA16F scene target
// with HDR content uploaded straight into it, and an RGBA32F output so composite results are read
// back without 8-bit quantisation.
//
// Precision: RGBA16F keeps 11 significant bits. Rounded to nearest, a store errs by at most 2^-11
// relative; Mesa's llvmpipe truncates instead when a shader's output is stored to an RGBA16F
// target (measured: the 9-tap centre 0.908108 is stored as 1859 * 2^-11 = 0.907715, not 1860 *
// 2^-11), so a store errs by less than 2^-10, always towards zero. Tests allow 2^-10 per store
// on the value's path. They read the HDR target back to get the exact stored inputs (the upload
// itself is converted on the CPU) and compute the expected output from them in float.

#include <doctest/doctest.h>

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/postfx/pipeline.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>
#include <orrery/testing/png.hpp>

namespace orrery::postfx::testing {

/// 2^-10: the largest relative error of one RGBA16F store (truncating, as llvmpipe does).
inline constexpr float half_store = 1.0f / 1024.0f;

/// An image of linear colours, rows top to bottom.
struct Hdr {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels;

    Hdr(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
        : width(w), height(h), pixels(static_cast<std::size_t>(w * h), fill) {}
    glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y * width + x)]; }
    [[nodiscard]] glm::vec3 at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y * width + x)];
    }
};

struct PostfxFixture {
    explicit PostfxFixture(int w, int h = 0)
        : width(w), height(h > 0 ? h : w), context(make_context(width, height)),
          pipeline(make_pipeline()),
          hdr(make_target(width, height, render::ColorFormat::Rgba16F, "scene", true)),
          output(make_target(width, height, render::ColorFormat::Rgba32F, "output")),
          output8(make_target(width, height, render::ColorFormat::Rgba8, "output8")) {}

    /// Writes `image` into the HDR target (GL converts the floats to half) and returns what the
    /// target now holds.
    Hdr upload(const Hdr& image) {
        REQUIRE(image.width == width);
        REQUIRE(image.height == height);
        std::vector<glm::vec4> bottom_up(image.pixels.size());
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                bottom_up[static_cast<std::size_t>((height - 1 - y) * width + x)] =
                    glm::vec4(image.at(x, y), 1.0f);
            }
        }
        glTextureSubImage2D(hdr.color_texture(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT,
                            bottom_up.data());
        const std::vector<glm::vec4> stored = hdr.read_float();
        Hdr result(width, height);
        for (std::size_t i = 0; i < stored.size(); ++i) {
            result.pixels[i] = glm::vec3(stored[i]);
        }
        return result;
    }

    /// Runs the pipeline into the RGBA32F output and reads it (rows top to bottom).
    Hdr apply(const Settings& settings) {
        const Status status = pipeline.apply(settings, hdr, output.framebuffer());
        REQUIRE_MESSAGE(status.ok(), status.error().describe());
        const std::vector<glm::vec4> pixels = output.read_float();
        Hdr result(width, height);
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            result.pixels[i] = glm::vec3(pixels[i]);
        }
        return result;
    }
    /// Runs the pipeline into the RGBA8 output and reads it.
    render::Image apply8(const Settings& settings) {
        const Status status = pipeline.apply(settings, hdr, output8.framebuffer());
        REQUIRE_MESSAGE(status.ok(), status.error().describe());
        return output8.read_rgba8();
    }

    int width;
    int height;
    render::HeadlessContext context;
    Pipeline pipeline;
    render::RenderTarget hdr; ///< the scene the pipeline reads (RGBA16F, with depth)
    render::RenderTarget output;
    render::RenderTarget output8;

private:
    static render::HeadlessContext make_context(int w, int h) {
        auto context = render::HeadlessContext::create(w, h);
        REQUIRE_MESSAGE(context.ok(), context.error().describe());
        return std::move(context).value();
    }
    static Pipeline make_pipeline() {
        auto pipeline = Pipeline::create();
        REQUIRE_MESSAGE(pipeline.ok(), pipeline.error().describe());
        return std::move(pipeline).value();
    }
    static render::RenderTarget make_target(int w, int h, render::ColorFormat format,
                                            std::string label, bool depth = false) {
        auto target = render::RenderTarget::create({.width = w,
                                                    .height = h,
                                                    .colors = {format},
                                                    .depth = depth,
                                                    .linear_filter = depth,
                                                    .label = std::move(label)});
        REQUIRE_MESSAGE(target.ok(), target.error().describe());
        return std::move(target).value();
    }
};

/// Settings that make the composite a plain sum: no tone curve, exposure 1, gamma 1, so the
/// float output is scene + strength * bloom.
inline Settings linear_settings(BloomMode mode) {
    Settings s;
    s.bloom = mode;
    s.tone_mapper = ToneMapper::None;
    s.exposure = 1.0f;
    s.gamma = 1.0f;
    s.threshold = 0.0f;
    s.strength = 1.0f;
    return s;
}

/// output - scene: the bloom the composite added.
inline Hdr difference(const Hdr& a, const Hdr& b) {
    Hdr d(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        d.pixels[i] = a.pixels[i] - b.pixels[i];
    }
    return d;
}

inline glm::vec3 total(const Hdr& image) {
    glm::dvec3 sum(0.0);
    for (const glm::vec3& p : image.pixels) {
        sum += glm::dvec3(p);
    }
    return glm::vec3(sum);
}

inline bool finite(glm::vec3 c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

/// Writes an image as a PNG next to the test binary (values clamped to [0, 1], no gamma).
inline void save(const Hdr& image, const std::string& name, float scale = 1.0f) {
    render::Image out(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 c = glm::clamp(image.at(x, y) * scale, 0.0f, 1.0f);
            out.set(x, y,
                    {static_cast<std::uint8_t>(std::lround(c.r * 255.0f)),
                     static_cast<std::uint8_t>(std::lround(c.g * 255.0f)),
                     static_cast<std::uint8_t>(std::lround(c.b * 255.0f)), 255});
        }
    }
    (void)orrery::testing::write_png(out,
                                     std::string(ORRERY_TEST_OUTPUT_DIR) + "/" + name + ".png");
}

} // namespace orrery::postfx::testing
