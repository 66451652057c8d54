#pragma once
// The engine's command line, parsed once in main.cpp and handed to the mode that runs.
// Each mode lives in its own file (check_mode.cpp, inspect_mode.cpp, ...) and exposes
//   void add_<mode>_options(CLI::App&, Options&);   (declares its flags, with --help text)
//   int run_<mode>(const Options&);                 (0 = success, 2 = bad input)
// main.cpp calls every add_*_options(), picks the selected mode and runs it.

#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include <orrery/geometry/result.hpp>
#if ORRERY_ENGINE_POSTFX
#include "postfx_options.hpp"
#endif

namespace CLI {
class App;
}

namespace orrery::engine {

/// Exit status for bad input (a malformed scene, a missing file, a bad argument).
inline constexpr int exit_bad_input = 2;

struct Options {
    std::filesystem::path scene; ///< the XML scene file (positional)
    std::optional<double> time;  ///< --time T: the instant to evaluate, seconds
    bool check = false;          ///< --check
    bool inspect = false;        ///< --inspect

    // --headless (headless_mode.cpp; only in builds with the render library)
    bool headless = false;        ///< --headless
    std::filesystem::path output; ///< -o OUT.png, or a pattern with one %d for --frames
    std::string size;             ///< --size WxH; empty = the scene's window
    int frames = 1;               ///< --frames N
    double fps = 25.0;            ///< --fps F: frame i is at time + i / F
    bool wireframe = false;       ///< --wireframe
    bool axes = false;            ///< --axes
    bool curves = false;          ///< --curves
    bool normals = false;         ///< --normals
    double explode = 0.0;         ///< --explode K
    bool no_postfx = false;       ///< --no-postfx: the plain sRGB resolve instead of postfx
#if ORRERY_ENGINE_POSTFX
    postfx::Settings postfx; ///< --bloom, --exposure, --tonemap, ... (postfx_options.cpp)
#endif
};

/// Prints `file:line: error: message` (or `file: error: message`) to stderr, one line each.
void print_errors(std::span<const Error> errors);

void add_check_options(CLI::App& app, Options& options);
int run_check(const Options& options);

void add_inspect_options(CLI::App& app, Options& options);
int run_inspect(const Options& options);

#ifdef ORRERY_ENGINE_HEADLESS
void add_headless_options(CLI::App& app, Options& options);
int run_headless(const Options& options);
#endif

} // namespace orrery::engine
