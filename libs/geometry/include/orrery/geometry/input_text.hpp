#pragma once
// The rules every Orrery reader applies to the text it reads. The geometry readers (.3d, .obj,
// .patch), the scene reader and the generator's command line all use these, so a number, a message
// quoting the input and a file read behave the same everywhere:
//  - parse_number(): the one number rule;
//  - printable() / quoted(): input text shown in a message, clipped and with every byte that is not
//    printable UTF-8 escaped, so no message echoes a 10 MB token or copies raw bytes to a terminal;
//  - read_text_file(): a whole input file, regular files only (a FIFO would block), size bounded;
//  - write_file_atomically(): an output file that appears whole or not at all, never replacing
//    anything but a regular file;
//  - memory_budget(): what the process may still allocate (physical memory, ulimit -v / -d).
// The limits and their messages are listed in docs/LIMITS.md.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// What parse_number() made of a token.
enum class NumberStatus {
    Ok,
    Empty,      ///< no characters at all
    Invalid,    ///< not the decimal syntax: `1.5cm`, `+-1`, `--1`, `0x10`, `1,5`, `1e`
    NonFinite,  ///< `nan`, `inf` or `infinity` (any case, optional sign)
    OutOfRange, ///< its magnitude rounds beyond the largest float, 3.4028235e38 (e.g. `1e39`)
};

/// The number rule of every Orrery reader. `token` (the caller strips the whitespace its format
/// allows around it) is an optional `+` or `-`, decimal digits with an optional `.` (digits on at
/// least one side), and an optional exponent `e` or `E` with an optional sign and digits. It reads
/// as the float nearest to its decimal value (round to nearest, ties to even; the C locale plays no
/// part). Like every other value, a magnitude below the smallest float (about 1.4e-45) rounds to
/// the nearest float, which is zero of the same sign: `1e-50` reads as 0. A magnitude that rounds
/// beyond the largest float is OutOfRange. `out` is written only when the result is Ok.
[[nodiscard]] NumberStatus parse_number(std::string_view token, float& out) noexcept;

/// At most this many characters of a token, a name or a value are shown in a message.
inline constexpr std::size_t shown_token_chars = 24;
/// At most this many characters of a file name or path are shown in a message.
inline constexpr std::size_t shown_path_chars = 255;

/// Where printable() shortens a text that is too long.
enum class Clip {
    End,    ///< keep the start: `abcdef...`
    Middle, ///< keep both ends (for paths, whose file name is at the end): `/home/...x.3d`
};

/// `text` made safe and short for a message. Printable UTF-8 is kept as it is; every other byte (C0
/// and C1 control characters, DEL, and bytes that are not part of valid UTF-8: overlong forms,
/// surrogates, stray continuation bytes) is written as `\xHH`. When `text` has more than
/// `max_chars` characters (code points or escaped bytes), `max_chars` of them are kept and `...`
/// marks the cut.
[[nodiscard]] std::string
printable(std::string_view text, std::size_t max_chars = shown_token_chars, Clip clip = Clip::End);

/// printable() in single quotes: `'text'`.
[[nodiscard]] std::string quoted(std::string_view text, std::size_t max_chars = shown_token_chars,
                                 Clip clip = Clip::End);

/// A byte count for messages: `812 bytes`, `1.5 KiB`, `32 MiB`, `4 GiB`.
[[nodiscard]] std::string byte_size_text(std::uint64_t bytes);

/// Reads the whole file at `path` into `out`. Refuses, with an Error naming `path` (line 0):
/// a directory, anything that is not a regular file (a FIFO, a device, a socket: opening them could
/// block or never end), a file larger than `max_bytes`, one that grows beyond `max_bytes` while it
/// is read, and a file too large for the memory the process may use. The file is opened without
/// blocking and checked after opening, so it cannot be swapped for a FIFO in between.
[[nodiscard]] Status read_text_file(const std::filesystem::path& path, std::string& out,
                                    std::uint64_t max_bytes);

/// Writes `bytes` to `path` so that it appears whole or not at all: to a temporary file with a
/// short name (`.orrery-XXXXXX`, so any valid `path` of up to NAME_MAX characters stays valid) in
/// the folder of `path`, then renamed over `path`. Refuses to replace anything but a regular file
/// (a FIFO, a device, a folder: `cannot write: it exists and is not a regular file`). On failure
/// nothing is left behind and the Error names `path` (line 0) and the step that failed with its
/// own reason: a missing folder, a folder no file can be created in (`cannot create a file in
/// folder 'F': REASON`), a full disk while writing. The file gets the usual permissions
/// (0666 & ~umask).
[[nodiscard]] Status write_file_atomically(const std::filesystem::path& path,
                                           std::string_view bytes);

/// How much memory this process may still allocate, and which bound that is.
struct MemoryBudget {
    double bytes = 0.0; ///< the smallest bound below
    std::string why;    ///< e.g. `half of this machine's 15.5 GiB memory`, `the 1.9 GiB that the
                        ///< address-space limit (ulimit -v) leaves this process`
};

/// Half the machine's physical memory (the rest is for everything else running), or less when the
/// address-space limit (`ulimit -v`, RLIMIT_AS, less what the process already maps) or the data
/// limit (`ulimit -d`) leaves less. Programs compare their estimates with it before allocating, so
/// a request too large fails at once with a message naming the bound.
[[nodiscard]] MemoryBudget memory_budget();

} // namespace orrery::geometry
