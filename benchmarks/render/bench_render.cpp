// Renderer frame time under OSMesa (llvmpipe) at 1280x720, and mesh upload throughput.
// Baseline: BM_Clear (an empty frame: clear + no draws) is what every frame pays anyway.
// Each case renders an untimed warm-up frame first (warm_up()), and calls glFinish() inside the
// timed loop so GPU work is counted. main() fixes glibc's mmap threshold (see there). Targets,
// renderer and input are built once and reused (no per-iteration allocation). The label records
// LP_NUM_THREADS. Real (wall) time: llvmpipe rasterises on its own threads, so CPU time of this
// thread says little.

#include <benchmark/benchmark.h>

#include <glad/gl.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/renderer.hpp>

using namespace orrery;
using namespace orrery::render;

namespace {

constexpr int width = 1280;
constexpr int height = 720;

struct Gl {
    HeadlessContext context;
    Renderer renderer;
    RenderTarget hdr;
    MeshId sphere = 0;
    MeshId small_sphere = 0;
};

Gl& gl() {
    static std::optional<Gl> instance;
    if (!instance) {
        auto context = HeadlessContext::create(width, height);
        if (!context) {
            std::fprintf(stderr, "%s\n", context.error().describe().c_str());
            std::exit(2);
        }
        auto renderer = Renderer::create();
        auto hdr = RenderTarget::create({.width = width,
                                         .height = height,
                                         .colors = {ColorFormat::Rgba16F},
                                         .depth = true,
                                         .label = "hdr"});
        if (!renderer || !hdr) {
            std::fprintf(stderr, "renderer setup failed\n");
            std::exit(2);
        }
        instance.emplace(Gl{std::move(context).value(), std::move(renderer).value(),
                            std::move(hdr).value(), 0, 0});
        // 16 x 12 sphere: 219 vertices, 352 triangles (an asteroid-sized mesh).
        instance->sphere = instance->renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "sphere");
        // 6 x 4 sphere: 35 vertices, 40 triangles (a pebble: the draw's own cost shows).
        instance->small_sphere =
            instance->renderer.add_mesh(geometry::sphere(1.0f, 6, 4), "small sphere");
    }
    return *instance;
}

// Mean and 95 % confidence interval of a sample (Welford's running mean and variance).
class RunningMean {
public:
    void add(double x) {
        ++count_;
        const double delta = x - mean_;
        mean_ += delta / static_cast<double>(count_);
        m2_ += delta * (x - mean_);
    }
    [[nodiscard]] std::int64_t count() const { return count_; }
    [[nodiscard]] double mean() const { return mean_; }
    // Half the width of the two-sided 95 % interval of the mean (Student's t with count - 1
    // degrees of freedom); NaN under two samples.
    [[nodiscard]] double ci95_half_width() const {
        if (count_ < 2) {
            return std::numeric_limits<double>::quiet_NaN();
        }
        // t(0.975, df) for df = 1..30; above 30 the normal's 1.96 is within 4 %.
        static constexpr std::array<double, 30> t = {
            12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
            2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
            2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
        const auto df = static_cast<std::size_t>(count_ - 1);
        const double quantile = df <= t.size() ? t[df - 1] : 1.96;
        const double variance = m2_ / static_cast<double>(count_ - 1);
        return quantile * std::sqrt(variance / static_cast<double>(count_));
    }

private:
    std::int64_t count_ = 0;
    double mean_ = 0.0;
    double m2_ = 0.0;
};

// The untimed frame before a case's timed loop: llvmpipe compiles a shader at its first draw, and
// the renderer grows its buffers to the frame. False (the case skipped) if the frame failed.
bool warm_up(benchmark::State& state, const FrameInput& frame, const ViewOptions& view) {
    if (!gl().renderer.render(frame, view, gl().hdr).ok()) {
        state.SkipWithError("render failed");
        return false;
    }
    glFinish();
    return true;
}

std::string threads_label() {
    const char* threads = std::getenv("LP_NUM_THREADS");
    return std::string("LP_NUM_THREADS=") + (threads ? threads : "unset");
}

// n spheres on a square grid filling the view, one point and one directional light.
FrameInput grid_frame(MeshId mesh, int n) {
    FrameInput frame;
    int side = 1;
    while (side * side < n) {
        ++side;
    }
    const float spacing = 2.5f;
    const float extent = float(side) * spacing;
    frame.camera.view =
        glm::lookAt(glm::vec3(0, 0, extent * 1.1f), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection =
        glm::perspective(glm::radians(60.0f), float(width) / float(height), 0.5f, extent * 4.0f);
    frame.point_lights.push_back({{0, 0, extent}, {}, {1, 0, 0}});
    frame.directional_lights.push_back({{1, 1, 1}, {{0, 0, 0}, glm::vec3(0.3f), {0, 0, 0}}});
    for (int i = 0; i < n; ++i) {
        const glm::vec3 at{(float(i % side) - float(side) / 2.0f) * spacing,
                           (float(i / side) - float(side) / 2.0f) * spacing, 0.0f};
        Material m;
        m.diffuse = {0.3f + 0.7f * float(i % 7) / 7.0f, 0.5f, 0.6f};
        m.specular = glm::vec3(0.4f);
        m.shininess = 16.0f;
        frame.draws.push_back({mesh, glm::translate(glm::mat4(1.0f), at), m});
    }
    return frame;
}

// The timed loop every frame case shares: a warm-up frame, then render() + glFinish() per
// iteration; items = objects drawn. False if the case was skipped (a frame failed).
bool time_frames(benchmark::State& state, const FrameInput& frame, const ViewOptions& view) {
    Gl& g = gl();
    if (!warm_up(state, frame, view)) {
        return false;
    }
    for (auto _ : state) {
        const Status status = g.renderer.render(frame, view, g.hdr);
        benchmark::DoNotOptimize(status.ok());
        glFinish();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frame.draws.size()));
    state.SetLabel(threads_label());
    return true;
}

void render_frames(benchmark::State& state, int objects, bool instancing) {
    ViewOptions view;
    view.instancing = instancing;
    if (time_frames(state, grid_frame(gl().sphere, objects), view)) {
        state.counters["draw_calls"] = double(gl().renderer.stats().mesh_draw_calls);
    }
}

void BM_Clear(benchmark::State& state) {
    render_frames(state, 0, true);
}

void BM_FrameInstanced(benchmark::State& state) {
    render_frames(state, static_cast<int>(state.range(0)), true);
}

void BM_FramePerObject(benchmark::State& state) {
    render_frames(state, static_cast<int>(state.range(0)), false);
}

// Instanced against one draw per object, paired: each iteration renders the same n-object frame
// both ways back to back (glFinish after each), so that machine load hits both alike; the order
// alternates between iterations, so that neither way always runs second (on caches the first
// warmed). Culling is off, so both draw everything. Counters: the mean ms of each way;
// instanced_over_per_object, the ratio of their sums (< 1: instancing pays); and its spread: each
// pair of iterations (one in each order) gives one ratio, and ratio_ci95_low / ratio_ci95_high
// bound the mean of those with 95 % confidence (Student's t over the pairs), ratio_pairs counting
// them. Equal ways give a range around 1, narrowing with the run's length (--benchmark_min_time).
void BM_InstancingRatio(benchmark::State& state) {
    Gl& g = gl();
    const int objects = static_cast<int>(state.range(0));
    const MeshId mesh = state.range(1) != 0 ? g.small_sphere : g.sphere;
    const FrameInput frame = grid_frame(mesh, objects);
    ViewOptions instanced;
    instanced.culling = false;
    ViewOptions per_object = instanced;
    per_object.instancing = false;
    if (!warm_up(state, frame, instanced) || !warm_up(state, frame, per_object)) {
        return;
    }
    using clock = std::chrono::steady_clock;
    const auto timed = [&](const ViewOptions& view) {
        const auto start = clock::now();
        benchmark::DoNotOptimize(g.renderer.render(frame, view, g.hdr).ok());
        glFinish();
        return std::chrono::duration<double>(clock::now() - start).count();
    };
    double instanced_s = 0.0;
    double per_object_s = 0.0;
    double pair_instanced_s = 0.0;
    double pair_per_object_s = 0.0;
    RunningMean pair_ratios;
    bool instanced_first = true;
    for (auto _ : state) {
        double a = 0.0;
        double b = 0.0;
        if (instanced_first) {
            a = timed(instanced);
            b = timed(per_object);
        } else {
            b = timed(per_object);
            a = timed(instanced);
        }
        instanced_s += a;
        per_object_s += b;
        pair_instanced_s += a;
        pair_per_object_s += b;
        if (!instanced_first) { // a pair complete: one iteration in each order
            pair_ratios.add(pair_instanced_s / pair_per_object_s);
            pair_instanced_s = 0.0;
            pair_per_object_s = 0.0;
        }
        instanced_first = !instanced_first;
    }
    const auto n = static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
    state.counters["instanced_ms"] = 1e3 * instanced_s / n;
    state.counters["per_object_ms"] = 1e3 * per_object_s / n;
    state.counters["instanced_over_per_object"] =
        per_object_s > 0.0 ? instanced_s / per_object_s : 0.0;
    const double half = pair_ratios.ci95_half_width();
    state.counters["ratio_pairs"] = static_cast<double>(pair_ratios.count());
    state.counters["ratio_ci95_low"] = pair_ratios.mean() - half;
    state.counters["ratio_ci95_high"] = pair_ratios.mean() + half;
    state.SetLabel(threads_label());
}

// The grid as the engine draws it: instanced, with level of detail on (ViewOptions::lod, on in
// stage::default_view()): at 10 000 objects a sphere is about 12 pixels across at 720p and is
// drawn as a sphere impostor (one point), at 1 to 1 000 objects as the full mesh. Counters:
// triangles drawn, lod_objects, lod_triangles_saved, impostors. Compare with
// BM_FrameInstanced/N (the same frame with full meshes).
void BM_FrameLod(benchmark::State& state) {
    ViewOptions view;
    view.lod = true;
    if (!time_frames(state, grid_frame(gl().sphere, static_cast<int>(state.range(0))), view)) {
        return;
    }
    const RenderStats& stats = gl().renderer.stats();
    state.counters["triangles"] = double(stats.triangles);
    state.counters["lod_objects"] = double(stats.lod_objects);
    state.counters["lod_triangles_saved"] = double(stats.lod_triangles_saved);
    state.counters["impostors"] = double(stats.impostors);
}

// The cost of one shadow-casting light: the 1 000-sphere grid with its two lights unshadowed
// (argument 0, the baseline), then with one light casting shadows: 1 the directional light (one
// 2048^2 map), 2 a spot light added above the grid (one 2048^2 map), 3 the point light (a cube of
// six 1024^2 faces). The difference to argument 0 is the price of that light.
void BM_FrameShadows(benchmark::State& state) {
    Gl& g = gl();
    FrameInput frame = grid_frame(g.sphere, 1000);
    const auto kind = state.range(0);
    SpotLight spot;
    spot.position = {0.0f, 0.0f, 60.0f};
    spot.direction = {0.0f, 0.0f, -1.0f};
    spot.inner_cutoff = 30.0f;
    spot.outer_cutoff = 40.0f;
    spot.colors.diffuse = glm::vec3(0.0f); // lights nothing: only its shadow pass costs
    if (kind == 1) {
        frame.directional_lights[0].shadows = true;
    } else if (kind == 2) {
        spot.shadows = true;
        frame.spot_lights.push_back(spot);
    } else if (kind == 3) {
        frame.point_lights[0].shadows = true;
    }
    if (time_frames(state, frame, {})) {
        state.counters["shadow_maps"] = double(g.renderer.stats().shadow_maps);
    }
}

// Mesh upload: an N x N sphere (N = 16, 64, 256: 287, 4 223, 66 047 vertices) per iteration; the
// MeshData is built once, the GPU mesh is destroyed at the end of each iteration (the name is
// reused).
void BM_UploadMesh(benchmark::State& state) {
    (void)gl();
    const auto slices = static_cast<std::uint32_t>(state.range(0));
    const geometry::MeshData mesh = geometry::sphere(1.0f, slices, slices);
    for (auto _ : state) {
        GpuMesh gpu = upload_mesh(mesh, "bench");
        glFinish();
        benchmark::DoNotOptimize(gpu.vertex_array());
    }
    const auto bytes = mesh.vertex_count() * sizeof(GpuVertex) + mesh.indices.size() * 4;
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.vertex_count()));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
    state.SetLabel(threads_label());
}

} // namespace

BENCHMARK(BM_Clear)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameInstanced)
    ->Arg(1)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FramePerObject)
    ->Arg(1)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_InstancingRatio)
    ->ArgsProduct({{1, 100, 1000, 10000}, {0, 1}})
    ->ArgNames({"", "small"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FrameLod)
    ->Arg(1)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FrameShadows)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UploadMesh)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond)->UseRealTime();

// glibc serves a block above its mmap threshold with mmap() and unmaps it at free(), and raises
// the threshold to the size of the largest such block freed (up to 32 MiB). llvmpipe allocates
// and frees large blocks in every frame of a big scene, so until something has raised the
// threshold, each of those frames faults its memory in afresh: the 10 000-sphere frame took
// 770 ms against 216 ms (perf: a third of the samples in the kernel's page faults) in the first
// case of a process, and in every later case only because the first case's frees had raised it.
// A long-running engine has raised it while loading (the same frame measures the same there
// with this setting or without); fixing it here makes every case measure that steady state,
// whatever ran before it.
int main(int argc, char** argv) {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
