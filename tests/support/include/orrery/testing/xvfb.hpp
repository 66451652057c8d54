#pragma once
// An X server of the test's own (Debian's xvfb), so window tests need no display and never share
// one: Xvfb picks a free display number itself (-displayfd), so parallel tests cannot collide.

#include <string>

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

} // namespace orrery::testing
