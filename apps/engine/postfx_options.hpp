#pragma once
// The post-processing flags of engine --headless (--bloom, --exposure, --tonemap, ...), parsed
// into a postfx::Settings whose defaults they keep (postfx::Settings{}: docs/postfx.md). Built
// only with the postfx library (ORRERY_ENGINE_POSTFX); --no-postfx (headless_mode.cpp) skips it
// for the plain sRGB resolve.

#include <orrery/postfx/settings.hpp>

namespace CLI {
class App;
}

namespace orrery::engine {

/// Declares the flags on `app`, their help showing the values in `settings` as defaults; parsing
/// writes into `settings` (which must outlive parsing).
/// Bad values are CLI parse errors naming the flag (the engine exits with status 2).
void add_postfx_options(CLI::App& app, postfx::Settings& settings);

} // namespace orrery::engine
