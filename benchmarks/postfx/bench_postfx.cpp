// Post-processing passes and whole pipelines under OSMesa (llvmpipe), at 1280x720 and 1920x1080
// (the argument is the height).
// Baseline: BM_Copy, a texelFetch copy of the HDR target, the floor for any full-screen pass.
// Every case reports `x_copy`: its time as a multiple of the copy at the same size, measured
// once per size (100 copies after a warm-up) before the cases run.
// Each case draws one untimed warm-up first (llvmpipe compiles a shader at its first draw) and
// calls glFinish() in every iteration. Targets are created once and reused (no page faults in
// the loop). Real (wall) time: llvmpipe rasterises on its own threads. The label records
// LP_NUM_THREADS.

#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <orrery/postfx/detail/passes.hpp>
#include <orrery/postfx/pipeline.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>

using namespace orrery;
using namespace orrery::postfx;
using detail::Pass;
using detail::run_pass;

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "bench_postfx: %s\n", message.c_str());
    std::exit(2);
}

struct Size {
    Pipeline pipeline;
    render::RenderTarget hdr;    // the scene, RGBA16F, filled once
    render::RenderTarget output; // RGBA8, as a window's back buffer
    double copy_seconds = 0.0;
};

// A space scene's statistics: dark background with a gradient, ~3% bright pixels (a sun and a
// few sparks) above the default threshold.
void fill_scene(const render::RenderTarget& hdr) {
    const int w = hdr.width();
    const int h = hdr.height();
    std::vector<float> rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const float fx = static_cast<float>(x) / static_cast<float>(w);
            const float fy = static_cast<float>(y) / static_cast<float>(h);
            const float dx = fx - 0.3f;
            const float dy = (fy - 0.5f) * static_cast<float>(h) / static_cast<float>(w);
            const bool sun = dx * dx + dy * dy < 0.01f;
            const bool spark = (x * 7919 + y * 104729) % 211 == 0;
            float* p = &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(x)) *
                             4];
            p[0] = sun ? 12.0f : spark ? 4.0f : 0.05f + 0.3f * fx;
            p[1] = sun ? 9.0f : spark ? 4.0f : 0.05f + 0.2f * fy;
            p[2] = sun ? 4.0f : spark ? 5.0f : 0.1f;
            p[3] = 1.0f;
        }
    }
    glTextureSubImage2D(hdr.color_texture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    glFinish();
}

struct Gl {
    render::HeadlessContext context;
    std::map<int, std::unique_ptr<Size>> sizes;
};

Gl& gl() {
    static std::optional<Gl> instance;
    if (!instance) {
        auto context = render::HeadlessContext::create(64, 64);
        if (!context) {
            fail(context.error().describe());
        }
        instance.emplace(Gl{std::move(context).value(), {}});
    }
    return *instance;
}

Size& size_for(int height) {
    Gl& g = gl();
    auto found = g.sizes.find(height);
    if (found != g.sizes.end()) {
        return *found->second;
    }
    const int width = height * 16 / 9;
    auto pipeline = Pipeline::create();
    auto hdr = render::RenderTarget::create({.width = width,
                                             .height = height,
                                             .colors = {render::ColorFormat::Rgba16F},
                                             .depth = false,
                                             .label = "scene"});
    auto output = render::RenderTarget::create({.width = width,
                                                .height = height,
                                                .colors = {render::ColorFormat::Rgba8},
                                                .depth = false,
                                                .linear_filter = false,
                                                .label = "output"});
    if (!pipeline || !hdr || !output) {
        fail("pipeline setup failed at " + std::to_string(width) + "x" + std::to_string(height));
    }
    auto size = std::make_unique<Size>(
        Size{std::move(pipeline).value(), std::move(hdr).value(), std::move(output).value(), 0.0});
    fill_scene(size->hdr);
    const Settings defaults;
    run_pass(size->pipeline, Pass::Copy, defaults, size->hdr); // warm-up
    glFinish();
    constexpr int copies = 100;
    const auto start = Clock::now();
    for (int i = 0; i < copies; ++i) {
        run_pass(size->pipeline, Pass::Copy, defaults, size->hdr);
        glFinish();
    }
    size->copy_seconds = std::chrono::duration<double>(Clock::now() - start).count() / copies;
    return *g.sizes.emplace(height, std::move(size)).first->second;
}

std::string label() {
    const char* threads = std::getenv("LP_NUM_THREADS");
    return std::string("LP_NUM_THREADS=") + (threads ? threads : "unset");
}

template <class Body>
void run(benchmark::State& state, Body&& body) {
    Size& size = size_for(static_cast<int>(state.range(0)));
    body(size); // warm-up: llvmpipe compiles at the first draw
    glFinish();
    const auto start = Clock::now();
    for (auto _ : state) {
        body(size);
        glFinish();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    state.counters["x_copy"] =
        seconds / static_cast<double>(state.iterations()) / size.copy_seconds;
    state.counters["copy_ms"] = size.copy_seconds * 1e3;
    state.SetItemsProcessed(state.iterations() * size.hdr.width() * size.hdr.height());
    state.SetLabel(label());
}

void pass_case(benchmark::State& state, Pass pass) {
    run(state, [pass](Size& size) { run_pass(size.pipeline, pass, Settings{}, size.hdr); });
}

void apply_case(benchmark::State& state, const Settings& settings) {
    run(state, [&settings](Size& size) {
        const Status status = size.pipeline.apply(settings, size.hdr, size.output.framebuffer());
        benchmark::DoNotOptimize(status.ok());
    });
}

Settings pingpong(int passes, bool linear) {
    Settings s;
    s.bloom = BloomMode::PingPong;
    s.blur_passes = passes;
    s.linear_taps = linear;
    return s;
}

Settings chain(int levels) {
    Settings s;
    s.bloom = BloomMode::Chain;
    s.chain_levels = levels;
    return s;
}

Settings off() {
    Settings s;
    s.bloom = BloomMode::Off;
    return s;
}

// Single passes at full size.
void BM_Copy(benchmark::State& state) {
    pass_case(state, Pass::Copy);
}
void BM_CopyWithBright(benchmark::State& state) {
    pass_case(state, Pass::CopyWithBright);
}
void BM_BrightPass(benchmark::State& state) {
    pass_case(state, Pass::BrightPass);
}
void BM_Blur9Tap(benchmark::State& state) {
    pass_case(state, Pass::Blur9);
}
void BM_Blur5Fetch(benchmark::State& state) {
    pass_case(state, Pass::Blur5);
}
// The chain's first level (quarter size): the bright pass fused with a 4x4 average.
void BM_ChainFirstDownsample(benchmark::State& state) {
    pass_case(state, Pass::FirstDownsample);
}

// Whole pipelines: bloom + composite + tone map into RGBA8. Bloom's own cost is the difference
// to BM_Composite (bloom off: the composite alone).
void BM_Composite(benchmark::State& state) {
    apply_case(state, off());
}
void BM_PingPong10x9Tap(benchmark::State& state) {
    apply_case(state, pingpong(10, false));
}
void BM_PingPong10x5Fetch(benchmark::State& state) {
    apply_case(state, pingpong(10, true));
}
void BM_Chain(benchmark::State& state) {
    apply_case(state, chain(static_cast<int>(state.range(1))));
}

// The aim in one robust number: each iteration times the composite alone, the report's 10-pass
// 9-tap ping-pong and the default chain back to back, so load changes on a shared machine hit
// all three alike (and a copy, paired_copy_ms). bloom_ratio = (chain - composite) / (ping-pong -
// composite), aim <= 0.08; chain_x_copy = (chain - composite) / that copy, aim <= 3.
void BM_BloomRatio(benchmark::State& state) {
    Size& size = size_for(static_cast<int>(state.range(0)));
    const Settings settings[3] = {off(), pingpong(10, false), Settings{}};
    double seconds[3] = {0.0, 0.0, 0.0};
    for (const Settings& s : settings) { // warm-up
        (void)size.pipeline.apply(s, size.hdr, size.output.framebuffer());
    }
    run_pass(size.pipeline, Pass::Copy, settings[2], size.hdr); // its target and programs
    glFinish();
    double copy_seconds = 0.0;
    for (auto _ : state) {
        for (int i = 0; i < 3; ++i) {
            const auto start = Clock::now();
            const Status status =
                size.pipeline.apply(settings[i], size.hdr, size.output.framebuffer());
            benchmark::DoNotOptimize(status.ok());
            glFinish();
            seconds[i] += std::chrono::duration<double>(Clock::now() - start).count();
        }
        const auto start = Clock::now();
        run_pass(size.pipeline, Pass::Copy, settings[2], size.hdr);
        glFinish();
        copy_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["composite_ms"] = seconds[0] / n * 1e3;
    state.counters["pingpong_ms"] = seconds[1] / n * 1e3;
    state.counters["chain_ms"] = seconds[2] / n * 1e3;
    state.counters["bloom_ratio"] = (seconds[2] - seconds[0]) / (seconds[1] - seconds[0]);
    state.counters["paired_copy_ms"] = copy_seconds / n * 1e3;
    state.counters["chain_x_copy"] = (seconds[2] - seconds[0]) / copy_seconds;
    state.SetLabel(label());
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(720)->Arg(1080)->UseRealTime();
}
void chain_sizes(benchmark::internal::Benchmark* b) {
    b->Args({720, 5})
        ->Args({1080, 5})
        ->Args({720, 1})
        ->Args({720, 2})
        ->Args({720, 4})
        ->UseRealTime();
}

} // namespace

BENCHMARK(BM_Copy)->Apply(sizes);
BENCHMARK(BM_CopyWithBright)->Apply(sizes);
BENCHMARK(BM_BrightPass)->Apply(sizes);
BENCHMARK(BM_Blur9Tap)->Apply(sizes);
BENCHMARK(BM_Blur5Fetch)->Apply(sizes);
BENCHMARK(BM_ChainFirstDownsample)->Apply(sizes);
BENCHMARK(BM_Composite)->Apply(sizes);
BENCHMARK(BM_PingPong10x9Tap)->Apply(sizes);
BENCHMARK(BM_PingPong10x5Fetch)->Apply(sizes);
BENCHMARK(BM_Chain)->Apply(chain_sizes);
BENCHMARK(BM_BloomRatio)->Apply(sizes)->Iterations(3);

BENCHMARK_MAIN();
