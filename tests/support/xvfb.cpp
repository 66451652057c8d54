#include <orrery/testing/xvfb.hpp>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace orrery::testing {

XvfbServer::XvfbServer(int width, int height) {
    int fds[2] = {-1, -1};
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        why_ = std::string("pipe: ") + std::strerror(errno);
        return;
    }
    const std::string fd = std::to_string(fds[1]);
    const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
    const pid_t pid = ::fork();
    if (pid < 0) {
        why_ = std::string("fork: ") + std::strerror(errno);
        ::close(fds[0]);
        ::close(fds[1]);
        return;
    }
    if (pid == 0) {
        // The write end must survive exec; stdout and stderr go nowhere (Xvfb is chatty).
        ::fcntl(fds[1], F_SETFD, 0);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(),
                 "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(fds[1]);
    // Xvfb writes the display number and a newline once it accepts clients.
    std::string number;
    for (;;) {
        pollfd p{fds[0], POLLIN, 0};
        if (::poll(&p, 1, 20000) <= 0) {
            why_ = "Xvfb did not start within 20 s";
            break;
        }
        char c = 0;
        const ssize_t k = ::read(fds[0], &c, 1);
        if (k <= 0) {
            why_ = "Xvfb exited at once (is the xvfb package installed?)";
            break;
        }
        if (c == '\n') {
            break;
        }
        number += c;
    }
    ::close(fds[0]);
    if (number.empty() || !why_.empty()) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        if (why_.empty()) {
            why_ = "Xvfb reported no display number";
        }
        return;
    }
    pid_ = pid;
    display_ = ":" + number;
}

XvfbServer::~XvfbServer() {
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
}

void XvfbServer::make_default() const {
    ::setenv("DISPLAY", display_.c_str(), 1);
    ::unsetenv("WAYLAND_DISPLAY");
}

} // namespace orrery::testing
