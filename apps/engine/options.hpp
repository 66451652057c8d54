#pragma once
// The engine's command line, parsed once in main.cpp and handed to the mode that runs.
// Each mode lives in its own file (check_mode.cpp, inspect_mode.cpp, ...) and exposes
//   void add_<mode>_options(CLI::App&, Options&);   (declares its flags, with --help text)
//   int run_<mode>(const Options&);                 (0 = success, 2 = bad input)
// main.cpp calls every add_*_options(), picks the selected mode and runs it.

#include <filesystem>
#include <optional>
#include <span>

#include <orrery/geometry/result.hpp>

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
};

/// Prints `file:line: error: message` (or `file: error: message`) to stderr, one line each.
void print_errors(std::span<const Error> errors);

void add_check_options(CLI::App& app, Options& options);
int run_check(const Options& options);

void add_inspect_options(CLI::App& app, Options& options);
int run_inspect(const Options& options);

} // namespace orrery::engine
