// engine: reads a course XML scene and, depending on the mode, checks it, prints it evaluated,
// renders it off-screen to PNG or shows it in a window. This file only parses the command line
// into Options and dispatches; each mode is its own file.
#include "options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <orrery/geometry/input_text.hpp>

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

void print_warnings(std::span<const Error> warnings) {
    for (const Error& w : warnings) {
        const std::string where = w.where();
        std::cerr << (where.empty() ? std::string("engine") : where) << ": warning: " << w.message
                  << '\n';
    }
}

Result<stage::LoadedScene> load_scene_warned(const Options& options) {
    std::vector<Error> warnings;
    Result<stage::LoadedScene> loaded = stage::load_scene_with_warnings(options.scene, warnings);
    if (!options.quiet) {
        print_warnings(warnings);
    }
    return loaded;
}

std::optional<double> parse_cli_number(const std::string& text) {
    float checked = 0.0F;
    if (geometry::parse_number(text, checked) != geometry::NumberStatus::Ok) {
        return std::nullopt;
    }
    // The rule says whether it is a number; the value is read in double (a time of 1234.5678 s
    // keeps its digits).
    const std::string_view digits =
        text.front() == '+' ? std::string_view(text).substr(1) : std::string_view(text);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
        return 0.0; // below the smallest double: rounds to zero, as the rule says
    }
    if (ec != std::errc() || ptr != digits.data() + digits.size()) {
        return std::nullopt;
    }
    return value;
}

CLI::Validator number_check(double lo, double hi, bool whole) {
    // Short bounds: 1000000 as it is, the float range as 3.4028235e+38.
    const auto bound = [](double v) {
        return std::abs(v) >= 1e7 ? fmt::format("{:.8g}", v) : fmt::format("{}", v);
    };
    const std::string range = fmt::format("[{}, {}]", bound(lo), bound(hi));
    const std::string kind = whole ? "a whole number" : "a number";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<double> value = parse_cli_number(text);
            if (!value || *value < lo || *value > hi ||
                (whole && (*value != std::floor(*value) ||
                           text.find_first_of(".eE") != std::string::npos))) {
                return fmt::format("must be {} in {}, got {}", kind, range, geometry::quoted(text));
            }
            return {};
        },
        (whole ? "INT in " : "NUMBER in ") + range);
}

} // namespace orrery::engine

namespace {

int run(int argc, char** argv);

} // namespace

int main(int argc, char** argv) {
    // Nothing may end the engine with `terminate called ...`: running out of memory (a huge model,
    // texture or --size) is a message and status 2 like any bad input; another exception is a bug,
    // reported in one line with status 1.
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        return orrery::engine::fail("out of memory (the scene, its models and textures or the "
                                    "picture size need more memory than this process may use; "
                                    "see ulimit -v)");
    } catch (const std::exception& e) {
        orrery::engine::print_error(
            orrery::Error{"", 0, "internal error: " + orrery::geometry::printable(e.what(), 500)});
        return 1;
    }
}

namespace {

int run(int argc, char** argv) {
    using namespace orrery::engine;
    Options options;
    // The number rule's range (the largest float), as for any number in a scene.
    constexpr double max_time = std::numeric_limits<float>::max();
    CLI::App app{"Orrery engine: reads a scene in the course's XML dialect (docs/scene-format.md) "
                 "and shows it in a window, checks it (--check), prints it evaluated at an "
                 "instant (--inspect) or renders it off-screen to PNG (--headless).\n"
                 "Exit status: 0 on success, 2 on a bad scene, a missing file or a bad argument.",
                 "engine"};
    app.set_version_flag("--version", "engine (Orrery) " ORRERY_VERSION,
                         "Print the version (engine (Orrery) X.Y.Z) and exit");
    app.add_option("scene", options.scene, "The XML scene file")->required();
    app.add_option("--time", options.time,
                   "The instant to evaluate, in seconds (default 0): --inspect's instant, "
                   "--headless's first frame, the window's start time")
        ->check(number_check(-max_time, max_time));
    app.add_flag("--quiet", options.quiet,
                 "Do not print the 'file:line: warning: ...' lines about what a model file has "
                 "that is not drawn (printed once at load by --headless, --pick and the window; "
                 "--check prints them always)");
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
        // One line in the engine's own format, instead of CLI11's two; the arguments it quotes
        // escaped and clipped like any input.
        return fail(orrery::geometry::printable(e.what(), 300) + " (see engine --help)");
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
    if (!options.headless && (options.first_frame || !options.gl.empty())) {
        return fail("--first-frame and --gl need --headless");
    }
    if (options.headless) {
        return run_headless(options);
    }
    return run_window(options);
}

} // namespace
