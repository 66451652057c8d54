#pragma once
// The table-driven hostile-input tests of the engine (issue 12): each row is an input (the files
// of a scratch folder and a command line), the exit status, patterns the messages must hold, and
// what must not be left behind. Every failing row is also held to the error format: each stderr
// line `file:line: error: ...` or `engine: error: ...`, short, printable (input is escaped and
// clipped), and the run ends in time (a hang is a failure, not a wait).

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <orrery/geometry/input_text.hpp>

#include <orrery/testing/run.hpp>

namespace orrery::hostile {

namespace fs = std::filesystem;

struct Row {
    const char* name;              ///< what the row tries, e.g. "a FIFO as the scene"
    std::vector<std::string> args; ///< the engine's arguments; `@` stands for the scratch folder
    int status = 2;                ///< the expected exit status
    std::vector<std::string> err_has = {}; ///< substrings of stderr
    std::size_t max_err_lines = 1;         ///< stderr has at most this many lines
    std::vector<std::string> out_has = {}; ///< substrings of stdout
    std::vector<std::string> absent = {};  ///< files (in the folder) that must not exist after
    /// Run through `/bin/sh -c 'PREFIX exec engine ...'`, e.g. `ulimit -v 4000000;`.
    std::string shell_prefix = {};
};

inline std::string expand(const std::string& arg, const fs::path& dir) {
    std::string out;
    for (const char c : arg) {
        out += c == '@' ? dir.string() : std::string(1, c);
    }
    return out;
}

inline std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        names.insert(fs::relative(entry.path(), dir).string());
    }
    return names;
}

/// The lines of `text` (without their '\n').
inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(text.substr(start, end == std::string::npos ? end : end - start));
        start = end == std::string::npos ? text.size() : end + 1;
    }
    return lines;
}

/// Runs `row` in `dir` and checks everything it promises.
inline void run_row(const std::string& engine, const Row& row, const fs::path& dir) {
    const std::string name = row.name;
    CAPTURE(name);
    std::vector<std::string> argv;
    if (row.shell_prefix.empty()) {
        argv.push_back(engine);
        for (const std::string& a : row.args) {
            argv.push_back(expand(a, dir));
        }
    } else {
        std::string command = row.shell_prefix + " exec '" + engine + "'";
        for (const std::string& a : row.args) {
            command += " '" + expand(a, dir) + "'"; // the rows' arguments hold no quote
        }
        argv = {"/bin/sh", "-c", command};
    }
    const std::set<std::string> before = listing(dir);
    testing::RunOptions options;
    options.timeout = std::chrono::seconds(60);
    options.cwd = dir;
    const testing::RunResult r = testing::run_program(argv, options);
    CAPTURE(r.err.substr(0, 2000));
    CHECK_FALSE(r.timed_out);
    CHECK(r.signal == 0);
    CHECK(r.status == row.status);
    for (const std::string& pattern : row.err_has) {
        CAPTURE(pattern);
        CHECK(r.err.find(expand(pattern, dir)) != std::string::npos);
    }
    for (const std::string& pattern : row.out_has) {
        CAPTURE(pattern);
        CHECK(r.out.find(pattern) != std::string::npos);
    }
    if (row.status != 0) {
        CHECK(r.out.empty()); // no partial JSON, no half report
        CHECK(r.err_lines() <= row.max_err_lines);
        for (const std::string& line : lines_of(r.err)) {
            CAPTURE(line.substr(0, 300));
            CHECK(line.find(": error: ") != std::string::npos);
            CHECK(line.size() < 1000);
            CHECK(geometry::printable(line, line.size() + 1) == line);
        }
    }
    for (const std::string& file : row.absent) {
        CAPTURE(file);
        CHECK_FALSE(fs::exists(fs::symlink_status(dir / expand(file, dir))));
    }
    // Nothing left behind: no temporary, no partial output. (A row that succeeds may write the
    // files it names in out_has; rows here write nothing when they succeed, but --headless ones.)
    if (row.status != 0) {
        CHECK(listing(dir) == before);
    }
}

/// Whether the engine starts under `ulimit -v KIB` (sanitizer builds reserve terabytes of address
/// space and cannot).
inline bool starts_under_ulimit(const std::string& engine, long kib) {
    const testing::RunResult r = testing::run_program(
        {"/bin/sh", "-c", "ulimit -v " + std::to_string(kib) + "; exec '" + engine + "' --help"});
    return r.status == 0;
}

} // namespace orrery::hostile
