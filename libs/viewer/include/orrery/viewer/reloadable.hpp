#pragma once
// A value loaded from a file that can be reloaded from disk (F5 in the viewer): a failed
// reload keeps the last good value and remembers why it failed, so a half-edited scene file never
// takes the picture away. The value lives on the heap and keeps its address until a reload
// replaces it, so others may hold references to it (a stage::Stage holds its LoadedScene).

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include <orrery/geometry/result.hpp>

namespace orrery::viewer {

template <class T>
class Reloadable {
public:
    using Loader = std::function<Result<T>(const std::filesystem::path&)>;
    /// Says whether a freshly loaded value can replace the current one (e.g. it uploads to the
    /// GPU); it sees the value at the address it will keep.
    using Acceptor = std::function<Status(const T&)>;

    /// Loads `path` for the first time; fails as `load` fails.
    static Result<Reloadable> open(std::filesystem::path path, Loader load) {
        auto first = load(path);
        if (!first) {
            return first.error();
        }
        return Reloadable(std::move(path), std::move(load), std::make_unique<T>(std::move(*first)));
    }

    /// Loads the file again. When it loads and `accept` (if given) agrees, the new value replaces
    /// the old one, the error is cleared and the generation goes up; otherwise the old value stays
    /// and error() says why. Returns whether the value was replaced.
    bool reload(const Acceptor& accept = {}) {
        auto next = load_(path_);
        if (!next) {
            error_ = next.error();
            return false;
        }
        auto candidate = std::make_unique<T>(std::move(*next));
        if (accept) {
            if (Status accepted = accept(*candidate); !accepted) {
                error_ = accepted.error();
                return false;
            }
        }
        value_ = std::move(candidate);
        error_.reset();
        ++generation_;
        return true;
    }

    [[nodiscard]] const T& value() const { return *value_; }
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    /// Why the last reload failed; empty after a successful load.
    [[nodiscard]] const std::optional<Error>& error() const { return error_; }
    /// 0 after open(), +1 for each successful reload: tells users of value() to rebuild.
    [[nodiscard]] int generation() const { return generation_; }

private:
    Reloadable(std::filesystem::path path, Loader load, std::unique_ptr<T> value)
        : path_(std::move(path)), load_(std::move(load)), value_(std::move(value)) {}

    std::filesystem::path path_;
    Loader load_;
    std::unique_ptr<T> value_;
    std::optional<Error> error_;
    int generation_ = 0;
};

} // namespace orrery::viewer
