// engine SCENE --check: everything --headless would refuse, without a GL context: the scene, every
// model and every texture read and decoded in full, the renderer's limits. Silent with exit 0 when
// all is well but for warnings about what a model file carries that is not drawn (one
// `file:line: warning: ...` line each, on stderr); otherwise one `file:line: error: ...` line per
// problem.
#include "options.hpp"

#include <CLI/CLI.hpp>

#include <orrery/stage/loaded_scene.hpp>

namespace orrery::engine {

void add_check_options(CLI::App& app, Options& options) {
    app.add_flag("--check", options.check,
                 "Check that the scene will render: parse it, read every model, decode every "
                 "texture and apply the renderer's limits; print nothing (but 'file:line: "
                 "warning: ...' lines about what a model file has that is not drawn) and exit 0 "
                 "if all is well, else one 'file:line: error: ...' line per problem and exit 2");
}

int run_check(const Options& options) {
    const stage::LoadReport report = stage::load_scene_report(options.scene);
    print_warnings(report.warnings);
    if (!report.ok()) {
        print_errors(report.errors);
        return exit_bad_input;
    }
    return 0;
}

} // namespace orrery::engine
