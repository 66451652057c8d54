#pragma once
// Running a program from a test: its exit status, stdout and stderr, with a time limit, no shell
// in between (arguments are passed as they are) and an environment of the test's choosing.

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace orrery::testing {

struct RunOptions {
    /// Variables to set in the child (added to, or replacing, the test's environment).
    std::vector<std::pair<std::string, std::string>> set_env;
    /// Variables to remove from the child's environment.
    std::vector<std::string> unset_env;
    /// Fed to the child's stdin (then closed).
    std::string input;
    /// The child's working folder; empty: the test's.
    std::filesystem::path cwd;
    /// After this the child is killed (SIGKILL) and the run counts as timed out.
    std::chrono::milliseconds timeout{std::chrono::minutes(5)};
};

struct RunResult {
    int status = -1;        ///< exit status; -1 when killed by a signal or not started
    int signal = 0;         ///< the signal that ended it, 0 when it exited
    bool timed_out = false; ///< killed after RunOptions::timeout
    std::string out;        ///< everything written to stdout
    std::string err;        ///< everything written to stderr
    /// Number of lines on stderr.
    [[nodiscard]] std::size_t err_lines() const;
};

/// How many times `what` occurs in `text` (a program's output), overlapping occurrences counted.
[[nodiscard]] std::size_t occurrences(const std::string& text, const std::string& what);

/// Runs argv[0] (a path, or a name looked up in PATH) with argv[1...].
RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options = {});

} // namespace orrery::testing
