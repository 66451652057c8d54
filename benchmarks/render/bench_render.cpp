// Renderer frame time under OSMesa (llvmpipe) at 1280x720, and mesh upload throughput.
// Baseline: BM_Clear (an empty frame: clear + no draws) is what every frame pays anyway.
// Each case renders one untimed warm-up frame first (llvmpipe compiles shaders at first draw),
// and calls glFinish() inside the timed loop so GPU work is counted. Targets, renderer and input
// are built once and reused (no per-iteration allocation). The label records LP_NUM_THREADS.
// Real (wall) time: llvmpipe rasterises on its own threads, so CPU time of this thread says little.

#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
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
        instance.emplace(
            Gl{std::move(context).value(), std::move(renderer).value(), std::move(hdr).value(), 0});
        // 16 x 12 sphere: 219 vertices, 352 triangles (an asteroid-sized mesh).
        instance->sphere = instance->renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "sphere");
    }
    return *instance;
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

void render_frames(benchmark::State& state, int objects, bool instancing) {
    Gl& g = gl();
    const FrameInput frame = grid_frame(g.sphere, objects);
    ViewOptions view;
    view.instancing = instancing;
    if (!g.renderer.render(frame, view, g.hdr).ok()) { // warm-up
        state.SkipWithError("render failed");
        return;
    }
    glFinish();
    for (auto _ : state) {
        const Status status = g.renderer.render(frame, view, g.hdr);
        benchmark::DoNotOptimize(status.ok());
        glFinish();
    }
    state.SetItemsProcessed(state.iterations() * objects);
    state.counters["draw_calls"] = double(g.renderer.stats().mesh_draw_calls);
    state.SetLabel(threads_label());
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
// both ways back to back (glFinish after each), so machine load and the order of cases (the first
// case of a process measured slower here) hit both alike; the order alternates between
// iterations, so that neither way always runs second (on caches the first warmed). Counters: the
// mean ms of each way and instanced_over_per_object (< 1: instancing pays). Culling is off, so both
// draw everything.
void BM_InstancingRatio(benchmark::State& state) {
    Gl& g = gl();
    const int objects = static_cast<int>(state.range(0));
    const FrameInput frame = grid_frame(g.sphere, objects);
    ViewOptions instanced;
    instanced.culling = false;
    ViewOptions per_object = instanced;
    per_object.instancing = false;
    for (const ViewOptions* view : {&instanced, &per_object}) { // warm-up
        if (!g.renderer.render(frame, *view, g.hdr).ok()) {
            state.SkipWithError("render failed");
            return;
        }
    }
    glFinish();
    using clock = std::chrono::steady_clock;
    double instanced_s = 0.0;
    double per_object_s = 0.0;
    const auto timed = [&](const ViewOptions& view) {
        const auto start = clock::now();
        benchmark::DoNotOptimize(g.renderer.render(frame, view, g.hdr).ok());
        glFinish();
        return std::chrono::duration<double>(clock::now() - start).count();
    };
    bool instanced_first = true;
    for (auto _ : state) {
        if (instanced_first) {
            instanced_s += timed(instanced);
            per_object_s += timed(per_object);
        } else {
            per_object_s += timed(per_object);
            instanced_s += timed(instanced);
        }
        instanced_first = !instanced_first;
    }
    const auto n = static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
    state.counters["instanced_ms"] = 1e3 * instanced_s / n;
    state.counters["per_object_ms"] = 1e3 * per_object_s / n;
    state.counters["instanced_over_per_object"] =
        per_object_s > 0.0 ? instanced_s / per_object_s : 0.0;
    state.SetLabel(threads_label());
}

// The grid as the engine draws it: instanced, with level of detail on (ViewOptions::lod, on in
// stage::default_view()): at 10 000 objects a sphere is about 12 pixels across at 720p and draws
// a coarser level (RendererOptions' chain of the 16 x 12 sphere: 176, 88, ... triangles), at 1
// object the full mesh. Counters: triangles drawn, lod_objects, lod_triangles_saved. Compare
// with BM_FrameInstanced/N (the same frame with full meshes).
void BM_FrameLod(benchmark::State& state) {
    Gl& g = gl();
    const int objects = static_cast<int>(state.range(0));
    const FrameInput frame = grid_frame(g.sphere, objects);
    ViewOptions view;
    view.lod = true;
    if (!g.renderer.render(frame, view, g.hdr).ok()) { // warm-up
        state.SkipWithError("render failed");
        return;
    }
    glFinish();
    for (auto _ : state) {
        const Status status = g.renderer.render(frame, view, g.hdr);
        benchmark::DoNotOptimize(status.ok());
        glFinish();
    }
    state.SetItemsProcessed(state.iterations() * objects);
    const RenderStats& stats = g.renderer.stats();
    state.counters["triangles"] = double(stats.triangles);
    state.counters["lod_objects"] = double(stats.lod_objects);
    state.counters["lod_triangles_saved"] = double(stats.lod_triangles_saved);
    state.counters["impostors"] = double(stats.impostors);
    state.SetLabel(threads_label());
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
    if (!g.renderer.render(frame, {}, g.hdr).ok()) { // warm-up
        state.SkipWithError("render failed");
        return;
    }
    glFinish();
    for (auto _ : state) {
        const Status status = g.renderer.render(frame, {}, g.hdr);
        benchmark::DoNotOptimize(status.ok());
        glFinish();
    }
    state.SetItemsProcessed(state.iterations() * 1000);
    state.counters["shadow_maps"] = double(g.renderer.stats().shadow_maps);
    state.SetLabel(threads_label());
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
    ->Arg(1)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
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

BENCHMARK_MAIN();
