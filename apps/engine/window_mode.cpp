// engine SCENE (no mode flag): the interactive window, viewer::Viewer. See docs/engine.md for the
// keys and the menu.
#include "options.hpp"

#include <functional>
#include <span>

#include <CLI/CLI.hpp>

#include <orrery/viewer/viewer.hpp>

namespace orrery::engine {

void add_window_options(CLI::App& app, Options& options) {
    app.add_flag("--pause", options.pause, "Window: start with the time stopped (P toggles)");
    app.add_flag("--no-vsync", options.no_vsync, "Window: do not wait for the display's refresh");
    app.add_flag("--no-menu", options.no_menu, "Window: start with the menu hidden (F1 shows it)");
    app.add_option("--screenshot", options.screenshot,
                   "Window: with --frames N, write frame N as shown (menu included) to this PNG, "
                   "then exit");
}

int run_window(const Options& options) {
    if (!options.screenshot.empty() && options.frames == 0) {
        return fail("--screenshot needs --frames N (the frame to take)");
    }
    const viewer::ViewerOptions viewer_options{
        .start_time = options.time.value_or(0.0),
        .paused = options.pause,
        .vsync = !options.no_vsync,
        .menu = !options.no_menu,
        .post = options.no_postfx ? std::nullopt : std::optional(options.postfx),
        .look = options.look,
        .frames = options.frames,
        .screenshot = options.screenshot,
        .on_warnings = options.quiet ? std::function<void(std::span<const Error>)>()
                                     : [](std::span<const Error> w) { print_warnings(w); }};
    auto viewer = viewer::Viewer::open(options.scene, viewer_options);
    if (!viewer) {
        print_error(viewer.error());
        return exit_bad_input;
    }
    if (Status done = viewer->run(); !done) {
        print_error(done.error());
        return exit_bad_input;
    }
    return 0;
}

} // namespace orrery::engine
