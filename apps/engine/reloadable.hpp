#pragma once
// A value loaded from a file that can be reloaded from disk (F5 in the window mode): a failed
// reload keeps the last good value and remembers why it failed, so a half-edited scene file never
// takes the picture away.

#include <filesystem>
#include <functional>
#include <optional>
#include <utility>

#include <orrery/geometry/result.hpp>

namespace orrery::engine {

template <class T>
class Reloadable {
public:
    using Loader = std::function<Result<T>(const std::filesystem::path&)>;

    /// Loads `path` for the first time; fails as `load` fails.
    static Result<Reloadable> open(std::filesystem::path path, Loader load) {
        auto first = load(path);
        if (!first) {
            return first.error();
        }
        return Reloadable(std::move(path), std::move(load), std::move(*first));
    }

    /// Loads the file again. On success the new value replaces the old one, the error is cleared
    /// and the generation goes up; on failure the old value stays and error() says why.
    /// Returns whether the value was replaced.
    bool reload() {
        auto next = load_(path_);
        if (!next) {
            error_ = next.error();
            return false;
        }
        value_ = std::move(*next);
        error_.reset();
        ++generation_;
        return true;
    }

    [[nodiscard]] const T& value() const { return value_; }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    /// Why the last reload failed; empty after a successful load.
    [[nodiscard]] const std::optional<Error>& error() const { return error_; }
    /// 0 after open(), +1 for each successful reload: tells users of value() to rebuild.
    [[nodiscard]] int generation() const { return generation_; }

private:
    Reloadable(std::filesystem::path path, Loader load, T value)
        : path_(std::move(path)), load_(std::move(load)), value_(std::move(value)) {}

    std::filesystem::path path_;
    Loader load_;
    T value_;
    std::optional<Error> error_;
    int generation_ = 0;
};

} // namespace orrery::engine
