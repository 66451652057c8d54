#include <orrery/render/pass_timer.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <orrery/geometry/result.hpp>

namespace orrery::render {

std::string_view to_string(Pass pass) noexcept {
    switch (pass) {
    case Pass::Shadow:
        return "shadow";
    case Pass::Scene:
        return "scene";
    case Pass::Bright:
        return "bright";
    case Pass::Bloom:
        return "bloom";
    case Pass::Composite:
        return "composite";
    case Pass::Menu:
        return "menu";
    }
    return "scene";
}

PassTimer PassTimer::create(int frames, PassClock clock, int every) {
    if (frames < 1) {
        throw PreconditionError(
            fmt::format("render::PassTimer::create(): expected frames >= 1, got {}", frames));
    }
    if (every < 1) {
        throw PreconditionError(
            fmt::format("render::PassTimer::create(): expected every >= 1, got {}", every));
    }
    PassTimer timer;
    timer.clock_ = clock;
    timer.every_ = every;
    timer.frames_.resize(static_cast<std::size_t>(frames));
    for (Frame& frame : timer.frames_) {
        for (std::size_t p = 0; p < pass_count; ++p) {
            frame.queries[p] = GlQuery::create(
                fmt::format("pass timer: {}", to_string(static_cast<Pass>(p))), GL_TIME_ELAPSED);
        }
    }
    return timer;
}

void PassTimer::collect(Frame& frame) {
    if (!frame.pending) {
        return;
    }
    PassTimes times;
    for (std::size_t p = 0; p < pass_count; ++p) {
        if (frame.used[p] && clock_ == PassClock::Wall) {
            times.ms[p] = frame.wall_ms[p];
        } else if (frame.used[p]) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(frame.queries[p].id(), GL_QUERY_RESULT, &ns);
            times.ms[p] = static_cast<double>(ns) * 1e-6;
        }
    }
    frame.pending = false;
    latest_ = times;
}

void PassTimer::begin_frame() {
    if (!enabled()) {
        return;
    }
    ++frame_;
    timing_ = frame_ % every_ == 0;
    if (!timing_) {
        started_ = true;
        return;
    }
    // Read every set timed at least frames_.size() frames ago (long finished unless the GL runs
    // that far behind), oldest first, so that latest() holds the newest of them: with every > 1
    // that is the last timed frame, not the one frames_.size() timed frames back. The oldest
    // set, reused below, is always among them.
    const std::size_t sets = frames_.size();
    for (std::size_t k = 1; k <= sets; ++k) {
        Frame& old = frames_[(current_ + k) % sets];
        if (old.pending && old.frame <= frame_ - static_cast<long long>(sets)) {
            collect(old);
        }
    }
    if (started_) {
        current_ = (current_ + 1) % sets;
    }
    started_ = true;
    Frame& frame = frames_[current_];
    frame.used.fill(false);
    frame.frame = frame_;
}

void PassTimer::begin(Pass pass) {
    if (!timing()) {
        return;
    }
    const auto p = static_cast<std::size_t>(pass);
    Frame& frame = frames_[current_];
    frame.used[p] = true;
    frame.pending = true;
    if (clock_ == PassClock::Wall) {
        glFinish();
        wall_start_ = std::chrono::steady_clock::now();
        return;
    }
    glBeginQuery(GL_TIME_ELAPSED, frame.queries[p].id());
}

void PassTimer::end(Pass pass) {
    if (!timing() || !frames_[current_].used[static_cast<std::size_t>(pass)]) {
        return;
    }
    if (clock_ == PassClock::Wall) {
        glFinish();
        frames_[current_].wall_ms[static_cast<std::size_t>(pass)] =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                      wall_start_)
                .count();
        return;
    }
    glEndQuery(GL_TIME_ELAPSED);
}

const PassTimes& PassTimer::wait_frame() {
    if (timing()) {
        collect(frames_[current_]);
    }
    return latest_;
}

} // namespace orrery::render
