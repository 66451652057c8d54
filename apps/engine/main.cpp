// engine: reads a course XML scene and, depending on the mode, checks it or prints it evaluated.
// This file only parses the command line into Options and dispatches; each mode is its own file.
#include "options.hpp"

#include <cmath>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#if ORRERY_ENGINE_WINDOW
#include "window_mode.hpp"
#endif

namespace orrery::engine {

void print_errors(std::span<const Error> errors) {
    for (const Error& e : errors) {
        std::string where = e.file;
        if (!where.empty() && e.line > 0) {
            where += ':' + std::to_string(e.line);
        }
        std::cerr << (where.empty() ? "" : where + ": ") << "error: " << e.message << '\n';
    }
}

} // namespace orrery::engine

int main(int argc, char** argv) {
    using namespace orrery::engine;
    Options options;
    CLI::App app{"Orrery engine: reads a scene in the course's XML dialect (docs/scene-format.md) "
                 "and checks it or prints it evaluated at an instant"
#ifdef ORRERY_ENGINE_HEADLESS
                 ", or renders it off-screen to PNG (--headless)"
#endif
                 ".\n"
                 "Exit status: 0 on success, 2 on a bad scene, a missing file or a bad argument.",
                 "engine"};
    app.add_option("scene", options.scene, "The XML scene file")->required();
    app.add_option("--time", options.time,
                   "The instant to evaluate, in seconds (default 0); used by --inspect, the "
                   "window (its start time)"
#ifdef ORRERY_ENGINE_HEADLESS
                   " and --headless (the first frame's time)"
#endif
                   )
        ->check([](const std::string& text) -> std::string {
            try {
                std::size_t used = 0;
                const double t = std::stod(text, &used);
                if (used != text.size() || !std::isfinite(t)) {
                    return "--time must be a finite number of seconds, got '" + text + "'";
                }
            } catch (const std::exception&) {
                return "--time must be a finite number of seconds, got '" + text + "'";
            }
            return {};
        });
    add_check_options(app, options);
    add_inspect_options(app, options);
#if ORRERY_ENGINE_WINDOW
    WindowOptions window_options; // no mode flag: the interactive window (window_mode.cpp)
    add_window_options(app, window_options);
#endif
#ifdef ORRERY_ENGINE_HEADLESS
    add_headless_options(app, options); // after the window's: it shares --frames
#if ORRERY_ENGINE_POSTFX
    add_postfx_options(app, options.postfx);
#endif
#endif

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : exit_bad_input;
    }

#ifdef ORRERY_ENGINE_HEADLESS
    if (options.headless) {
        if (options.check || options.inspect) {
            std::cerr << "engine: error: choose one mode: --check, --inspect or --headless\n";
            return exit_bad_input;
        }
        return run_headless(options);
    }
#endif
#if ORRERY_ENGINE_WINDOW
    if (!options.check && !options.inspect) {
#if ORRERY_ENGINE_POSTFX
        // The window starts with the post-processing the flags ask for, as --headless uses.
        return run_window(options.scene, options.time, window_options, &options.postfx);
#else
        return run_window(options.scene, options.time, window_options);
#endif
    }
#endif
    if (options.check + options.inspect != 1) {
        std::cerr << "engine: error: choose one mode: --check or --inspect (see --help)\n";
        return exit_bad_input;
    }
    if (options.check) {
        if (options.time) {
            std::cerr << "engine: error: --time has no meaning with --check\n";
            return exit_bad_input;
        }
        return run_check(options);
    }
    return run_inspect(options);
}
