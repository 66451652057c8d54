// engine SCENE --headless -o OUT.png [--size WxH] [--time T] [--frames N --fps F]
// [--first-frame K] [--gl auto|egl|osmesa] [debug views]:
// renders the scene off-screen (EGL or OSMesa) to PNG files, or with -o OUT.mp4 to an H.264 video
// through the ffmpeg program (stage::Mp4Sink), through stage::OffscreenRenderer, the same Stage
// the window draws with, so both show the same picture of the same instant. Everything that can
// fail on bad input (the scene, its models and textures, the arguments, the output folders) is
// checked before the first frame is rendered; each PNG is written to a temporary file and
// renamed, so no partial PNG is ever left behind.
#include "options.hpp"

#include <cmath>
#include <future>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include <orrery/geometry/input_text.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/stage/frame_stats.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/stage/sequence.hpp>
#include <orrery/stage/video.hpp>

namespace orrery::engine {

Result<std::pair<int, int>> parse_size(const std::string& text) {
    const std::size_t x = text.find('x');
    const Error bad{"", 0,
                    "--size must be WIDTHxHEIGHT with both in [1, 16384], got '" + text + "'"};
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) {
        return bad;
    }
    int values[2] = {0, 0};
    const std::string parts[2] = {text.substr(0, x), text.substr(x + 1)};
    for (int i = 0; i < 2; ++i) {
        if (parts[i].find_first_not_of("0123456789") != std::string::npos || parts[i].size() > 5) {
            return bad;
        }
        values[i] = std::stoi(parts[i]);
        if (values[i] < 1 || values[i] > 16384) {
            return bad;
        }
    }
    return std::pair{values[0], values[1]};
}

Result<std::pair<int, int>> picture_size(const Options& options, const scene::Scene& scene) {
    if (options.size.empty()) {
        return std::pair{scene.window.width, scene.window.height};
    }
    return parse_size(options.size);
}

namespace {

// About what one pixel of the picture costs while it is rendered: OSMesa's colour (4 bytes) and
// depth-stencil (4) buffers, the Stage's HDR target (RGBA16F 8 + depth 4), the RGBA8 display
// target (4), the read-back image and its PNG encoding (4 + 4), the bloom levels (about 3), and
// the driver's copies of the targets. An estimate, made so that a size that cannot fit is named as
// such before anything is allocated, instead of failing deep in the driver.
constexpr double bytes_per_pixel = 40.0;

Status check_picture_memory(int width, int height) {
    const double bytes = static_cast<double>(width) * static_cast<double>(height) * bytes_per_pixel;
    const geometry::MemoryBudget budget = geometry::memory_budget();
    if (bytes > budget.bytes) {
        return Error{"", 0,
                     fmt::format("--size {}x{}: rendering a picture that large needs about {:.1f} "
                                 "GiB of memory, more than {}",
                                 width, height, bytes / (1U << 30), budget.why)};
    }
    return Ok{};
}

void progress(long long done, long long total) {
    constexpr long long width = 30;
    const long long filled = done * width / total;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << '/'
              << total << " frames" << (done == total ? "\n" : "") << std::flush;
}

} // namespace

Result<render::HeadlessContext> open_context(const Options& options, int width, int height) {
    Result<render::GlBackend> backend =
        options.gl.empty() ? render::gl_backend_from_environment()
                           : Result<render::GlBackend>(*render::parse_gl_backend(options.gl));
    if (!backend) {
        return backend.error();
    }
    if (Status memory = check_picture_memory(width, height); !memory) {
        return memory.error();
    }
    return render::HeadlessContext::create(width, height, *backend);
}

void add_headless_options(CLI::App& app, Options& options) {
    app.add_flag("--headless", options.headless,
                 "Render off-screen (EGL or OSMesa, see --gl) to PNG: one frame at --time, or "
                 "--frames N");
    app.add_option("-o,--output", options.output,
                   "Headless: output PNG; with --frames N > 1 or --first-frame a pattern with one "
                   "%d or %0Nd, e.g. 'out_%04d.png' (the frame's index in the whole sequence, from "
                   "0); or a video OUT.mp4 of the N frames at --fps (H.264, yuv420p, even sizes "
                   "only; needs the ffmpeg program)");
    app.add_option("--first-frame", options.first_frame,
                   "Headless: render frames K..K+N-1 of the sequence (N from --frames, default 1) "
                   "instead of 0..N-1; frame i is still at time T + i / F and named by its global "
                   "index i, so shards of one sequence never collide (docs/engine.md)")
        ->check(CLI::Range(0LL, 1'000'000'000LL));
    app.add_option(
           "--gl", options.gl,
           "Headless and --pick: the OpenGL context: egl (a GPU through EGL, or Mesa's llvmpipe), "
           "osmesa (Mesa's CPU renderer) or auto (EGL when it gives a 4.5 core context, "
           "else OSMesa). Default: the environment variable ORRERY_GL, else auto")
        ->check(CLI::IsMember({"auto", "egl", "osmesa"}));
    app.add_option("--size", options.size,
                   "Headless and --pick: image size WIDTHxHEIGHT (default: the scene's <window>, "
                   "512x512 without one)");
    app.add_option("--frames", options.frames,
                   "Headless: the number of frames to render (default 1). Window: stop after N "
                   "frames, the scene time advancing exactly 1/60 s a frame")
        ->check(number_check(1, static_cast<double>(stage::max_sequence_frames), true));
    app.add_option("--fps", options.fps,
                   "Headless: frames per second of a sequence: frame i is at time T + i / F "
                   "(default 25)")
        ->check(number_check(1e-6, 1e6));
    app.add_flag("--no-postfx", options.no_postfx,
                 "Plain sRGB output instead of the HDR post-processing (bloom, tone mapping): "
                 "headless, and the window's start setting (its menu switches it)");
    app.add_option_function<std::string>(
           "--look",
           [&options](const std::string& name) {
               options.look = name == "course" ? render::Look::Course : render::Look::Modern;
           },
           "Headless, and the window's start (its menu switches it): modern (per-fragment "
           "lighting in linear light, sRGB output, post-processing; the default) or course (the "
           "course's fixed-function OpenGL: lit per vertex, colours and texels as the file gives "
           "them, textures unmipmapped, `align` by the course's carried rule, no "
           "post-processing; docs/CONFORMANCE.md)")
        ->check(CLI::IsMember({"modern", "course"}));
    app.add_flag("--wireframe", options.wireframe,
                 "Headless: draw white wireframes, unlit (as phases 1-3)");
    app.add_flag("--axes", options.axes, "Headless: draw the world axes: X red, Y green, Z blue");
    app.add_flag("--curves", options.curves,
                 "Headless: draw the Catmull-Rom paths as white line loops");
    app.add_flag("--normals", options.normals,
                 "Headless: draw a short line along every vertex normal");
    app.add_option("--explode", options.explode,
                   "Headless: move every triangle K world units along its face normal (0 = off)")
        ->check(
            number_check(-std::numeric_limits<float>::max(), std::numeric_limits<float>::max()));
    app.add_option("--stats", options.stats,
                   "Headless: write per-frame statistics as JSON to FILE: milliseconds per pass "
                   "(shadow, scene, bright, bloom, composite; see --stats-clock), draw calls, "
                   "objects and triangles drawn, culled and saved by levels of detail, the "
                   "shadow pass's maps and triangles");
    app.add_option("--stats-clock", options.stats_clock,
                   "With --stats: gpu (GL timer queries; under llvmpipe they miss the work it "
                   "defers to a later pass) or wall (the wall clock between glFinish() calls "
                   "around each pass: exact, and the frame a little slower) [gpu]")
        ->check(CLI::IsMember({"gpu", "wall"}));
    app.add_flag("--no-culling", options.no_culling,
                 "Headless: draw every object, also those outside the view frustum (the picture "
                 "is the same; for measuring)");
    app.add_flag("--no-lod", options.no_lod,
                 "Headless: draw every object with its full mesh, not a coarser level of detail "
                 "for objects small on screen (the picture changes by about half a pixel at "
                 "their outlines)");
}

int run_headless(const Options& options) {
    if (options.output.empty()) {
        return fail("--headless needs -o OUT.png");
    }
    if (!std::isfinite(options.explode)) {
        return fail("--explode must be a finite number");
    }
    const long long frames = options.frames > 0 ? options.frames : 1;
    const long long first = options.first_frame.value_or(0);
    const bool video = stage::is_video_path(options.output);
    // A video needs ffmpeg: found before the scene is read, let alone rendered.
    Result<std::filesystem::path> ffmpeg = std::filesystem::path();
    if (video) {
        ffmpeg = stage::find_ffmpeg();
        if (!ffmpeg) {
            print_error(ffmpeg.error());
            return exit_bad_input;
        }
    }
    // A video is one file: its name is literal, frames or not. A PNG shard (--first-frame) is part
    // of a sequence even when it has one frame: its file is named by the frame's global index.
    const Result<stage::FramePattern> pattern = stage::FramePattern::parse(
        options.output.string(), !video && (frames > 1 || options.first_frame.has_value()));
    if (!pattern) {
        print_error(pattern.error());
        return exit_bad_input;
    }
    // With --size the GL context does not depend on the scene: this thread makes it (the driver's
    // start-up) while a worker loads the scene (XML, models, texture decoding: no GL). Errors are
    // still reported in the same order, the scene's first.
    std::future<Result<stage::LoadedScene>> loading =
        std::async(std::launch::async, [&options] { return load_scene_warned(options); });
    std::optional<Result<render::HeadlessContext>> early_context;
    if (!options.size.empty()) {
        if (const Result<std::pair<int, int>> given = parse_size(options.size); given) {
            early_context.emplace(open_context(options, given->first, given->second));
        }
    }
    Result<stage::LoadedScene> loaded = loading.get();
    if (!loaded) {
        print_error(loaded.error());
        return exit_bad_input;
    }
    const scene::Scene& s = loaded->scene;
    const Result<std::pair<int, int>> size = picture_size(options, s);
    if (!size) {
        print_error(size.error());
        return exit_bad_input;
    }
    const int width = size->first;
    const int height = size->second;
    // Every output folder must exist: found now, not after rendering.
    if (Status folders = pattern->check_folders(first, video ? 1 : frames); !folders) {
        print_error(folders.error());
        return exit_bad_input;
    }
    if (!options.stats.empty()) {
        const Result<stage::FramePattern> stats_path =
            stage::FramePattern::parse(options.stats.string(), false);
        Status folder = stats_path ? stats_path->check_folders(0, 1) : Status(stats_path.error());
        if (!folder) {
            print_error(folder.error());
            return exit_bad_input;
        }
    }

    auto context = early_context ? std::move(*early_context) : open_context(options, width, height);
    if (!context) {
        print_error(context.error());
        return exit_bad_input;
    }
    auto renderer = stage::OffscreenRenderer::create(*loaded, width, height,
                                                     {.pass_timing = !options.stats.empty(),
                                                      .pass_clock = options.stats_clock == "wall"
                                                                        ? render::PassClock::Wall
                                                                        : render::PassClock::Gpu});
    if (!renderer) {
        print_error(renderer.error());
        return exit_bad_input;
    }
    // The scene's own start view (wireframe for an unlit scene, as the window), plus the flags.
    render::ViewOptions view = stage::default_view(s);
    view.wireframe = view.wireframe || options.wireframe;
    view.axes = options.axes;
    view.paths = options.curves;
    view.normals = options.normals;
    view.explode = static_cast<float>(options.explode);
    view.culling = !options.no_culling;
    view.lod = view.lod && !options.no_lod;
    view.look = options.look;

    std::unique_ptr<stage::FrameSink> sink;
    if (video) {
        auto mp4 = stage::Mp4Sink::open(*ffmpeg, options.output,
                                        {.width = width, .height = height, .fps = options.fps});
        if (!mp4) {
            print_error(mp4.error());
            return exit_bad_input;
        }
        sink = std::make_unique<stage::Mp4Sink>(std::move(*mp4));
    } else {
        sink = std::make_unique<stage::PngSequence>(*pattern);
    }
    std::vector<stage::FrameStats> stats;
    const auto record = [&](long long index, double time) {
        stage::Stage& st = renderer->stage();
        stats.push_back({index, time, st.pass_timer().wait_frame(), st.stats()});
    };
    const stage::Sequence sequence{
        .frame = {.view = view,
                  .post = options.no_postfx ? std::nullopt : std::optional(options.postfx)},
        .start_time = options.time.value_or(0.0),
        .fps = options.fps,
        .first = first,
        .count = frames,
        .progress = frames > 1 ? progress : std::function<void(long long, long long)>{},
        .after_frame = options.stats.empty() ? std::function<void(long long, double)>{} : record};
    if (Status done = stage::render_sequence(*renderer, sequence, *sink); !done) {
        if (frames > 1) {
            std::cerr << '\n';
        }
        print_error(done.error());
        return exit_bad_input;
    }
    if (!options.stats.empty()) {
        if (Status written = stage::write_frame_stats(options.stats, options.scene.string(), width,
                                                      height, stats);
            !written) {
            print_error(written.error());
            return exit_bad_input;
        }
    }
    return 0;
}

} // namespace orrery::engine
