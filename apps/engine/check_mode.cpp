// engine SCENE --check: parse the scene, read every model file, read every texture's header.
// Silent with exit 0 when all is well; otherwise one `file:line: error: ...` line per problem.
#include "options.hpp"

#include <algorithm>
#include <vector>

#include <CLI/CLI.hpp>
#include <stb_image.h>

#include <orrery/scene/models.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::engine {

void add_check_options(CLI::App& app, Options& options) {
    app.add_flag("--check", options.check,
                 "Parse the scene, load every model and read every texture's header; print "
                 "nothing and exit 0 if all is well, else one 'file:line: error: ...' line per "
                 "problem and exit 2");
}

int run_check(const Options& options) {
    const scene::LoadReport report = scene::load_scene_report(options.scene);
    if (!report.ok()) {
        print_errors(report.errors);
        return exit_bad_input;
    }
    const scene::Scene& scene = *report.scene;
    std::vector<Error> problems = scene::load_models(scene).errors;
    for (const scene::FileEntry& texture : scene.textures) {
        int width = 0;
        int height = 0;
        int channels = 0;
        if (stbi_info(texture.path.c_str(), &width, &height, &channels) == 0) {
            const char* reason = stbi_failure_reason();
            problems.push_back(Error{scene.source.string(), texture.line,
                                     "texture '" + texture.file + "' (" + texture.path.string() +
                                         ") is not a readable image: " +
                                         (reason != nullptr ? reason : "unknown format")});
        }
    }
    std::stable_sort(problems.begin(), problems.end(),
                     [](const Error& a, const Error& b) { return a.line < b.line; });
    if (!problems.empty()) {
        print_errors(problems);
        return exit_bad_input;
    }
    return 0;
}

} // namespace orrery::engine
