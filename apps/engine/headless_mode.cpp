// engine SCENE --headless -o OUT.png [--size WxH] [--time T] [--frames N --fps F] [debug views]:
// renders the scene off-screen (OSMesa) to PNG files through stage::OffscreenRenderer, the same
// Stage the window draws with, so both show the same picture of the same instant. Everything that
// can fail on bad input (the scene, its models and textures, the arguments, the output folders)
// is checked before the first frame is rendered; each PNG is written to a temporary file and
// renamed, so no partial PNG is ever left behind.
#include "options.hpp"

#include <cmath>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/stage/sequence.hpp>

namespace orrery::engine {

namespace {

// "WxH" with both in [1, 16384].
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

void progress(long long done, long long total) {
    constexpr long long width = 30;
    const long long filled = done * width / total;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << '/'
              << total << " frames" << (done == total ? "\n" : "") << std::flush;
}

} // namespace

void add_headless_options(CLI::App& app, Options& options) {
    app.add_flag("--headless", options.headless,
                 "Render off-screen (OSMesa) to PNG: one frame at --time, or --frames N");
    app.add_option("-o,--output", options.output,
                   "Headless: output PNG; with --frames N > 1 a pattern with one %d or %0Nd, "
                   "e.g. 'out_%04d.png' (frame index from 0)");
    app.add_option("--size", options.size,
                   "Headless: image size WIDTHxHEIGHT (default: the scene's <window>, 512x512 "
                   "without one)");
    app.add_option("--frames", options.frames,
                   "Headless: the number of frames to render (default 1). Window: stop after N "
                   "frames, the scene time advancing exactly 1/60 s a frame")
        ->check(CLI::Range(1, 1000000));
    app.add_option("--fps", options.fps,
                   "Headless: frames per second of a sequence: frame i is at time T + i / F "
                   "(default 25)")
        ->check(CLI::Range(1e-6, 1e6));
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
           "course's fixed-function OpenGL: lit per vertex, colours as the file gives them, no "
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
                   "Headless: move every triangle K world units along its face normal (0 = off)");
}

int run_headless(const Options& options) {
    if (options.output.empty()) {
        return fail("--headless needs -o OUT.png");
    }
    if (!std::isfinite(options.explode)) {
        return fail("--explode must be a finite number");
    }
    const long long frames = options.frames > 0 ? options.frames : 1;
    const Result<stage::FramePattern> pattern =
        stage::FramePattern::parse(options.output.string(), frames > 1);
    if (!pattern) {
        print_error(pattern.error());
        return exit_bad_input;
    }
    Result<stage::LoadedScene> loaded = stage::load_scene(options.scene);
    if (!loaded) {
        print_error(loaded.error());
        return exit_bad_input;
    }
    const scene::Scene& s = loaded->scene;
    int width = s.window.width;
    int height = s.window.height;
    if (!options.size.empty()) {
        const auto size = parse_size(options.size);
        if (!size) {
            print_error(size.error());
            return exit_bad_input;
        }
        width = size->first;
        height = size->second;
    }
    // Every output folder must exist: found now, not after rendering.
    if (Status folders = pattern->check_folders(0, frames); !folders) {
        print_error(folders.error());
        return exit_bad_input;
    }

    auto context = render::HeadlessContext::create(width, height);
    if (!context) {
        print_error(context.error());
        return exit_bad_input;
    }
    auto renderer = stage::OffscreenRenderer::create(*loaded, width, height);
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
    view.look = options.look;

    stage::PngSequence sink(*pattern);
    const stage::Sequence sequence{
        .frame = {.view = view,
                  .post = options.no_postfx ? std::nullopt : std::optional(options.postfx)},
        .start_time = options.time.value_or(0.0),
        .fps = options.fps,
        .first = 0,
        .count = frames,
        .progress = frames > 1 ? progress : std::function<void(long long, long long)>{}};
    if (Status done = stage::render_sequence(*renderer, sequence, sink); !done) {
        if (frames > 1) {
            std::cerr << '\n';
        }
        print_error(done.error());
        return exit_bad_input;
    }
    return 0;
}

} // namespace orrery::engine
