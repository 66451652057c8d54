#include <orrery/testing/run.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace orrery::testing {

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

std::size_t RunResult::err_lines() const {
    return static_cast<std::size_t>(std::count(err.begin(), err.end(), '\n'));
}

namespace {

void close_pipe(int fds[2]) {
    for (int i = 0; i < 2; ++i) {
        if (fds[i] >= 0) {
            ::close(fds[i]);
            fds[i] = -1;
        }
    }
}

} // namespace

RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options) {
    if (argv.empty()) {
        throw std::invalid_argument("testing::run_program(): expected a program");
    }
    // The child's environment, prepared before fork (only async-signal-safe calls after it).
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        const std::string name = entry.substr(0, entry.find('='));
        const bool replaced = std::any_of(options.set_env.begin(), options.set_env.end(),
                                          [&](const auto& kv) { return kv.first == name; }) ||
                              std::find(options.unset_env.begin(), options.unset_env.end(), name) !=
                                  options.unset_env.end();
        if (!replaced) {
            env.push_back(entry);
        }
    }
    for (const auto& [name, value] : options.set_env) {
        env.push_back(name + "=" + value);
    }
    std::vector<char*> envp;
    for (std::string& e : env) {
        envp.push_back(e.data());
    }
    envp.push_back(nullptr);
    std::vector<std::string> args = argv;
    std::vector<char*> argp;
    for (std::string& a : args) {
        argp.push_back(a.data());
    }
    argp.push_back(nullptr);
    const std::string cwd = options.cwd.string();

    int in[2] = {-1, -1};
    int out[2] = {-1, -1};
    int err[2] = {-1, -1};
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 ||
        ::pipe2(err, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("testing::run_program(): pipe: ") +
                                 std::strerror(errno));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        throw std::runtime_error(std::string("testing::run_program(): fork: ") +
                                 std::strerror(errno));
    }
    if (pid == 0) {
        ::dup2(in[0], 0);
        ::dup2(out[1], 1);
        ::dup2(err[1], 2);
        if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
            ::_exit(126);
        }
        environ = envp.data();
        ::execvp(argp[0], argp.data());
        const char message[] = "run_program: cannot execute the program\n";
        (void)!::write(2, message, sizeof message - 1);
        ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    in[0] = out[1] = err[1] = -1;

    RunResult result;
    std::size_t written = 0;
    if (options.input.empty()) {
        close_pipe(in);
    } else {
        ::fcntl(in[1], F_SETFL, O_NONBLOCK);
    }
    const auto deadline = std::chrono::steady_clock::now() + options.timeout;
    char buffer[65536];
    while (out[0] >= 0 || err[0] >= 0) {
        pollfd fds[3];
        nfds_t n = 0;
        if (out[0] >= 0) {
            fds[n++] = {out[0], POLLIN, 0};
        }
        if (err[0] >= 0) {
            fds[n++] = {err[0], POLLIN, 0};
        }
        if (in[1] >= 0) {
            fds[n++] = {in[1], POLLOUT, 0};
        }
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            ::kill(pid, SIGKILL);
            result.timed_out = true;
            break;
        }
        const int ready = ::poll(fds, n, static_cast<int>(std::min<long long>(left.count(), 1000)));
        if (ready < 0 && errno != EINTR) {
            break;
        }
        for (nfds_t i = 0; i < n; ++i) {
            if (fds[i].revents == 0) {
                continue;
            }
            if (fds[i].fd == in[1]) {
                const ssize_t k =
                    ::write(in[1], options.input.data() + written, options.input.size() - written);
                if (k > 0) {
                    written += static_cast<std::size_t>(k);
                }
                if (k < 0 || written == options.input.size()) {
                    close_pipe(in);
                }
                continue;
            }
            const ssize_t k = ::read(fds[i].fd, buffer, sizeof buffer);
            if (k > 0) {
                (fds[i].fd == out[0] ? result.out : result.err).append(buffer, std::size_t(k));
            } else if (k == 0 || (errno != EINTR && errno != EAGAIN)) {
                if (fds[i].fd == out[0]) {
                    ::close(out[0]);
                    out[0] = -1;
                } else {
                    ::close(err[0]);
                    err[0] = -1;
                }
            }
        }
    }
    close_pipe(in);
    close_pipe(out);
    close_pipe(err);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) {
        result.status = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    }
    return result;
}

} // namespace orrery::testing
