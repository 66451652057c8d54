// engine SCENE --headless -o OUT.png [--size WxH] [--time T] [--frames N --fps F] [debug views]:
// renders the scene off-screen (OSMesa) to PNG files, through the same scene bridge as the window
// (scene_bridge.hpp), so both show the same picture of the same instant. Everything that can fail
// on bad input (the scene, its models and textures, the arguments, the output folder) is checked
// before the first frame is rendered; each PNG is written to a temporary file and renamed, so no
// partial PNG is ever left behind.
#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>

#include "scene_bridge.hpp"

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

// The output pattern for a sequence must hold exactly one integer conversion such as %d or %04d
// (and %% for a literal percent sign); a single frame takes the path literally.
Result<std::string> check_pattern(const std::string& pattern) {
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            continue;
        }
        ++i;
        if (i < pattern.size() && pattern[i] == '%') {
            continue;
        }
        while (i < pattern.size() && pattern[i] >= '0' && pattern[i] <= '9') {
            ++i;
        }
        if (i >= pattern.size() || pattern[i] != 'd') {
            return Error{"", 0,
                         "-o: a sequence needs exactly one %d (e.g. out_%04d.png), and only "
                         "%d or %0Nd conversions; got '" +
                             pattern + "'"};
        }
        ++conversions;
    }
    if (conversions != 1) {
        return Error{"", 0,
                     "-o: a sequence of frames needs exactly one %d in the file name (e.g. "
                     "out_%04d.png), got '" +
                         pattern + "'"};
    }
    return pattern;
}

std::string frame_path(const std::string& pattern, int index, bool sequence) {
    if (!sequence) {
        return pattern;
    }
    const int length = std::snprintf(nullptr, 0, pattern.c_str(), index);
    std::string out(static_cast<std::size_t>(length) + 1, '\0');
    std::snprintf(out.data(), out.size(), pattern.c_str(), index);
    out.pop_back();
    return out;
}

// The window mode's --frames and --no-postfx when it declared them (read after parsing).
CLI::Option* frames_option = nullptr;
CLI::Option* no_postfx_option = nullptr;

void print_error(const Error& error) {
    print_errors(std::span<const Error>(&error, 1));
}

void progress(int done, int total) {
    constexpr int width = 30;
    const int filled = done * width / total;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << '/'
              << total << " frames" << (done == total ? "\n" : "") << std::flush;
}

} // namespace

void add_headless_options(CLI::App& app, Options& options) {
    app.add_flag("--headless", options.headless,
                 "Render off-screen (OSMesa) to PNG: one frame at --time, or --frames N");
    app.add_option("-o,--output", options.output,
                   "Output PNG; with --frames N > 1 a pattern with one %d, e.g. 'out_%04d.png' "
                   "(frame index from 0)");
    app.add_option("--size", options.size,
                   "Image size WIDTHxHEIGHT (default: the scene's <window>, 512x512 without one)");
    const std::string frames_help =
        "Headless: number of frames to render (default 1); window: render N frames, then exit";
    if (CLI::Option* shared = app.get_option_no_throw("--frames")) {
        // The window mode declared --frames already (bound to its own options): document it for
        // both and copy its value for --headless once parsing is done (below).
        shared->description(frames_help)->group("Options");
        frames_option = shared;
    } else {
        app.add_option("--frames", options.frames, frames_help)->check(CLI::Range(1, 1000000));
    }
    app.add_option("--fps", options.fps,
                   "Frames per second of a sequence: frame i is at time T + i / F (default 25)")
        ->check(CLI::Range(1e-6, 1e6));
    if (CLI::Option* shared = app.get_option_no_throw("--no-postfx")) {
        shared->description("Plain sRGB output instead of the HDR post-processing (bloom, tone "
                            "mapping): headless, and the window's start setting");
        no_postfx_option = shared;
    } else {
        app.add_flag("--no-postfx", options.no_postfx,
                     "Headless: plain sRGB output instead of the HDR post-processing");
    }
    if (frames_option != nullptr || no_postfx_option != nullptr) {
        app.parse_complete_callback([&options] {
            if (frames_option != nullptr && frames_option->count() > 0) {
                options.frames = frames_option->as<int>();
            }
            if (no_postfx_option != nullptr && no_postfx_option->count() > 0) {
                options.no_postfx = true;
            }
        });
    }
    app.add_flag("--wireframe", options.wireframe, "Draw white wireframes, unlit (as phases 1-3)");
    app.add_flag("--axes", options.axes, "Draw the world axes: X red, Y green, Z blue");
    app.add_flag("--curves", options.curves, "Draw the Catmull-Rom paths as white line loops");
    app.add_flag("--normals", options.normals, "Draw a short line along every vertex normal");
    app.add_option("--explode", options.explode,
                   "Move every triangle K world units along its face normal (0 = off)");
}

int run_headless(const Options& options) {
    if (options.output.empty()) {
        std::cerr << "engine: error: --headless needs -o OUT.png\n";
        return exit_bad_input;
    }
    const bool sequence = options.frames > 1;
    std::string pattern = options.output.string();
    if (sequence) {
        const Result<std::string> checked = check_pattern(pattern);
        if (!checked) {
            print_error(checked.error());
            return exit_bad_input;
        }
    }
    if (!std::isfinite(options.explode)) {
        std::cerr << "engine: error: --explode must be a finite number\n";
        return exit_bad_input;
    }

    Result<LoadedScene> loaded = load_scene_and_models(options.scene);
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
    // The output folder must exist: found now, not after rendering.
    const std::filesystem::path first = frame_path(pattern, 0, sequence);
    const std::filesystem::path folder =
        first.has_parent_path() ? first.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(folder)) {
        print_error({first.string(), 0, "output folder '" + folder.string() + "' does not exist"});
        return exit_bad_input;
    }

    auto context = render::HeadlessContext::create(width, height);
    if (!context) {
        print_error(context.error());
        return exit_bad_input;
    }
    // Shaders, meshes and every texture (a texture that does not decode fails here, named).
    auto gpu = upload_scene(*loaded);
    if (!gpu) {
        print_error(gpu.error());
        return exit_bad_input;
    }
    // The HDR target and its resolve: postfx (bloom, tone mapping) as the window shows it by
    // default, or the plain sRGB resolve with --no-postfx.
    auto presenter = Presenter::create(width, height);
    auto ldr = render::RenderTarget::create(
        {width, height, {render::ColorFormat::Rgba8}, false, false, "resolved"});
    if (!presenter || !ldr) {
        print_error(!presenter ? presenter.error() : ldr.error());
        return exit_bad_input;
    }
#if ORRERY_ENGINE_POSTFX
    const PostProcessing post_settings = options.postfx; // the --bloom, --tonemap, ... flags
#else
    const PostProcessing post_settings{};
#endif
    const PostProcessing* post = options.no_postfx ? nullptr : &post_settings;

    // The scene's own start view (wireframe for an unlit scene, as the window), plus the flags.
    render::ViewOptions view = default_view(s);
    view.wireframe = view.wireframe || options.wireframe;
    view.axes = options.axes;
    view.paths = options.curves;
    view.normals = options.normals;
    view.explode = static_cast<float>(options.explode);

    scene::EvaluateOptions evaluate_options;
    evaluate_options.curves = options.curves;
    scene::Frame frame;
    render::FrameInput input;
    const render::Camera camera = scene_camera(s, width, height);
    const double t0 = options.time.value_or(0.0);
    for (int i = 0; i < options.frames; ++i) {
        const double t = t0 + static_cast<double>(i) / options.fps;
        scene::evaluate_into(s, t, frame, evaluate_options);
        build_frame_input(frame, *gpu, camera, FrameSwitches{}, input);
        const Status drawn = gpu->renderer.render(input, view, presenter->hdr_target());
        if (!drawn) {
            print_error({s.source.string(), 0, drawn.error().describe()});
            return exit_bad_input;
        }
        const Status resolved = presenter->present(post, ldr->framebuffer());
        if (!resolved) {
            print_error(resolved.error());
            return exit_bad_input;
        }
        const std::string path = frame_path(pattern, i, sequence);
        const Status written = render::write_png(ldr->read_rgba8(), path);
        if (!written) {
            if (sequence) {
                std::cerr << '\n';
            }
            print_error(written.error());
            return exit_bad_input;
        }
        if (sequence) {
            progress(i + 1, options.frames);
        }
    }
    return 0;
}

} // namespace orrery::engine
