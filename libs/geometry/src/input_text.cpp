#include <orrery/geometry/input_text.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <new>
#include <system_error>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <cstdlib>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#define ORRERY_POSIX_FILES 1
#endif

namespace orrery::geometry {

namespace {

constexpr bool is_digit(char c) noexcept {
    return c >= '0' && c <= '9';
}

// The power of ten of the first significant digit of `t`, a nonzero number that from_chars read
// whole (so it has the syntax of parse_number() without a leading '+'). Saturates far beyond the
// float range, so a huge exponent cannot overflow.
long long decimal_magnitude(std::string_view t) noexcept {
    std::size_t i = 0;
    if (i < t.size() && t[i] == '-') {
        ++i;
    }
    long long integer_digits = 0; // significant digits before the point
    long long zeros_after_point = 0;
    bool significant = false;
    for (; i < t.size() && is_digit(t[i]); ++i) {
        if (significant || t[i] != '0') {
            significant = true;
            ++integer_digits;
        }
    }
    if (i < t.size() && t[i] == '.') {
        for (++i; i < t.size() && is_digit(t[i]); ++i) {
            if (!significant) {
                if (t[i] == '0') {
                    ++zeros_after_point;
                } else {
                    significant = true;
                }
            }
        }
    }
    long long exponent = 0;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        const bool negative = i < t.size() && t[i] == '-';
        if (i < t.size() && (t[i] == '-' || t[i] == '+')) {
            ++i;
        }
        for (; i < t.size() && is_digit(t[i]); ++i) {
            exponent = std::min(exponent * 10 + (t[i] - '0'), 1'000'000'000'000LL);
        }
        exponent = negative ? -exponent : exponent;
    }
    return integer_digits > 0 ? integer_digits - 1 + exponent : exponent - zeros_after_point - 1;
}

// The length of the character that starts text[i], and whether it is printable: a valid UTF-8
// sequence of a code point that is not a control character. Invalid bytes are length 1.
struct Unit {
    std::size_t length;
    bool printable;
};

Unit unit_at(std::string_view text, std::size_t i) noexcept {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    if (c < 0x80) {
        return {1, c >= 0x20 && c != 0x7f};
    }
    const auto continuation = [&](std::size_t k, unsigned char lo, unsigned char hi) {
        return k < text.size() && byte(k) >= lo && byte(k) <= hi;
    };
    if (c >= 0xc2 && c <= 0xdf && continuation(i + 1, 0x80, 0xbf)) {
        // U+0080..U+009F are the C1 control characters: escaped like C0.
        return {2, !(c == 0xc2 && byte(i + 1) <= 0x9f)};
    }
    if (c >= 0xe0 && c <= 0xef) {
        const unsigned char lo = c == 0xe0 ? 0xa0 : 0x80;
        const unsigned char hi = c == 0xed ? 0x9f : 0xbf; // no UTF-16 surrogates
        if (continuation(i + 1, lo, hi) && continuation(i + 2, 0x80, 0xbf)) {
            return {3, true};
        }
    }
    if (c >= 0xf0 && c <= 0xf4) {
        const unsigned char lo = c == 0xf0 ? 0x90 : 0x80;
        const unsigned char hi = c == 0xf4 ? 0x8f : 0xbf; // nothing beyond U+10FFFF
        if (continuation(i + 1, lo, hi) && continuation(i + 2, 0x80, 0xbf) &&
            continuation(i + 3, 0x80, 0xbf)) {
            return {4, true};
        }
    }
    return {1, false};
}

void append_unit(std::string& out, std::string_view text, std::size_t i, Unit u) {
    if (u.printable) {
        out.append(text.substr(i, u.length));
        return;
    }
    constexpr char hex[] = "0123456789ABCDEF";
    for (std::size_t k = 0; k < u.length; ++k) {
        const auto c = static_cast<unsigned char>(text[i + k]);
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 0xf];
    }
}

std::string errno_text(int err) {
    return std::error_code(err, std::generic_category()).message();
}

Error file_error(const std::filesystem::path& path, std::string message) {
    return Error{path.string(), 0, std::move(message)};
}

std::string fmt_folder_missing(const std::string& shown, int err) {
    return err == ENOENT ? "the folder " + shown + " does not exist"
                         : "cannot reach the folder " + shown + ": " + errno_text(err);
}

Error too_large(const std::filesystem::path& path, std::uint64_t size, std::uint64_t limit) {
    return file_error(path, "the file is " + byte_size_text(size) + ", more than the " +
                                byte_size_text(limit) + " limit for this kind of file");
}

} // namespace

NumberStatus parse_number(std::string_view token, float& out) noexcept {
    if (token.empty()) {
        return NumberStatus::Empty;
    }
    std::string_view t = token;
    // from_chars takes no leading '+', which people do write; one sign only (`+-1` is not a
    // number).
    if (t.front() == '+') {
        t.remove_prefix(1);
        if (t.empty() || t.front() == '-' || t.front() == '+') {
            return NumberStatus::Invalid;
        }
    }
    float value = 0.0F;
    const char* const end = t.data() + t.size();
    const auto [ptr, ec] = std::from_chars(t.data(), end, value, std::chars_format::general);
    if (ec == std::errc::invalid_argument || ptr != end) {
        return NumberStatus::Invalid;
    }
    if (ec == std::errc::result_out_of_range) {
        // Either beyond the largest float or below half the smallest denormal; the latter rounds
        // to zero as any value rounds to its nearest float.
        if (decimal_magnitude(t) >= 0) {
            return NumberStatus::OutOfRange;
        }
        out = t.front() == '-' ? -0.0F : 0.0F;
        return NumberStatus::Ok;
    }
    if (!std::isfinite(value)) {
        return NumberStatus::NonFinite;
    }
    out = value;
    return NumberStatus::Ok;
}

std::string printable(std::string_view text, std::size_t max_chars, Clip clip) {
    std::string out;
    if (clip == Clip::End) {
        std::size_t i = 0;
        for (std::size_t n = 0; i < text.size() && n < max_chars; ++n) {
            const Unit u = unit_at(text, i);
            append_unit(out, text, i, u);
            i += u.length;
        }
        if (i < text.size()) {
            out += "...";
        }
        return out;
    }
    // Both ends: the first `head` characters, and the last `max_chars` in a ring (enough for the
    // tail, or for the whole text when it is short), in one pass and bounded memory.
    const std::size_t head = (max_chars + 1) / 2;
    std::vector<std::size_t> ring(std::max<std::size_t>(max_chars, 1));
    std::size_t count = 0;
    for (std::size_t i = 0; i < text.size(); i += unit_at(text, i).length) {
        ring[count % ring.size()] = i;
        ++count;
    }
    const auto append_chars = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to; ++k) {
            const std::size_t at = ring[k % ring.size()];
            append_unit(out, text, at, unit_at(text, at));
        }
    };
    if (count <= max_chars) {
        append_chars(0, count);
        return out;
    }
    for (std::size_t i = 0, n = 0; n < head; ++n) {
        const Unit u = unit_at(text, i);
        append_unit(out, text, i, u);
        i += u.length;
    }
    out += "...";
    append_chars(count - (max_chars - head), count);
    return out;
}

std::string quoted(std::string_view text, std::size_t max_chars, Clip clip) {
    // Appended rather than "'" + printable(...) + "'": GCC 12's -O3 reports a false -Wrestrict
    // on operator+(const char*, std::string&&).
    std::string out = "'";
    out += printable(text, max_chars, clip);
    out += '\'';
    return out;
}

std::string byte_size_text(std::uint64_t bytes) {
    if (bytes < 1024) {
        return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
    }
    const char* const units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double value = static_cast<double>(bytes) / 1024.0;
    std::size_t unit = 0;
    while (value >= 1024.0 && unit + 1 < std::size(units)) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    const bool whole = value == std::floor(value);
    std::snprintf(text, sizeof text, whole ? "%.0f %s" : "%.1f %s", value, units[unit]);
    return text;
}

#if defined(ORRERY_POSIX_FILES)

Status read_text_file(const std::filesystem::path& path, std::string& out,
                      std::uint64_t max_bytes) {
    out.clear();
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever. The type
    // is checked on the open descriptor, so nothing can be swapped in after the check.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        const int err = errno;
        std::error_code ec;
        if (err == EISDIR || std::filesystem::is_directory(path, ec)) {
            return file_error(path, "is a directory, not a file");
        }
        return file_error(path, "cannot open: " + errno_text(err));
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        return file_error(path, "cannot open: " + errno_text(errno));
    }
    if (S_ISDIR(st.st_mode)) {
        return file_error(path, "is a directory, not a file");
    }
    if (!S_ISREG(st.st_mode)) {
        const char* kind = S_ISFIFO(st.st_mode)   ? "a named pipe (FIFO)"
                           : S_ISCHR(st.st_mode)  ? "a character device"
                           : S_ISBLK(st.st_mode)  ? "a block device"
                           : S_ISSOCK(st.st_mode) ? "a socket"
                                                  : "a special file";
        return file_error(path, std::string("is ") + kind + ", not a regular file");
    }
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > max_bytes) {
        return too_large(path, size, max_bytes);
    }
    try {
        // Read straight into the string at its final size, then keep reading in case the file
        // grew since fstat (up to the limit).
        out.resize(static_cast<std::size_t>(size));
        std::size_t have = 0;
        for (;;) {
            if (have == out.size()) {
                out.resize(have + (std::size_t{1} << 14));
            }
            const ::ssize_t n = ::read(fd, out.data() + have, out.size() - have);
            if (n < 0) {
                if (errno == EINTR) {
                    continue;
                }
                const int err = errno;
                out.clear();
                return file_error(path, "read error: " + errno_text(err));
            }
            if (n == 0) {
                break;
            }
            have += static_cast<std::size_t>(n);
            if (have > max_bytes) {
                out.clear();
                return file_error(path, "the file grew to more than the " +
                                            byte_size_text(max_bytes) +
                                            " limit for this kind of file while being read");
            }
        }
        out.resize(have);
    } catch (const std::bad_alloc&) {
        out = std::string();
        return file_error(path, "the file is " + byte_size_text(size) +
                                    ": out of memory reading it (see ulimit -v)");
    }
    return Ok{};
}

#else

Status read_text_file(const std::filesystem::path& path, std::string& out,
                      std::uint64_t max_bytes) {
    out.clear();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) {
        return file_error(path, "is a directory, not a file");
    }
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        return file_error(path, "is not a regular file");
    }
    std::FILE* f = std::fopen(path.string().c_str(), "rb");
    if (f == nullptr) {
        return file_error(path, "cannot open: " + errno_text(errno));
    }
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) {
        std::fclose(f);
        return too_large(path, size, max_bytes);
    }
    try {
        char buffer[1 << 14];
        for (;;) {
            const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
            out.append(buffer, n);
            if (out.size() > max_bytes) {
                std::fclose(f);
                out.clear();
                return file_error(path, "the file grew to more than " + byte_size_text(max_bytes));
            }
            if (n < sizeof buffer) {
                break;
            }
        }
    } catch (const std::bad_alloc&) {
        std::fclose(f);
        out = std::string();
        return file_error(path, "out of memory reading the file");
    }
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) {
        out.clear();
        return file_error(path, "read error");
    }
    return Ok{};
}

#endif

#if defined(ORRERY_POSIX_FILES)

Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
    const auto fail = [&](std::string why) { return file_error(path, "cannot write: " + why); };
    struct stat existing {};
    if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        return fail("it exists and is not a regular file");
    }
    const std::filesystem::path folder =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::string temp = (folder / ".orrery-XXXXXX").string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) {
        // Name the step that failed: the reason belongs to creating a file in the folder (a
        // missing folder, a read-only one, one such as /proc that takes no new files), not to
        // `path` itself.
        const int err = errno;
        struct stat info {};
        const std::string shown = quoted(folder.string(), shown_path_chars, Clip::Middle);
        if (::stat(folder.c_str(), &info) != 0) {
            return fail(fmt_folder_missing(shown, errno));
        }
        if (!S_ISDIR(info.st_mode)) {
            return fail(shown + " is not a folder");
        }
        return fail("cannot create a file in folder " + shown + ": " + errno_text(err));
    }
    // mkstemp makes the file 0600; an output file gets the usual permissions (0666 & ~umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    (void)::fchmod(fd, 0666 & ~mask);
    const auto discard = [&](int err) {
        ::close(fd);
        ::unlink(temp.c_str());
        return fail(errno_text(err));
    };
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ::ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return discard(errno);
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    // No fsync: the promise is about this process failing half-way (nothing partial is ever
    // visible under `path`), not about power loss, and a sequence writes dozens of files a second.
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        return fail(errno_text(err));
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        return fail(errno_text(err));
    }
    return Ok{};
}

MemoryBudget memory_budget() {
    double physical = 8.0 * 1024 * 1024 * 1024; // when the machine cannot tell
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) {
        physical = static_cast<double>(pages) * static_cast<double>(page);
    }
    char text[160];
    std::snprintf(text, sizeof text, "half of this machine's %.1f GiB memory",
                  physical / (1U << 30));
    MemoryBudget budget{physical / 2, text};
    // What the process already maps counts against RLIMIT_AS (libraries, stacks, the heap).
    double mapped = 0.0;
    if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
        unsigned long long pages_mapped = 0;
        if (std::fscanf(statm, "%llu", &pages_mapped) == 1 && page > 0) {
            mapped = static_cast<double>(pages_mapped) * static_cast<double>(page);
        }
        std::fclose(statm);
    }
    const struct {
        int resource;
        const char* name;
    } limits[] = {{RLIMIT_AS, "the address-space limit (ulimit -v)"},
                  {RLIMIT_DATA, "the data-segment limit (ulimit -d)"}};
    for (const auto& l : limits) {
        struct rlimit r {};
        if (::getrlimit(l.resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) {
            continue;
        }
        const double left = std::max(0.0, static_cast<double>(r.rlim_cur) - mapped);
        if (left < budget.bytes) {
            std::snprintf(text, sizeof text, "the %.1f GiB that %s leaves this process",
                          left / (1U << 30), l.name);
            budget = {left, text};
        }
    }
    return budget;
}

#else

Status write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
    static std::atomic<unsigned> counter{0};
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        return file_error(path, "cannot write: it exists and is not a regular file");
    }
    std::filesystem::path temp =
        (path.has_parent_path() ? path.parent_path() : std::filesystem::path(".")) /
        (".orrery-" + std::to_string(counter++));
    {
        std::ofstream out(temp, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            std::filesystem::remove(temp, ec);
            return file_error(path, "cannot write: " + errno_text(errno));
        }
    }
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return file_error(path, "cannot write: " + ec.message());
    }
    return Ok{};
}

MemoryBudget memory_budget() {
    return {4.0 * 1024 * 1024 * 1024, "4 GiB (this system does not say how much memory it has)"};
}

#endif

} // namespace orrery::geometry
