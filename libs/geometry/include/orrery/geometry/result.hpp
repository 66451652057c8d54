#pragma once
// The two error channels every Orrery library uses.
//  - PreconditionError: a programmer error (a broken precondition such as slices >= 3). Thrown,
//  with a
//    message that starts with the qualified function name and shows the values.
//  - Error / Result<T>: a bad input (a malformed file, a missing texture). Returned, carrying
//    `file:line: what is wrong`; the apps print Error::describe() and exit with status 2.

#include <cassert>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace orrery {

/// A programmer error: thrown when a function's documented precondition does not hold.
class PreconditionError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// A bad input, located as precisely as the input allows.
struct Error {
    std::string file; ///< the file at fault; empty when there is none (e.g. a command-line value)
    int line = 0;     ///< 1-based line in `file`; 0 when unknown or not applicable
    std::string message; ///< what is wrong, lower case, no trailing period

    /// `file:line`, `file` or nothing, as available; the file name shown as printable() shows
    /// input text (escaped, at most shown_path_chars characters), since it may come from the input.
    [[nodiscard]] std::string where() const;

    /// `file:line: message`, `file: message` or `message`, as available. The file name is shown
    /// as printable() shows input text (escaped, at most shown_path_chars characters), since it
    /// may come from the input too.
    [[nodiscard]] std::string describe() const;

    friend bool operator==(const Error&, const Error&) = default;
};

/// Either a value or an Error. Construct from either; test with ok() or operator bool.
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}

    [[nodiscard]] bool ok() const noexcept { return state_.index() == 0; }
    explicit operator bool() const noexcept { return ok(); }

    /// The value; precondition: ok().
    [[nodiscard]] T& value() & {
        assert(ok());
        return std::get<0>(state_);
    }
    [[nodiscard]] const T& value() const& {
        assert(ok());
        return std::get<0>(state_);
    }
    [[nodiscard]] T&& value() && {
        assert(ok());
        return std::get<0>(std::move(state_));
    }
    /// The error; precondition: !ok().
    [[nodiscard]] const Error& error() const {
        assert(!ok());
        return std::get<1>(state_);
    }

    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

private:
    std::variant<T, Error> state_;
};

/// Result of an operation that yields nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

} // namespace orrery
