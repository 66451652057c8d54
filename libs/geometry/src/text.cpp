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

Status read_file(const std::filesystem::path& path, std::string& out) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        return Error{path.string(), 0, "is a directory, not a file"};
    }
    // One fread of the whole file: the parsers then work on memory (no stream per token).
    std::FILE* f = std::fopen(path.string().c_str(), "rb");
    if (f == nullptr) {
        return Error{path.string(), 0, "cannot open: " + errno_text(errno)};
    }
    // Read straight into the string at its final size, then keep reading in case the file grew.
    out.clear();
    const auto size = std::filesystem::file_size(path, ec);
    std::size_t have = 0;
    if (!ec && size > 0) {
        out.resize(static_cast<std::size_t>(size));
        have = std::fread(out.data(), 1, out.size(), f);
        out.resize(have);
    }
    if (have == static_cast<std::size_t>(size)) {
        char buffer[1 << 14];
        for (;;) {
            const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
            out.append(buffer, n);
            if (n < sizeof buffer) {
                break;
            }
        }
    }
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) {
        return Error{path.string(), 0, "read error"};
    }
    return Ok{};
}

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
    if (token.empty()) {
        return "end of line";
    }
    std::string out = "'";
    const std::size_t limit = 24;
    for (std::size_t i = 0; i < token.size() && i < limit; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c < 0x20 || c == 0x7f) {
            out += '?';
        } else {
            out += static_cast<char>(c);
        }
    }
    if (token.size() > limit) {
        out += "...";
    }
    out += "'";
    return out;
}

} // namespace orrery::geometry::text
