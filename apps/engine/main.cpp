// engine: reads a course XML scene and, depending on the mode, checks it, prints it evaluated,
// renders it off-screen to PNG or shows it in a window. This file only parses the command line
// into Options and dispatches; each mode is its own file.
#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace orrery::engine {

void print_error(const Error& e) {
    const std::string where = e.where();
    std::cerr << (where.empty() ? std::string("engine") : where) << ": error: " << e.message
              << '\n';
}

void print_errors(std::span<const Error> errors) {
    for (const Error& e : errors) {
        print_error(e);
    }
}

int fail(const std::string& message) {
    print_error(Error{"", 0, message});
    return exit_bad_input;
}

} // namespace orrery::engine

int main(int argc, char** argv) {
    using namespace orrery::engine;
    Options options;
    CLI::App app{"Orrery engine: reads a scene in the course's XML dialect (docs/scene-format.md) "
                 "and shows it in a window, checks it (--check), prints it evaluated at an "
                 "instant (--inspect) or renders it off-screen to PNG (--headless).\n"
                 "Exit status: 0 on success, 2 on a bad scene, a missing file or a bad argument.",
                 "engine"};
    app.add_option("scene", options.scene, "The XML scene file")->required();
    app.add_option("--time", options.time,
                   "The instant to evaluate, in seconds (default 0): --inspect's instant, "
                   "--headless's first frame, the window's start time")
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
    add_headless_options(app, options);
    add_window_options(app, options);
    add_postfx_options(app, options.postfx);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {
            return app.exit(e); // --help
        }
        // One line in the engine's own format, instead of CLI11's two.
        return fail(std::string(e.what()) + " (see engine --help)");
    }

    if (options.check + options.inspect + options.headless > 1) {
        return fail("choose one mode: --check, --inspect or --headless (none: the window)");
    }
    if (options.check) {
        if (options.time) {
            return fail("--time has no meaning with --check");
        }
        return run_check(options);
    }
    if (!options.pick.empty() && !options.inspect) {
        return fail("--pick needs --inspect");
    }
    if (options.inspect) {
        return run_inspect(options);
    }
    if (options.headless) {
        return run_headless(options);
    }
    return run_window(options);
}
