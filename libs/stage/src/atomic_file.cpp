#include "atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orrery::stage {

Status write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
    const std::string name = path.string();
    struct stat existing {};
    if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        return Error{name, 0, "cannot write: it exists and is not a regular file"};
    }
    const std::filesystem::path folder =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::string temp = (folder / ".orrery-XXXXXX").string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) {
        return Error{name, 0, fmt::format("cannot write: {}", std::strerror(errno))};
    }
    // mkstemp makes the file 0600; a picture should get the usual permissions (0666 & ~umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    (void)::fchmod(fd, 0666 & ~mask);
    const auto fail = [&](int error) -> Status {
        ::close(fd);
        ::unlink(temp.c_str());
        return Error{name, 0, fmt::format("cannot write: {}", std::strerror(error))};
    };
    const auto* data = reinterpret_cast<const char*>(bytes.data());
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return fail(errno);
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    // No fsync: the promise is about this process failing half-way (nothing partial is ever
    // visible under `path`), not about power loss, and a sequence writes dozens of files a second.
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        return Error{name, 0, fmt::format("cannot write: {}", std::strerror(error))};
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temp.c_str());
        return Error{name, 0, fmt::format("cannot write: {}", std::strerror(error))};
    }
    return Ok{};
}

} // namespace orrery::stage
