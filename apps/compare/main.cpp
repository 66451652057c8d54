// orrery-compare OURS THEIRS [--tolerance PX] [--threshold T] [--find-client] [--diff OUT.png]
//                [--json] [--min-f F] [--max-colour C]
// Compares a rendered picture with a reference (a screenshot of another engine, or one of the
// course's) with the conformance metric of <orrery/stage/compare.hpp>: tolerant F-score,
// precision, recall and mean colour difference. Exit status 0 when the thresholds hold, 1 when
// they do not, 2 on bad input (unreadable image, bad argument, sizes that do not fit).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <orrery/stage/compare.hpp>
#include <orrery/stage/image_file.hpp>

namespace {

constexpr int exit_not_met = 1;
constexpr int exit_bad_input = 2;

int fail(const std::string& message) {
    std::cerr << "orrery-compare: error: " << message << '\n';
    return exit_bad_input;
}

// A JSON string literal for a path (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        } else {
            out += c;
        }
    }
    return out + "\"";
}

} // namespace

int main(int argc, char** argv) {
    namespace stage = orrery::stage;
    std::filesystem::path ours_path, theirs_path, diff_path;
    stage::CompareOptions options;
    bool find_client = false;
    bool json = false;
    std::optional<double> min_f, max_colour;
    std::vector<int> at;
    CLI::App app{
        "orrery-compare: compares OURS (a rendered picture) with THEIRS (a reference screenshot) "
        "as docs/CONFORMANCE.md measures it. Foreground = largest channel > THRESHOLD; prints the "
        "tolerant F-score (a foreground pixel counts as matched when the other picture has one "
        "within TOLERANCE px), precision, recall and the mean colour difference (0-255 per "
        "channel) over the reference's foreground.\n"
        "Exit status: 0 when --min-f and --max-colour hold (or none is given), 1 when they do not, "
        "2 on bad input.",
        "orrery-compare"};
    app.set_version_flag("--version", "orrery-compare (Orrery) " ORRERY_VERSION,
                         "Print the version (orrery-compare (Orrery) X.Y.Z) and exit");
    app.add_option("ours", ours_path, "Our picture (PNG, JPEG, ...)")->required();
    app.add_option("theirs", theirs_path,
                   "The reference picture: the same size as ours, or a window capture with "
                   "--find-client")
        ->required();
    app.add_option("--tolerance", options.tolerance,
                   "Matching radius in pixels [" + std::to_string(options.tolerance) + "]")
        ->check(CLI::Range(0, 64));
    app.add_option("--threshold", options.threshold,
                   "Foreground: largest channel above this (0-254) [" +
                       std::to_string(options.threshold) + "]")
        ->check(CLI::Range(0, 254));
    auto* find_flag =
        app.add_flag("--find-client", find_client,
                     "THEIRS is a window capture (title bar, borders, or hand-cropped): find where "
                     "ours lies in it (at most 64 px larger, 4 px smaller)");
    app.add_option("--at", at,
                   "Instead of --find-client: ours' top-left pixel lies at (X, Y) in theirs")
        ->expected(2)
        ->excludes(find_flag);
    app.add_option("--diff", diff_path,
                   "Write 'ours | their client area | difference x4' side by side to this PNG");
    app.add_flag("--json", json, "Print the figures as one JSON object");
    app.add_option("--min-f", min_f, "Fail (exit 1) when F is below this")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--max-colour", max_colour,
                   "Fail (exit 1) when the mean colour difference is above this (0-255)")
        ->check(CLI::Range(0.0, 255.0));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {
            return app.exit(e); // --help
        }
        return fail(std::string(e.what()) + " (see orrery-compare --help)");
    }

    const auto ours = stage::read_image(ours_path);
    if (!ours) {
        return fail(ours.error().describe());
    }
    const auto theirs = stage::read_image(theirs_path);
    if (!theirs) {
        return fail(theirs.error().describe());
    }
    stage::Placement placement{at.empty() ? 0 : at[0], at.empty() ? 0 : at[1]};
    if (find_client) {
        const auto found = stage::find_client_area(*ours, *theirs, options);
        if (!found) {
            return fail(fmt::format("{}: {}", theirs_path.string(), found.error().message));
        }
        placement = *found;
    } else if (at.empty() && (ours->width != theirs->width || ours->height != theirs->height)) {
        return fail(fmt::format("{} is {}x{} but {} is {}x{}: give --find-client for a window "
                                "capture, or --at X Y",
                                ours_path.string(), ours->width, ours->height, theirs_path.string(),
                                theirs->width, theirs->height));
    }
    const stage::Comparison c = stage::compare_pictures(*ours, *theirs, placement, options);
    if (c.compared_width == 0 || c.compared_height == 0) {
        return fail(fmt::format("at ({}, {}) {} does not overlap {}", placement.x, placement.y,
                                ours_path.string(), theirs_path.string()));
    }
    if (!diff_path.empty()) {
        if (auto written =
                stage::write_png(stage::difference_picture(*ours, *theirs, placement), diff_path);
            !written) {
            return fail(written.error().describe());
        }
    }
    const bool f_ok = !min_f || c.f >= *min_f;
    const bool colour_ok = !max_colour || c.colour <= *max_colour;
    if (json) {
        std::cout << fmt::format(
            "{{\"ours\": {}, \"theirs\": {}, \"f\": {:.4f}, \"precision\": {:.4f}, \"recall\": "
            "{:.4f}, \"colour\": {:.2f}, \"ours_foreground\": {}, \"theirs_foreground\": {}, "
            "\"client\": {{\"x\": {}, \"y\": {}, \"width\": {}, \"height\": {}}}, \"tolerance\": "
            "{}, \"threshold\": {}, \"pass\": {}}}\n",
            json_string(ours_path.string()), json_string(theirs_path.string()), c.f, c.precision,
            c.recall, c.colour, c.ours, c.theirs, placement.x, placement.y, c.compared_width,
            c.compared_height, options.tolerance, options.threshold,
            f_ok && colour_ok ? "true" : "false");
    } else {
        std::cout << fmt::format("F {:.3f} (precision {:.3f}, recall {:.3f}), mean colour "
                                 "difference {:.1f}, client area at ({}, {}), {}x{} compared, "
                                 "tolerance {} px\n",
                                 c.f, c.precision, c.recall, c.colour, placement.x, placement.y,
                                 c.compared_width, c.compared_height, options.tolerance);
        if (!f_ok) {
            std::cout << fmt::format("F {:.3f} is below --min-f {}\n", c.f, *min_f);
        }
        if (!colour_ok) {
            std::cout << fmt::format("colour difference {:.1f} is above --max-colour {}\n",
                                     c.colour, *max_colour);
        }
    }
    return f_ok && colour_ok ? 0 : exit_not_met;
}
