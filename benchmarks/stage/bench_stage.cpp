// The demo solar system (build/<preset>/scenes/solar_system_procedural.xml: 5 000 instanced
// asteroids, the sun, 8 planets and 10 moons, the teapot comet) drawn whole at 1280 x 720 under
// OSMesa (llvmpipe): what a window frame costs without the buffer swap. Cases:
//   BM_demo_cpu_frame   baseline, CPU only: evaluate the scene at t and build the renderer's
//                       input (5 038 groups), no GL
//   BM_demo_plain       + render + the plain sRGB resolve
//   BM_demo_postfx/0    + render + postfx with bloom off (tone curve and gamma only)
//   BM_demo_postfx/1    + render + postfx ping-pong Gaussian bloom (10 passes)
//   BM_demo_postfx/2    + render + postfx mip-chain bloom (the window's default)
//   BM_demo_sequence    frames to PNG files as `engine --headless --frames N` writes them (the
//                       stage::PngSequence worker thread encodes while the next frame renders)
//   BM_encode_png/L     encode_png() of one demo frame at zlib level L (the level is chosen by
//                       these figures: stage::default_png_level), bytes per frame as a counter
// Each GL case draws one untimed frame first (llvmpipe compiles shaders at their first draw),
// then every iteration draws the frame at a new t and calls glFinish(). Targets, frame buffers
// and the renderer's input are built once and reused. Real (wall) time, since llvmpipe
// rasterises on its own threads; the label records LP_NUM_THREADS. Google Benchmark's CPU
// column counts the calling thread only: the counter process_cpu_ms is the whole process's CPU
// time per iteration (every llvmpipe thread included), which is what to compare between cases.

#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <unistd.h>

#include <orrery/render/headless_context.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/stage/frame_builder.hpp>
#include <orrery/stage/image_file.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/stage/sequence.hpp>

using namespace orrery;

namespace {

constexpr int width = 1280;
constexpr int height = 720;

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "bench_stage: %s\n", message.c_str());
    std::exit(2);
}

std::string threads_label() {
    const char* threads = std::getenv("LP_NUM_THREADS");
    return std::string("LP_NUM_THREADS=") + (threads != nullptr ? threads : "unset");
}

double process_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One context, scene and renderer for the whole run.
struct Demo {
    render::HeadlessContext context;
    stage::LoadedScene loaded;
    std::optional<stage::OffscreenRenderer> renderer;
};

Demo& demo() {
    static std::unique_ptr<Demo> instance = [] {
        auto context = render::HeadlessContext::create(width, height);
        if (!context) {
            fail(context.error().describe());
        }
        // ORRERY_BENCH_SCENE: another scene to time the same way (a variant of the demo, say
        // without its shadows, to see what they cost).
        const char* other = std::getenv("ORRERY_BENCH_SCENE");
        auto loaded = stage::load_scene(other != nullptr ? std::string(other)
                                                         : std::string(ORRERY_DEMO_DIR) +
                                                               "/solar_system_procedural.xml");
        if (!loaded) {
            fail(loaded.error().describe());
        }
        auto d = std::make_unique<Demo>(Demo{std::move(*context), std::move(*loaded), {}});
        auto renderer = stage::OffscreenRenderer::create(d->loaded, width, height);
        if (!renderer) {
            fail(renderer.error().describe());
        }
        d->renderer.emplace(std::move(*renderer));
        return d;
    }();
    return *instance;
}

void draw_frames(benchmark::State& state, const std::optional<postfx::Settings>& post) {
    Demo& d = demo();
    if (auto warm = d.renderer->draw({.time = 0.0, .post = post}); !warm) {
        fail(warm.error().describe());
    }
    glFinish();
    double t = 0.0;
    const double cpu_start = process_cpu_seconds();
    for (auto _ : state) {
        t += 1.0 / 60.0;
        if (auto drawn = d.renderer->draw({.time = t, .post = post}); !drawn) {
            state.SkipWithError(drawn.error().describe().c_str());
            break;
        }
        glFinish();
    }
    state.counters["process_cpu_ms"] =
        1e3 * (process_cpu_seconds() - cpu_start) /
        static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
    const render::RenderStats& stats = d.renderer->stage().stats();
    state.counters["triangles"] = static_cast<double>(stats.triangles);
    state.counters["draw_calls"] = static_cast<double>(stats.mesh_draw_calls);
    state.counters["culled"] = static_cast<double>(stats.objects_culled);
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(threads_label());
}

void BM_demo_cpu_frame(benchmark::State& state) {
    Demo& d = demo();
    scene::Frame frame;
    render::FrameInput input;
    // The stage's texture layers; no GL call is made in the loop.
    const std::vector<int>& layers = d.renderer->stage().texture_layers();
    const scene::EvaluateOptions options{.curves = false,
                                         .aspect = static_cast<float>(width) / height};
    double t = 0.0;
    for (auto _ : state) {
        t += 1.0 / 60.0;
        scene::evaluate_into(d.loaded.scene, t, frame, options);
        stage::build_frame_input(frame, layers, stage::FrameSwitches{}, input);
        benchmark::DoNotOptimize(input.draws.data());
    }
    state.counters["draws"] = static_cast<double>(input.draws.size());
    state.counters["nodes_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(d.loaded.scene.nodes.size()),
        benchmark::Counter::kIsRate);
}

void BM_demo_plain(benchmark::State& state) {
    draw_frames(state, std::nullopt);
}

void BM_demo_postfx(benchmark::State& state) {
    postfx::Settings post;
    post.bloom = static_cast<postfx::BloomMode>(state.range(0));
    draw_frames(state, post);
    state.SetLabel(std::string("bloom ") + std::string(postfx::to_string(post.bloom)) + ", " +
                   threads_label());
}

// A sequence of `frames` frames into PNG files in a temporary folder, as `engine --headless
// --frames N` renders it (render_sequence() into a PngSequence); frames per second as a counter.
void BM_demo_sequence(benchmark::State& state) {
    Demo& d = demo();
    const auto frames = static_cast<long long>(state.range(0));
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("bench_stage_sequence_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    auto pattern = stage::FramePattern::parse((folder / "f_%04d.png").string(), true);
    if (!pattern) {
        fail(pattern.error().describe());
    }
    (void)d.renderer->draw({.time = 0.0}); // shaders compiled outside the timing
    glFinish();
    for (auto _ : state) {
        stage::PngSequence sink(*pattern);
        const stage::Sequence sequence{.frame = {}, .fps = 25.0, .first = 0, .count = frames};
        if (Status done = stage::render_sequence(*d.renderer, sequence, sink); !done) {
            state.SkipWithError(done.error().describe().c_str());
            break;
        }
    }
    std::filesystem::remove_all(folder);
    state.counters["frames_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
    state.SetLabel(threads_label());
}

void BM_encode_png(benchmark::State& state) {
    Demo& d = demo();
    (void)d.renderer->draw({.time = 3.0});
    const render::Image frame = d.renderer->read();
    const int level = static_cast<int>(state.range(0));
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto png = stage::encode_png(frame, level);
        if (!png) {
            state.SkipWithError(png.error().describe().c_str());
            break;
        }
        bytes = png->size();
        benchmark::DoNotOptimize(png->data());
    }
    state.counters["png_bytes"] = static_cast<double>(bytes);
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_demo_cpu_frame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_demo_plain)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_demo_postfx)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_demo_sequence)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_encode_png)->DenseRange(1, 6)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
