#pragma once
// A minimal streaming JSON writer for the engine's machine-readable output. Numbers use the
// shortest text that reads back to the same float (std::to_chars), independent of the locale;
// a non-finite number is written as null (JSON has no NaN or infinity).

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace orrery::engine {

class JsonWriter {
public:
    explicit JsonWriter(std::ostream& out) : out_(out) {}

    JsonWriter& begin_object() { return open('{'); }
    JsonWriter& end_object() { return close('}'); }
    JsonWriter& begin_array() { return open('['); }
    JsonWriter& end_array() { return close(']'); }

    /// The key of the next member (inside an object).
    JsonWriter& key(std::string_view k) {
        separate();
        newline();
        write_string(k);
        out_ << ": ";
        after_key_ = true;
        return *this;
    }

    JsonWriter& value(std::string_view s) {
        element();
        write_string(s);
        return *this;
    }
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& value(bool b) {
        element();
        out_ << (b ? "true" : "false");
        return *this;
    }
    JsonWriter& value(int i) {
        element();
        out_ << i;
        return *this;
    }
    JsonWriter& value(unsigned i) {
        element();
        out_ << i;
        return *this;
    }
    JsonWriter& value(float f) {
        element();
        write_number(f);
        return *this;
    }
    JsonWriter& value(double d) {
        element();
        if (!std::isfinite(d)) {
            out_ << "null";
            return *this;
        }
        std::array<char, 32> buf{};
        const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), d);
        out_.write(buf.data(), r.ptr - buf.data());
        return *this;
    }
    JsonWriter& null() {
        element();
        out_ << "null";
        return *this;
    }
    /// [x, y, z] on one line.
    JsonWriter& value(const glm::vec3& v) {
        element();
        out_ << '[';
        for (int i = 0; i < 3; ++i) {
            out_ << (i ? ", " : "");
            write_number(v[i]);
        }
        out_ << ']';
        return *this;
    }
    /// 16 numbers, column-major (m[0][0], m[0][1], ... = first column), on one line.
    JsonWriter& value(const glm::mat4& m) {
        element();
        out_ << '[';
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                out_ << (c || r ? ", " : "");
                write_number(m[c][r]);
            }
        }
        out_ << ']';
        return *this;
    }

    void finish() { out_ << '\n'; }

private:
    JsonWriter& open(char c) {
        element();
        out_ << c;
        first_.push_back(true);
        return *this;
    }
    JsonWriter& close(char c) {
        const bool empty = first_.back();
        first_.pop_back();
        if (!empty) {
            newline();
        }
        out_ << c;
        return *this;
    }
    // Before a value: in an array it needs a separator and its own line; after a key, nothing.
    void element() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (!first_.empty()) {
            separate();
            newline();
        }
    }
    void separate() {
        if (!first_.empty()) {
            if (!first_.back()) {
                out_ << ',';
            }
            first_.back() = false;
        }
    }
    void newline() {
        out_ << '\n';
        for (std::size_t i = 0; i < first_.size(); ++i) {
            out_ << "  ";
        }
    }
    void write_number(float f) {
        if (!std::isfinite(f)) {
            out_ << "null";
            return;
        }
        std::array<char, 32> buf{};
        const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), f);
        out_.write(buf.data(), r.ptr - buf.data());
    }
    void write_string(std::string_view s) {
        out_ << '"';
        for (const char ch : s) {
            const auto c = static_cast<unsigned char>(ch);
            if (c == '"' || c == '\\') {
                out_ << '\\' << ch;
            } else if (c == '\n') {
                out_ << "\\n";
            } else if (c == '\t') {
                out_ << "\\t";
            } else if (c == '\r') {
                out_ << "\\r";
            } else if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                out_ << buf;
            } else {
                out_ << ch;
            }
        }
        out_ << '"';
    }

    std::ostream& out_;
    std::vector<bool> first_;
    bool after_key_ = false;
};

} // namespace orrery::engine
