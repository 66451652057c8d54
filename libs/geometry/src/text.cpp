#include "text.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace orrery::geometry::text {

namespace {

std::string errno_text(int err) {
    return std::error_code(err, std::generic_category()).message();
}

long process_id() {
#if defined(__unix__) || defined(__APPLE__)
    return static_cast<long>(::getpid());
#else
    return 0;
#endif
}

} // namespace

Status write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
    static std::atomic<unsigned> counter{0};
    {
        // Replacing a device, a pipe or a directory by renaming a plain file over it would be
        // a surprise (think /dev/null): only regular files are replaced.
        std::error_code ec;
        const auto status = std::filesystem::status(path, ec);
        if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
            return Error{path.string(), 0,
                         std::filesystem::is_directory(status)
                             ? "is a directory, cannot write a file there"
                             : "is not a regular file, refusing to replace it"};
        }
    }
    std::filesystem::path temp = path;
    temp += ".tmp-" + std::to_string(process_id()) + "-" + std::to_string(counter++);
    std::FILE* f = std::fopen(temp.string().c_str(), "wb");
    if (f == nullptr) {
        return Error{path.string(), 0, "cannot write: " + errno_text(errno)};
    }
    const std::size_t written = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), f);
    const bool ok_write = written == bytes.size() && std::fflush(f) == 0;
    const int write_errno = ok_write ? 0 : errno;
    const bool ok_close = std::fclose(f) == 0;
    std::error_code ec;
    if (!ok_write || !ok_close) {
        std::filesystem::remove(temp, ec);
        return Error{path.string(), 0,
                     "cannot write: " + errno_text(write_errno != 0 ? write_errno : errno)};
    }
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return Error{path.string(), 0, "cannot write: " + ec.message()};
    }
    return Ok{};
}

std::string quote(std::string_view token) {
    return token.empty() ? std::string("end of line") : quoted(token);
}

} // namespace orrery::geometry::text
