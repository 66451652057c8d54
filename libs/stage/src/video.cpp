#include <orrery/stage/video.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace orrery::stage {

namespace fs = std::filesystem;

Result<fs::path> find_ffmpeg() {
    const char* path = std::getenv("PATH");
    std::string_view dirs = path != nullptr ? path : "";
    while (true) {
        const std::size_t colon = dirs.find(':');
        const std::string_view dir = dirs.substr(0, colon);
        const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / "ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) {
            return candidate;
        }
        if (colon == std::string_view::npos) {
            break;
        }
        dirs.remove_prefix(colon + 1);
    }
    return Error{"", 0,
                 "writing a video needs the 'ffmpeg' program, which is not on PATH: install the "
                 "ffmpeg package (Debian: apt install ffmpeg), or write PNG frames (-o "
                 "out_%04d.png)"};
}

bool is_video_path(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext == ".mp4";
}

struct Mp4Sink::Impl {
    fs::path output;
    fs::path temp; // ffmpeg's output, renamed over `output` by finish()
    fs::path log;  // ffmpeg's stderr
    VideoOptions options;
    pid_t pid = -1;
    int pipe = -1; // our end of the socket ffmpeg reads as stdin
    bool finished = false;

    Error fail(const std::string& what) const { return Error{output.string(), 0, what}; }

    // ffmpeg's last message (its stderr, at most a few lines), for an Error.
    std::string ffmpeg_says() const {
        std::ifstream in(log);
        std::string line;
        std::string last;
        while (std::getline(in, line)) {
            if (!line.empty()) {
                last = line;
            }
        }
        return last.empty() ? std::string() : ": ffmpeg says '" + last.substr(0, 300) + "'";
    }

    // Stops ffmpeg (if running) and removes every file but a finished output.
    void abandon() {
        if (pipe >= 0) {
            ::close(pipe);
            pipe = -1;
        }
        if (pid > 0) {
            ::kill(pid, SIGTERM);
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            pid = -1;
        }
        std::error_code ec;
        fs::remove(temp, ec);
        fs::remove(log, ec);
    }
};

Mp4Sink::Mp4Sink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Mp4Sink::Mp4Sink(Mp4Sink&&) noexcept = default;
Mp4Sink& Mp4Sink::operator=(Mp4Sink&&) noexcept = default;

Mp4Sink::~Mp4Sink() {
    if (impl_ && !impl_->finished) {
        impl_->abandon();
    }
}

Result<Mp4Sink> Mp4Sink::open(const fs::path& ffmpeg, const fs::path& output,
                              const VideoOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->output = output;
    impl->options = options;
    if (options.width < 2 || options.height < 2 || options.width % 2 != 0 ||
        options.height % 2 != 0) {
        return impl->fail(fmt::format("an MP4 video (H.264, yuv420p) needs an even width and "
                                      "height, got {}x{}: choose another --size",
                                      options.width, options.height));
    }
    if (!(options.fps > 0.0) || !std::isfinite(options.fps)) {
        return impl->fail(fmt::format("the frame rate must be > 0, got {}", options.fps));
    }
    const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        return impl->fail("cannot write: the folder " + folder.string() + " does not exist");
    }
    struct stat existing {};
    if (::lstat(output.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        return impl->fail("cannot write: it exists and is not a regular file");
    }
    // A unique temporary name (mkstemp), kept with the .mp4 extension ffmpeg is told anyway.
    std::string temp = (folder / ".orrery-video-XXXXXX").string();
    const int temp_fd = ::mkstemp(temp.data());
    if (temp_fd < 0) {
        return impl->fail(fmt::format("cannot write: {}", std::strerror(errno)));
    }
    ::close(temp_fd);
    impl->temp = temp;
    impl->log = temp + ".log";

    // A socket rather than a pipe: send(MSG_NOSIGNAL) reports ffmpeg's early exit as EPIPE
    // instead of killing this process with SIGPIPE, without touching the process's signals.
    int sockets[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
        impl->abandon();
        return impl->fail(fmt::format("cannot start ffmpeg: {}", std::strerror(errno)));
    }
    const std::string size = fmt::format("{}x{}", options.width, options.height);
    const std::string fps = fmt::format("{}", options.fps);
    const std::string crf = std::to_string(options.crf);
    std::vector<std::string> args = {ffmpeg.string(),
                                     "-hide_banner",
                                     "-loglevel",
                                     "error",
                                     "-y",
                                     "-f",
                                     "rawvideo",
                                     "-pix_fmt",
                                     "rgba",
                                     "-s",
                                     size,
                                     "-r",
                                     fps,
                                     "-i",
                                     "pipe:0",
                                     "-an",
                                     "-c:v",
                                     "libx264",
                                     "-preset",
                                     "medium",
                                     "-crf",
                                     crf,
                                     "-pix_fmt",
                                     "yuv420p",
                                     "-movflags",
                                     "+faststart",
                                     "-f",
                                     "mp4",
                                     temp};
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, impl->log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    pid_t pid = -1;
    const int spawned = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(sockets[1]);
    if (spawned != 0) {
        ::close(sockets[0]);
        impl->abandon();
        return impl->fail(
            fmt::format("cannot start {}: {}", ffmpeg.string(), std::strerror(spawned)));
    }
    impl->pid = pid;
    impl->pipe = sockets[0];
    // Our end is only written: ffmpeg reads to the end of the stream once we shut it.
    ::shutdown(impl->pipe, SHUT_RD);
    return Mp4Sink(std::move(impl));
}

Status Mp4Sink::write(long long index, const render::Image& image) {
    Impl& s = *impl_;
    if (s.pipe < 0) {
        return s.fail("the video is already finished");
    }
    if (image.width != s.options.width || image.height != s.options.height) {
        s.abandon();
        return s.fail(fmt::format("frame {} is {}x{}, the video {}x{}", index, image.width,
                                  image.height, s.options.width, s.options.height));
    }
    const auto* data = reinterpret_cast<const char*>(image.rgba.data());
    std::size_t left = image.rgba.size();
    while (left > 0) {
        const ssize_t n = ::send(s.pipe, data, left, MSG_NOSIGNAL);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int error = errno;
            // Wait for ffmpeg to say why it stopped reading.
            ::close(s.pipe);
            s.pipe = -1;
            int status = 0;
            while (::waitpid(s.pid, &status, 0) < 0 && errno == EINTR) {
            }
            s.pid = -1;
            const std::string says = s.ffmpeg_says();
            s.abandon();
            return s.fail(fmt::format("ffmpeg stopped reading at frame {} ({}){}", index,
                                      std::strerror(error), says));
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    return Ok{};
}

Status Mp4Sink::finish() {
    Impl& s = *impl_;
    if (s.finished) {
        return Ok{};
    }
    ::close(s.pipe);
    s.pipe = -1;
    int status = 0;
    while (::waitpid(s.pid, &status, 0) < 0) {
        if (errno != EINTR) {
            const int error = errno;
            s.pid = -1;
            s.abandon();
            return s.fail(fmt::format("cannot wait for ffmpeg: {}", std::strerror(error)));
        }
    }
    s.pid = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string says = s.ffmpeg_says();
        s.abandon();
        return s.fail(
            WIFEXITED(status)
                ? fmt::format("ffmpeg failed with status {}{}", WEXITSTATUS(status), says)
                : fmt::format("ffmpeg was killed by signal {}{}", WTERMSIG(status), says));
    }
    // mkstemp made the file 0600: a video gets the usual permissions (0666 & ~umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    (void)::chmod(s.temp.c_str(), 0666 & ~mask);
    if (::rename(s.temp.c_str(), s.output.c_str()) != 0) {
        const int error = errno;
        s.abandon();
        return s.fail(fmt::format("cannot write: {}", std::strerror(error)));
    }
    std::error_code ec;
    fs::remove(s.log, ec);
    s.finished = true;
    return Ok{};
}

} // namespace orrery::stage
