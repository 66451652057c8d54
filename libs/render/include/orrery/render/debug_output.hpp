#pragma once
// OpenGL debug output (GL 4.3 core, KHR_debug): the driver's own report of every GL error, routed
// to stderr and kept, so a wrong GL call is loud where it happens instead of a black picture later.
// Every context Orrery creates (HeadlessContext, the viewer's window) turns it on when
// gl_debug_default() says so: in every build configuration except Release (the dev, asan and ci
// presets). The GL tests fail when any error message arrived during a test.

#include <string>
#include <vector>

namespace orrery::render {

/// Whether this build turns debug output on for the contexts it creates (true unless the library
/// was compiled as Release).
[[nodiscard]] bool gl_debug_default() noexcept;

/// Installs the debug message callback on the current context and enables synchronous debug
/// output, so a message arrives inside the offending call. Messages of type error or undefined
/// behaviour are printed to stderr as `render: GL error: ...` and kept for take_gl_errors(); the
/// rest (performance hints, notifications) are dropped, and so are the shader compiler's messages
/// (a shader that does not compile is an Error of Program::compile(), with its file and line).
/// Needs a current GL 4.3+ context.
void enable_gl_debug_output();

/// The error messages received since the last call, oldest first; clears them.
[[nodiscard]] std::vector<std::string> take_gl_errors();

} // namespace orrery::render
