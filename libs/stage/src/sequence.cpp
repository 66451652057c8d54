#include <orrery/stage/sequence.hpp>

#include <cerrno>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <orrery/geometry/input_text.hpp>

#include <orrery/stage/image_file.hpp>

namespace orrery::stage {

Result<FramePattern> FramePattern::parse(std::string_view pattern, bool sequence) {
    FramePattern out;
    out.sequence_ = sequence;
    if (pattern.empty()) {
        return Error{"", 0, "-o: the output path is empty"};
    }
    if (!sequence) {
        out.prefix_ = std::string(pattern);
        return out;
    }
    const auto bad = [&](std::string_view why) {
        return Error{"", 0,
                     fmt::format("-o: a sequence of frames needs exactly one %d or %0Nd (N <= "
                                 "{}) in the file name, e.g. out_%04d.png; {}: '{}'",
                                 max_pattern_width, why, pattern)};
    };
    int conversions = 0;
    std::string* part = &out.prefix_;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            *part += pattern[i];
            continue;
        }
        ++i;
        if (i < pattern.size() && pattern[i] == '%') {
            *part += '%';
            continue;
        }
        const std::size_t digits_begin = i;
        while (i < pattern.size() && pattern[i] >= '0' && pattern[i] <= '9') {
            ++i;
        }
        if (i >= pattern.size() || pattern[i] != 'd') {
            return bad("only %d, %0Nd and %% may follow a percent sign");
        }
        const std::string_view digits = pattern.substr(digits_begin, i - digits_begin);
        if (!digits.empty() && digits.front() != '0') {
            return bad("the width must be written %0Nd");
        }
        // At most two digits after the 0, so the number cannot overflow.
        if (digits.size() > 3 ||
            (digits.size() > 1 && std::stoi(std::string(digits.substr(1))) > max_pattern_width)) {
            return bad("the width is too large");
        }
        const int width = digits.size() > 1 ? std::stoi(std::string(digits.substr(1))) : 0;
        if (++conversions > 1) {
            return bad("it has more than one");
        }
        out.width_ = width;
        part = &out.suffix_;
    }
    if (conversions == 0) {
        return bad("it has none");
    }
    return out;
}

std::filesystem::path FramePattern::path(long long index) const {
    if (!sequence_) {
        return prefix_;
    }
    return prefix_ + fmt::format("{:0{}}", index, width_) + suffix_;
}

Status FramePattern::check_folders(long long first, long long count) const {
    // Usually the index is in the file name alone and one folder serves every frame; a pattern
    // such as `take_%d/frame.png` puts each frame in a folder of its own.
    const bool one_folder = !sequence_ || suffix_.find('/') == std::string::npos;
    std::set<std::filesystem::path> checked;
    for (long long i = first; i < first + (one_folder ? 1 : count); ++i) {
        const std::filesystem::path file = path(i);
        const std::filesystem::path folder =
            file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
        // A target that is not a regular file (a FIFO, a device) is never replaced: said now.
        struct stat target {};
        if (::lstat(file.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
            return Error{file.string(), 0, "cannot write: it exists and is not a regular file"};
        }
        if (!checked.insert(folder).second) {
            continue;
        }
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec)) {
            return Error{file.string(), 0,
                         fmt::format("output folder {} does not exist",
                                     geometry::quoted(folder.string(), geometry::shown_path_chars,
                                                      geometry::Clip::Middle))};
        }
        // A folder that takes no new files (read-only, or such as /proc) fails now too, not after
        // the first frame has been rendered: the same step the writer takes, with its reason.
        std::string probe = (folder / ".orrery-XXXXXX").string();
        const int fd = ::mkstemp(probe.data());
        if (fd < 0) {
            const int err = errno;
            return Error{file.string(), 0,
                         fmt::format("cannot write: cannot create a file in folder {}: {}",
                                     geometry::quoted(folder.string(), geometry::shown_path_chars,
                                                      geometry::Clip::Middle),
                                     std::strerror(err))};
        }
        ::close(fd);
        ::unlink(probe.c_str());
    }
    return Ok{};
}

struct PngSequence::Queue {
    struct Item {
        long long index;
        render::Image image;
    };
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Item> items;
    std::size_t capacity = 2;
    bool closed = false;
    std::optional<Error> error;
    std::jthread worker;

    void run(const FramePattern& pattern) {
        std::unique_lock lock(mutex);
        for (;;) {
            changed.wait(lock, [&] { return closed || !items.empty(); });
            if (items.empty()) {
                return;
            }
            Item item = std::move(items.front());
            items.pop_front();
            const bool skip = error.has_value();
            lock.unlock();
            changed.notify_all();
            Status written = skip ? Status(Ok{}) : write_png(item.image, pattern.path(item.index));
            lock.lock();
            if (!written && !error) {
                error = written.error();
            }
            changed.notify_all();
        }
    }

    Status close() {
        {
            std::lock_guard lock(mutex);
            closed = true;
        }
        changed.notify_all();
        if (worker.joinable()) {
            worker.join();
        }
        return error ? Status(*error) : Status(Ok{});
    }
};

PngSequence::PngSequence(FramePattern pattern, int queue_frames)
    : pattern_(std::move(pattern)), queue_(std::make_unique<Queue>()) {
    if (queue_frames < 1) {
        throw PreconditionError(fmt::format(
            "stage::PngSequence::PngSequence(): expected queue_frames >= 1, got {}", queue_frames));
    }
    queue_->capacity = static_cast<std::size_t>(queue_frames);
    queue_->worker = std::jthread([this] { queue_->run(pattern_); });
}

PngSequence::~PngSequence() {
    (void)queue_->close();
}

Status PngSequence::write(long long index, const render::Image& image) {
    Queue& q = *queue_;
    std::unique_lock lock(q.mutex);
    if (q.closed) {
        throw PreconditionError("stage::PngSequence::write(): called after finish()");
    }
    q.changed.wait(lock, [&] { return q.error.has_value() || q.items.size() < q.capacity; });
    if (q.error) {
        return *q.error;
    }
    q.items.push_back({index, image});
    lock.unlock();
    q.changed.notify_all();
    return Ok{};
}

Status PngSequence::finish() {
    return queue_->close();
}

Status render_sequence(OffscreenRenderer& renderer, const Sequence& sequence, FrameSink& sink) {
    if (!(sequence.fps > 0.0) || sequence.first < 0 || sequence.count < 1 ||
        sequence.count > max_sequence_frames) {
        throw PreconditionError(fmt::format(
            "stage::render_sequence(): expected fps > 0, first >= 0 and count in [1, {}], got "
            "fps {}, first {}, count {}",
            max_sequence_frames, sequence.fps, sequence.first, sequence.count));
    }
    FrameRequest request = sequence.frame;
    for (long long k = 0; k < sequence.count; ++k) {
        const long long index = sequence.first + k;
        request.time = sequence.start_time + static_cast<double>(index) / sequence.fps;
        if (Status drawn = renderer.draw(request); !drawn) {
            return drawn;
        }
        if (Status written = sink.write(index, renderer.read()); !written) {
            return written;
        }
        if (sequence.after_frame) {
            sequence.after_frame(index, request.time);
        }
        if (sequence.progress) {
            sequence.progress(k + 1, sequence.count);
        }
    }
    return sink.finish();
}

} // namespace orrery::stage
