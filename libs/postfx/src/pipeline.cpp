#include <orrery/postfx/pipeline.hpp>

#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <orrery/postfx/detail/passes.hpp>
#include <orrery/postfx/formulas.hpp>
#include <orrery/render/shader.hpp>

#include "embedded_shaders.hpp"

namespace orrery::postfx {

using render::ColorFormat;
using render::Program;
using render::RenderTarget;

namespace {

// The fragment libraries a shader names on its `// links:` lines (file names separated by spaces,
// as bright.frag names bright_weight.frag): linked into its program next to it. The shader
// validator (cmake/OrreryShadersValidate.cmake) reads the same lines.
std::vector<std::string_view> linked_libraries(std::string_view text) {
    constexpr std::string_view marker = "// links:";
    std::vector<std::string_view> names;
    for (std::size_t at = text.find(marker); at != std::string_view::npos;
         at = text.find(marker, at + marker.size())) {
        std::string_view line = text.substr(at + marker.size());
        line = line.substr(0, line.find('\n'));
        while (!line.empty()) {
            const std::size_t start = line.find_first_not_of(' ');
            if (start == std::string_view::npos) {
                break;
            }
            line.remove_prefix(start);
            const std::size_t end = std::min(line.find(' '), line.size());
            names.push_back(line.substr(0, end));
            line.remove_prefix(end);
        }
    }
    return names;
}

// Compiles render's full-screen triangle with one of our fragment shaders and the libraries it
// links.
Result<Program> fullscreen_program(std::string_view fragment,
                                   const std::vector<std::string>& defines) {
    const render::ShaderSource* vertex = render::render_shaders().find("fullscreen.vert");
    const render::ShaderSource* frag = detail::postfx_shader_library().find(fragment);
    if (vertex == nullptr || frag == nullptr) {
        throw PreconditionError("postfx::Pipeline: missing embedded shader " +
                                std::string(fragment));
    }
    std::vector<std::string> names{"render/fullscreen.vert", "postfx/" + std::string(fragment)};
    std::vector<std::string_view> texts{vertex->text, frag->text};
    for (const std::string_view library : linked_libraries(frag->text)) {
        const render::ShaderSource* linked = detail::postfx_shader_library().find(library);
        if (linked == nullptr) {
            throw PreconditionError(fmt::format(
                "postfx::Pipeline: {} links {}, which is not embedded", fragment, library));
        }
        names.push_back("postfx/" + std::string(library));
        texts.push_back(linked->text);
    }
    std::vector<render::ShaderSource> stages;
    for (std::size_t i = 0; i < names.size(); ++i) {
        stages.push_back(render::ShaderSource{names[i], texts[i]});
    }
    std::string label = std::string(fragment);
    for (const std::string& define : defines) {
        label += " " + define;
    }
    return Program::from_sources(stages, defines, label);
}

Result<RenderTarget> color_target(int width, int height, std::string label,
                                  std::vector<ColorFormat> colors = {ColorFormat::Rgba16F}) {
    return RenderTarget::create({.width = width,
                                 .height = height,
                                 .colors = std::move(colors),
                                 .depth = false,
                                 .linear_filter = true,
                                 .label = std::move(label)});
}

void draw_fullscreen(unsigned vao) {
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void bind_target(const RenderTarget& target) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
    glViewport(0, 0, target.width(), target.height());
}

// The first level is this many times smaller than the scene per axis (prefilter.frag).
constexpr int chain_first_factor = 4;

glm::vec2 inverse_size(int width, int height) {
    return {1.0f / static_cast<float>(width), 1.0f / static_cast<float>(height)};
}

int chain_level_count(int width, int height, int requested) {
    // Level 0 is ceil(size / 4), each next level half the previous one (rounded down).
    int w = (width + chain_first_factor - 1) / chain_first_factor;
    int h = (height + chain_first_factor - 1) / chain_first_factor;
    int levels = 0;
    while (levels < requested && w >= 1 && h >= 1) {
        ++levels;
        w /= 2;
        h /= 2;
    }
    return levels;
}

} // namespace

struct Pipeline::Impl {
    // The size of the scene targets seen last: the bloom targets below are made for it.
    int width = 0;
    int height = 0;
    Settings settings;
    render::PassTimer* timer = nullptr;

    Program copy;
    Program copy_mrt;
    // The bright passes, each with the hard threshold and with the soft knee (KNEE).
    Program bright;
    Program bright_knee;
    Program blur9;
    Program blur5;
    Program prefilter;
    Program prefilter_knee;
    Program prefilter_karis;
    Program prefilter_karis_knee;
    Program down;
    Program up;
    // The composite, one variant per bloom source (0 none, 1 full size, 2 chain), tone curve and
    // output encoding (composite()), compiled at its first use: composite.frag's choices
    // as defines, not uniform branches, which llvmpipe pays for in full (both sides run under
    // a mask: all four tone curves and three encodings per pixel, 8.4 ms at 720p).
    std::map<int, Program> composites;
    render::GlVertexArray vao;

    // Created on first use at the current size (resize drops them).
    std::optional<RenderTarget> ping; // full size: ping-pong's bright pass and blur
    std::optional<RenderTarget> pong; // full size, ping-pong only
    std::optional<RenderTarget> mrt;  // full size, two attachments (Pass::Copy measurement)
    std::vector<RenderTarget> chain;  // level 0: ceil(w / 4) x ceil(h / 4), then halves

    // Drops the bloom targets when the scene size changes (they are remade at first use).
    void ensure_size(int scene_width, int scene_height);
    // The full-size targets of the ping-pong blur (bright pass and blur).
    Status ensure_pingpong();
    Status ensure_chain(int levels);
    // Runs the bloom stage reading `scene`; returns the bloom texture (0 when off) and the
    // number of chain levels (0 for ping-pong).
    Result<std::pair<const RenderTarget*, int>> bloom(const Settings& s, const RenderTarget& scene);
    void blur_pass(const Settings& s, const RenderTarget& source, const RenderTarget& target,
                   bool horizontal);
    // The bright pass and the chain's first pass for `s` (knee or not, Karis or not).
    static Program Impl::*bright_program(const Settings& s) {
        return s.knee > 0.0f ? &Impl::bright_knee : &Impl::bright;
    }
    static Program Impl::*prefilter_program(const Settings& s) {
        if (s.karis_average) {
            return s.knee > 0.0f ? &Impl::prefilter_karis_knee : &Impl::prefilter_karis;
        }
        return s.knee > 0.0f ? &Impl::prefilter_knee : &Impl::prefilter;
    }
    // Scene -> ping: threshold, knee, scrub, per pixel.
    void bright_pass(const Settings& s, const RenderTarget& scene);
    // Scene -> chain[0]: the bright pass per pixel fused with a 4x4 average (Karis when enabled).
    void first_downsample(const Settings& s, const RenderTarget& scene);
    // Compiles the programs not compiled yet (each at most once).
    Status require(std::initializer_list<Program Impl::*> needed);
    // The composite for a bloom source (0 none, 1 full size, 2 chain), `s`'s tone curve and an
    // ENCODING (render::display_encoding(): 0 the sRGB curve, 1 none, 2 a power), compiled at
    // the first call.
    Result<const Program*> composite(int bloom_source, const Settings& s, int encoding);
    // Those resolve() uses with `s`.
    Status require_for(const Settings& s);
    void time_begin(render::Pass pass) const {
        if (timer != nullptr) {
            timer->begin(pass);
        }
    }
    void time_end(render::Pass pass) const {
        if (timer != nullptr) {
            timer->end(pass);
        }
    }
};

Pipeline::Pipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;
Pipeline::~Pipeline() = default;

namespace {

// Every program's source, by the member it is compiled into.
struct ProgramSpec {
    Program Pipeline::Impl::*program;
    std::string_view file;
    std::vector<std::string> defines;
};

const std::vector<ProgramSpec>& program_specs() {
    using I = Pipeline::Impl;
    static const std::vector<ProgramSpec> specs = {
        {&I::copy, "copy.frag", {}},
        {&I::copy_mrt, "copy.frag", {"BRIGHT_OUTPUT"}},
        {&I::bright, "bright.frag", {}},
        {&I::bright_knee, "bright.frag", {"KNEE"}},
        {&I::blur9, "blur.frag", {}},
        {&I::blur5, "blur.frag", {"LINEAR_TAPS"}},
        {&I::prefilter, "prefilter.frag", {}},
        {&I::prefilter_knee, "prefilter.frag", {"KNEE"}},
        {&I::prefilter_karis, "prefilter.frag", {"KARIS"}},
        {&I::prefilter_karis_knee, "prefilter.frag", {"KARIS", "KNEE"}},
        {&I::down, "downsample.frag", {}},
        {&I::up, "upsample.frag", {}},
    };
    return specs;
}

} // namespace

Status Pipeline::Impl::require(std::initializer_list<Program Impl::*> needed) {
    for (Program Impl::*member : needed) {
        Program& program = this->*member;
        if (program) {
            continue;
        }
        for (const ProgramSpec& spec : program_specs()) {
            if (spec.program == member) {
                Result<Program> compiled = fullscreen_program(spec.file, spec.defines);
                if (!compiled) {
                    return compiled.error();
                }
                program = std::move(compiled).value();
            }
        }
    }
    return Ok{};
}

Result<const Program*> Pipeline::Impl::composite(int bloom_source, const Settings& s,
                                                 int encoding) {
    const int key = (bloom_source * 8 + static_cast<int>(s.tone_mapper)) * 4 + encoding;
    if (const auto found = composites.find(key); found != composites.end()) {
        return &found->second;
    }
    std::vector<std::string> defines = {
        fmt::format("TONE_MAPPER {}", static_cast<int>(s.tone_mapper)),
        fmt::format("ENCODING {}", encoding)};
    if (bloom_source == 1) {
        defines.emplace_back("BLOOM_FULL");
    } else if (bloom_source == 2) {
        defines.emplace_back("BLOOM_CHAIN");
    }
    Result<Program> compiled = fullscreen_program("composite.frag", defines);
    if (!compiled) {
        return compiled.error();
    }
    return &composites.emplace(key, std::move(compiled).value()).first->second;
}

Status Pipeline::Impl::require_for(const Settings& s) {
    const auto composite_ready = [&](int source) -> Status {
        // The variant for a linear destination (the default framebuffer's).
        if (Result<const Program*> c =
                composite(source, s, render::display_encoding(s.gamma, 0).shader);
            !c) {
            return c.error();
        }
        return Ok{};
    };
    if (s.bloom == BloomMode::Off || s.strength == 0.0f) {
        return composite_ready(0);
    }
    if (s.bloom == BloomMode::PingPong) {
        if (Status ready = require({bright_program(s), &Impl::blur5, &Impl::blur9}); !ready) {
            return ready;
        }
        return composite_ready(1);
    }
    if (Status ready = require({prefilter_program(s), &Impl::down, &Impl::up}); !ready) {
        return ready;
    }
    return composite_ready(2);
}

Result<Pipeline> Pipeline::create() {
    auto impl = std::make_unique<Impl>();
    // The default settings' programs now (a broken build fails here); the others at the first
    // resolve() that needs them (resolve() then returns the compile error).
    if (Status ready = impl->require_for(Settings{}); !ready) {
        return ready.error();
    }
    impl->vao = render::GlVertexArray::create("postfx full-screen triangle");
    return Pipeline(std::move(impl));
}

void Pipeline::Impl::ensure_size(int scene_width, int scene_height) {
    if (scene_width == width && scene_height == height) {
        return;
    }
    width = scene_width;
    height = scene_height;
    ping.reset();
    pong.reset();
    mrt.reset();
    chain.clear();
}

void Pipeline::set_settings(const Settings& settings) {
    if (Status valid = validate(settings); !valid) {
        throw PreconditionError("postfx::Pipeline::set_settings(): " + valid.error().message);
    }
    impl_->settings = settings;
}

void Pipeline::set_pass_timer(render::PassTimer* timer) noexcept {
    impl_->timer = timer;
}

const Settings& Pipeline::settings() const noexcept {
    return impl_->settings;
}

int chain_levels(int width, int height, int requested) noexcept {
    return chain_level_count(width, height, requested);
}

Status Pipeline::Impl::ensure_pingpong() {
    for (auto [slot, label] : {std::pair{&ping, "postfx ping"}, std::pair{&pong, "postfx pong"}}) {
        if (!*slot) {
            Result<RenderTarget> target = color_target(width, height, label);
            if (!target) {
                return target.error();
            }
            *slot = std::move(target).value();
        }
    }
    return Ok{};
}

Status Pipeline::Impl::ensure_chain(int levels) {
    while (static_cast<int>(chain.size()) < levels) {
        // Level 0 is ceil(size / 4) (every scene texel lies under one of its texels), each next
        // level half the previous one.
        const int level = static_cast<int>(chain.size());
        const int f = chain_first_factor;
        const int w = level == 0 ? (width + f - 1) / f : chain.back().width() / 2;
        const int h = level == 0 ? (height + f - 1) / f : chain.back().height() / 2;
        Result<RenderTarget> target = color_target(w, h, fmt::format("postfx chain {}", level));
        if (!target) {
            return target.error();
        }
        chain.push_back(std::move(target).value());
    }
    return Ok{};
}

void Pipeline::Impl::blur_pass(const Settings& s, const RenderTarget& source,
                               const RenderTarget& target, bool horizontal) {
    // Merged taps reproduce the kernel only when taps are one texel apart.
    const bool linear = s.linear_taps && s.tap_offset == 1.0f;
    const Program& program = linear ? blur5 : blur9;
    bind_target(target);
    glBindTextureUnit(0, source.color_texture());
    program.use();
    const glm::vec2 texel = inverse_size(target.width(), target.height());
    program.set("u_InvSize", texel);
    program.set("u_Step", horizontal ? glm::vec2(texel.x * s.tap_offset, 0.0f)
                                     : glm::vec2(0.0f, texel.y * s.tap_offset));
    if (linear) {
        const LinearTaps taps = linear_taps();
        for (std::size_t i = 0; i < taps.weights.size(); ++i) {
            program.set(fmt::format("u_Weights[{}]", i), taps.weights[i]);
            program.set(fmt::format("u_Offsets[{}]", i), taps.offsets[i]);
        }
    } else {
        for (std::size_t i = 0; i < gaussian_weights.size(); ++i) {
            program.set(fmt::format("u_Weights[{}]", i), gaussian_weights[i]);
            program.set(fmt::format("u_Offsets[{}]", i), static_cast<float>(i));
        }
    }
    draw_fullscreen(vao.id());
}

void Pipeline::Impl::bright_pass(const Settings& s, const RenderTarget& scene) {
    const Program& program = this->*bright_program(s);
    bind_target(*ping);
    glBindTextureUnit(0, scene.color_texture());
    program.use();
    program.set("u_Threshold", s.threshold);
    program.set("u_Knee", s.knee); // KNEE only (a location of -1 is ignored)
    draw_fullscreen(vao.id());
}

void Pipeline::Impl::first_downsample(const Settings& s, const RenderTarget& scene) {
    const Program& program = this->*prefilter_program(s);
    bind_target(chain[0]);
    glBindTextureUnit(0, scene.color_texture());
    program.use();
    program.set("u_Threshold", s.threshold);
    program.set("u_Knee", s.knee); // KNEE only
    draw_fullscreen(vao.id());
}

Result<std::pair<const RenderTarget*, int>> Pipeline::Impl::bloom(const Settings& s,
                                                                  const RenderTarget& scene) {
    const std::pair<const RenderTarget*, int> none{nullptr, 0};
    if (s.bloom == BloomMode::Off || s.strength == 0.0f) {
        return none;
    }
    if (s.bloom == BloomMode::PingPong) {
        Status ready = ensure_pingpong();
        if (!ready) {
            return ready.error();
        }
        time_begin(render::Pass::Bright);
        bright_pass(s, scene);
        time_end(render::Pass::Bright);
        time_begin(render::Pass::Bloom);
        const RenderTarget* source = &*ping;
        const RenderTarget* target = &*pong;
        for (int pass = 0; pass < s.blur_passes; ++pass) {
            blur_pass(s, *source, *target, pass % 2 == 0);
            std::swap(source, target);
        }
        time_end(render::Pass::Bloom);
        return std::pair{source, 0};
    }
    // Chain.
    const int levels = chain_level_count(width, height, s.chain_levels);
    if (levels == 0) {
        return none; // only an empty image has no level 0
    }
    if (Status ready = ensure_chain(levels); !ready) {
        return ready.error();
    }
    // No full-size pass: the bright pass is part of the quarter-size level 0 (timed as Bright).
    time_begin(render::Pass::Bright);
    first_downsample(s, scene);
    time_end(render::Pass::Bright);
    time_begin(render::Pass::Bloom);
    down.use();
    for (int i = 1; i < levels; ++i) {
        const RenderTarget& source = chain[static_cast<std::size_t>(i - 1)];
        bind_target(chain[static_cast<std::size_t>(i)]);
        glBindTextureUnit(0, source.color_texture());
        down.set("u_InvSource", inverse_size(source.width(), source.height()));
        draw_fullscreen(vao.id());
    }
    // Each level adds its tent-upsampled coarser neighbour: level 0 ends with the sum of all
    // levels, each a wider blur of the same bright image.
    up.use();
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int i = levels - 1; i >= 1; --i) {
        const RenderTarget& source = chain[static_cast<std::size_t>(i)];
        const RenderTarget& target = chain[static_cast<std::size_t>(i - 1)];
        bind_target(target);
        glBindTextureUnit(0, source.color_texture());
        up.set("u_InvTarget", inverse_size(target.width(), target.height()));
        up.set("u_Texel", inverse_size(source.width(), source.height()));
        draw_fullscreen(vao.id());
    }
    glDisable(GL_BLEND);
    time_end(render::Pass::Bloom);
    return std::pair<const RenderTarget*, int>{&chain[0], levels};
}

Status Pipeline::apply(const Settings& settings, const RenderTarget& scene, unsigned destination) {
    set_settings(settings);
    return resolve(scene, destination, scene.width(), scene.height());
}

Status Pipeline::resolve(const RenderTarget& scene, unsigned destination, int width, int height) {
    if (width != scene.width() || height != scene.height()) {
        throw PreconditionError(
            fmt::format("postfx::Pipeline::resolve(): scene is {}x{}, destination {}x{}",
                        scene.width(), scene.height(), width, height));
    }
    Impl& p = *impl_;
    const Settings& s = p.settings;
    p.ensure_size(width, height);
    if (Status ready = p.require_for(s); !ready) {
        return ready;
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    Result<std::pair<const RenderTarget*, int>> bloom = p.bloom(s, scene);
    if (!bloom) {
        return bloom.error();
    }
    const auto [bloom_target, levels] = bloom.value();
    const render::DisplayEncoding encoding = render::display_encoding(s.gamma, destination);
    const Result<const Program*> chosen = p.composite(bloom_target == nullptr ? 0
                                                      : levels > 0            ? 2
                                                                              : 1,
                                                      s, encoding.shader);
    if (!chosen) {
        return chosen.error();
    }
    const Program& program = **chosen;
    p.time_begin(render::Pass::Composite);
    glBindFramebuffer(GL_FRAMEBUFFER, destination);
    glViewport(0, 0, p.width, p.height);
    glBindTextureUnit(0, scene.color_texture());
    program.use();
    if (bloom_target != nullptr) {
        glBindTextureUnit(1, bloom_target->color_texture());
        // The chain's level 0 holds the sum of `levels` blurred copies of the bright image.
        program.set("u_Strength",
                    levels > 0 ? s.strength / static_cast<float>(levels) : s.strength);
    }
    // The chain's level 0 covers 4 x its size in scene texels (up to 3 more than the scene).
    constexpr float f = static_cast<float>(chain_first_factor);
    program.set("u_InvSize", levels > 0
                                 ? inverse_size(bloom_target->width(), bloom_target->height()) / f
                                 : inverse_size(p.width, p.height));
    program.set("u_Exposure", s.exposure);
    if (encoding.shader == 2) {
        program.set("u_InvGamma", 1.0f / s.gamma);
    }
    if (encoding.hardware_srgb) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
    draw_fullscreen(p.vao.id());
    if (encoding.hardware_srgb) {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    p.time_end(render::Pass::Composite);
    glBindVertexArray(0);
    return Ok{};
}

namespace detail {

void run_pass(Pipeline& pipeline, Pass pass, const Settings& s, const RenderTarget& scene) {
    Pipeline::Impl& p = *PipelineAccess::impl(pipeline);
    p.ensure_size(scene.width(), scene.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    auto check = [](const Status& status) {
        if (!status) {
            throw PreconditionError("postfx::detail::run_pass(): " + status.error().describe());
        }
    };
    check(p.ensure_pingpong());
    using I = Pipeline::Impl;
    check(p.require({&I::copy, &I::copy_mrt, I::bright_program(s), &I::blur9, &I::blur5,
                     I::prefilter_program(s)}));
    switch (pass) {
    case Pass::Copy:
        bind_target(*p.ping);
        glBindTextureUnit(0, scene.color_texture());
        p.copy.use();
        draw_fullscreen(p.vao.id());
        break;
    case Pass::BrightPass:
        p.bright_pass(s, scene);
        break;
    case Pass::CopyWithBright: {
        if (!p.mrt) {
            Result<RenderTarget> target = color_target(
                p.width, p.height, "postfx mrt", {ColorFormat::Rgba16F, ColorFormat::Rgba16F});
            check(target ? Status(Ok{}) : Status(target.error()));
            p.mrt = std::move(target).value();
        }
        bind_target(*p.mrt);
        glBindTextureUnit(0, scene.color_texture());
        p.copy_mrt.use();
        p.copy_mrt.set("u_Threshold", s.threshold);
        draw_fullscreen(p.vao.id());
        break;
    }
    case Pass::Blur9:
    case Pass::Blur5: {
        Settings one = s;
        one.linear_taps = pass == Pass::Blur5;
        one.tap_offset = 1.0f;
        p.blur_pass(one, scene, *p.ping, true);
        break;
    }
    case Pass::FirstDownsample:
        check(p.ensure_chain(1));
        p.first_downsample(s, scene);
        break;
    }
    glBindVertexArray(0);
}

} // namespace detail

} // namespace orrery::postfx
