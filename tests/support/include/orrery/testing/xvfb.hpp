#pragma once
// An X server of the test's own (Debian's xvfb), so window tests need no display and never share
// one: Xvfb picks a free display number itself (-displayfd), so parallel tests cannot collide.

#include <cstdlib>
#include <string>

#include <doctest/doctest.h>

namespace orrery::testing {

class XvfbServer {
public:
    /// Starts `Xvfb -displayfd ... -screen 0 WxHx24 -nolisten tcp` and waits until it accepts
    /// clients. running() is false (and why() says why) when xvfb is not installed or fails.
    explicit XvfbServer(int width = 1280, int height = 1024);
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;

    [[nodiscard]] bool running() const noexcept { return pid_ > 0; }
    [[nodiscard]] const std::string& why() const noexcept { return why_; }
    /// ":N", for DISPLAY.
    [[nodiscard]] const std::string& display() const noexcept { return display_; }
    /// Sets DISPLAY in this process (for in-process window tests) and unsets WAYLAND_DISPLAY.
    void make_default() const;

private:
    int pid_ = -1;
    std::string display_;
    std::string why_;
};

/// For in-process window tests: one X server for the whole test process (ctest runs each case
/// in a process of its own), made the default display, with Mesa kept on llvmpipe
/// (LIBGL_ALWAYS_SOFTWARE). False, with the test's skip message, when it cannot start.
inline bool in_process_display_ready() {
    static const XvfbServer server;
    if (!server.running()) {
        MESSAGE("skipped: no X server for the window: " << server.why());
        return false;
    }
    server.make_default();
    ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    return true;
}

} // namespace orrery::testing
