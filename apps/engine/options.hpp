#pragma once
// The engine's command line, parsed once in main.cpp and handed to the mode that runs.
// Each mode lives in its own file (check_mode.cpp, inspect_mode.cpp, headless_mode.cpp,
// window_mode.cpp) and exposes
//   void add_<mode>_options(CLI::App&, Options&);   (declares its flags, with --help text)
//   int run_<mode>(const Options&);                 (0 = success, 2 = bad input)
// main.cpp calls every add_*_options(), picks the selected mode and runs it.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/scene.hpp>
#include <orrery/stage/loaded_scene.hpp>

namespace CLI {
class App;
class Validator;
} // namespace CLI

namespace orrery::engine {

/// Exit status for bad input (a malformed scene, a missing file, a bad argument).
inline constexpr int exit_bad_input = 2;

struct Options {
    std::filesystem::path scene; ///< the XML scene file (positional)
    std::optional<double> time;  ///< --time T: the instant to evaluate, seconds
    bool check = false;          ///< --check
    bool quiet = false;          ///< --quiet: no model-file warnings at load
    bool inspect = false;        ///< --inspect
    std::string pick;            ///< --inspect --pick X,Y; empty = not given
    bool headless = false;       ///< --headless

    // Pictures (--headless and the window).
    int frames = 0;                       ///< --frames N; 0 = not given
    std::optional<long long> first_frame; ///< --headless --first-frame K: frames K..K+N-1
    std::string gl;                       ///< --headless --gl auto|egl|osmesa; empty = ORRERY_GL
    bool no_postfx = false;               ///< --no-postfx: the plain sRGB resolve instead of postfx
    render::Look look = render::Look::Modern; ///< --look modern|course
    postfx::Settings postfx;          ///< --bloom, --exposure, --tonemap, ... (postfx_options.cpp)
    std::filesystem::path output;     ///< --headless -o OUT.png, or a pattern with one %d
    std::string size;                 ///< --headless --size WxH; empty = the scene's window
    double fps = 25.0;                ///< --headless --fps F: frame i is at time + i / F
    bool wireframe = false;           ///< --wireframe
    bool axes = false;                ///< --axes
    bool curves = false;              ///< --curves
    bool normals = false;             ///< --normals
    double explode = 0.0;             ///< --explode K
    std::filesystem::path stats;      ///< --headless --stats FILE.json: per-frame statistics
    std::string stats_clock = "gpu";  ///< --stats-clock gpu|wall: how --stats times the passes
    bool no_culling = false;          ///< --no-culling: draw objects outside the view too
    bool no_lod = false;              ///< --no-lod: full meshes only, no level of detail
    bool pause = false;               ///< window --pause
    bool no_vsync = false;            ///< window --no-vsync
    bool no_menu = false;             ///< window --no-menu
    std::filesystem::path screenshot; ///< window --screenshot FILE (with --frames)
};

/// Prints each error on one line to stderr: `file:line: error: message` when it names a file,
/// `engine: error: message` otherwise. The engine's only error format.
void print_errors(std::span<const Error> errors);
void print_error(const Error& error);
/// An error that belongs to no file, e.g. a bad argument: `engine: error: message`.
int fail(const std::string& message);
/// Prints each warning on one line to stderr: `file:line: warning: message` (what a model file
/// carries that is not drawn: stage::LoadReport::warnings).
void print_warnings(std::span<const Error> warnings);
/// stage::load_scene(), printing the load's warnings (print_warnings()) unless --quiet: the
/// scene loading of --headless, --pick and the window.
[[nodiscard]] Result<stage::LoadedScene> load_scene_warned(const Options& options);

/// A command-line number under the number rule of every Orrery reader
/// (geometry::parse_number(): decimal, one optional sign, finite, within the float range), read
/// in double precision; nullopt when the text breaks the rule.
std::optional<double> parse_cli_number(const std::string& text);

/// A CLI11 check: a number (parse_cli_number()) in [lo, hi], a whole one when `whole`. Its message
/// follows the option's name: `--fps: must be a number in [1e-06, 1000000], got 'nan'`.
CLI::Validator number_check(double lo, double hi, bool whole = false);

void add_check_options(CLI::App& app, Options& options);
int run_check(const Options& options);

void add_inspect_options(CLI::App& app, Options& options);
int run_inspect(const Options& options);
/// --inspect --pick X,Y (pick_mode.cpp; add_inspect_options() declares --pick).
int run_pick(const Options& options);

/// "WxH" with both in [1, 16384] (--size).
[[nodiscard]] Result<std::pair<int, int>> parse_size(const std::string& text);
/// The headless context for a width x height picture: --gl's backend (else ORRERY_GL's), after
/// checking that such a picture fits in memory (--headless and --pick).
[[nodiscard]] Result<render::HeadlessContext> open_context(const Options& options, int width,
                                                           int height);
/// The picture's size: --size when given (parse_size()), else the scene's <window>.
[[nodiscard]] Result<std::pair<int, int>> picture_size(const Options& options,
                                                       const scene::Scene& scene);

void add_headless_options(CLI::App& app, Options& options);
int run_headless(const Options& options);

void add_window_options(CLI::App& app, Options& options);
int run_window(const Options& options);

void add_postfx_options(CLI::App& app, postfx::Settings& settings);

} // namespace orrery::engine
