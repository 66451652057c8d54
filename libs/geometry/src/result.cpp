#include <orrery/geometry/result.hpp>

#include <orrery/geometry/input_text.hpp>

namespace orrery {

std::string Error::where() const {
    std::string out;
    if (!file.empty()) {
        out += geometry::printable(file, geometry::shown_path_chars, geometry::Clip::Middle);
        if (line > 0) {
            out += ':';
            out += std::to_string(line);
        }
    }
    return out;
}

std::string Error::describe() const {
    std::string out = where();
    if (!out.empty()) {
        out += ": ";
    }
    out += message;
    return out;
}

} // namespace orrery
