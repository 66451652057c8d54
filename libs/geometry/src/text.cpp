#include "text.hpp"

namespace orrery::geometry::text {

std::string quote(std::string_view token) {
    return token.empty() ? std::string("end of line") : quoted(token);
}

} // namespace orrery::geometry::text
