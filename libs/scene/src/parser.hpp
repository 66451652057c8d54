#pragma once
// The private XML → Scene parser. It walks tinyxml2's DOM without recursion, records every
// problem it can find (continuing with a default where one exists) and builds the Scene value.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include <orrery/scene/scene.hpp>

namespace tinyxml2 {
class XMLElement;
class XMLAttribute;
} // namespace tinyxml2

namespace orrery::scene::detail {

using Names = std::initializer_list<std::string_view>;

class Parser {
public:
    Parser(std::string source_name, std::filesystem::path folder);
    LoadReport run(std::string_view text);

    // --- reporting. Only the max_reported_errors problems with the smallest lines are kept
    // (a million unknown elements must not print a million lines); the rest are counted.
    void fail(int line, std::string message);
    void fail(const tinyxml2::XMLElement* e, std::string message);
    /// Whether a problem at `line` would be kept: callers skip building messages that are not.
    [[nodiscard]] bool keeps(int line) const noexcept;

    // --- names and attributes (all comparisons ASCII case-insensitive)
    /// Reports attributes not in `allowed` (with a did-you-mean) and case-insensitive duplicates.
    /// Returns false when it reported something.
    bool check_attributes(const tinyxml2::XMLElement* e, Names allowed);
    /// Reports child elements (every child, since `e` takes none).
    void no_children(const tinyxml2::XMLElement* e);
    /// Reports `child` as not allowed inside `parent`, suggesting one of `allowed`.
    void unknown_element(const tinyxml2::XMLElement* child, const tinyxml2::XMLElement* parent,
                         Names allowed);
    /// Reports a second occurrence of a single-use child; returns true when `slot` was free.
    bool take_once(const tinyxml2::XMLElement*& slot, const tinyxml2::XMLElement* child,
                   const tinyxml2::XMLElement* parent);

    [[nodiscard]] static const tinyxml2::XMLAttribute* find(const tinyxml2::XMLElement* e,
                                                            std::string_view name);
    [[nodiscard]] static bool has(const tinyxml2::XMLElement* e, std::string_view name) {
        return find(e, name) != nullptr;
    }
    /// A required (or, with `fallback`, optional) finite number.
    std::optional<float> number(const tinyxml2::XMLElement* e, std::string_view name,
                                std::optional<float> fallback = std::nullopt);
    /// A required number in [lo, hi].
    std::optional<float> number_in(const tinyxml2::XMLElement* e, std::string_view name, float lo,
                                   float hi, std::optional<float> fallback = std::nullopt);
    /// Three required numbers (e.g. x y z).
    std::optional<glm::vec3> vec3(const tinyxml2::XMLElement* e, std::string_view x,
                                  std::string_view y, std::string_view z);
    /// <diffuse R G B/> and friends: three numbers in [0, 255], returned divided by 255.
    std::optional<glm::vec3> colour(const tinyxml2::XMLElement* e);
    /// A time attribute: a finite number > 0 seconds.
    std::optional<double> period(const tinyxml2::XMLElement* e);

    // --- sections
    void parse_world(const tinyxml2::XMLElement* world);
    void parse_window(const tinyxml2::XMLElement* e);
    void parse_camera(const tinyxml2::XMLElement* e);
    void parse_lights(const tinyxml2::XMLElement* e);
    void parse_skybox(const tinyxml2::XMLElement* e);
    /// A file named by an attribute other than a model's or texture's (the sky's images): resolved
    /// and checked to exist, not entered into a table. `kind` names it in messages.
    std::optional<FileEntry> other_file(const tinyxml2::XMLAttribute* file, std::string_view kind);
    void parse_light(const tinyxml2::XMLElement* e);
    void parse_groups(const tinyxml2::XMLElement* top);
    /// After parse_groups(): no group's world matrix may overflow single precision at any time.
    void check_world_extent();
    void parse_transform(const tinyxml2::XMLElement* e);
    void parse_translate(const tinyxml2::XMLElement* e);
    void parse_rotate(const tinyxml2::XMLElement* e);
    void parse_models(const tinyxml2::XMLElement* e);
    void parse_model(const tinyxml2::XMLElement* e);
    Material parse_color(const tinyxml2::XMLElement* e);
    std::optional<std::uint32_t> add_file(const tinyxml2::XMLElement* e, bool texture);
    std::optional<std::uint32_t> add_resolved_file(const tinyxml2::XMLAttribute* file,
                                                   bool texture);

private:
    LoadReport finish();

    struct Problem {
        Error error;
        std::uint64_t order; ///< when it was found: ties on a line keep that order
    };
    std::string source_;
    std::filesystem::path folder_;
    std::vector<Problem> errors_; ///< at most max_reported_errors
    std::uint64_t found_ = 0;     ///< every problem found, kept or not
    Scene scene_;
    // resolved path → table index, or no_parent when the file was already reported missing
    std::unordered_map<std::string, std::uint32_t> model_index_;
    std::unordered_map<std::string, std::uint32_t> texture_index_;
    // the `file` attribute exactly as written → the same (a cache in front of path resolution)
    std::unordered_map<std::string, std::uint32_t> model_spelling_;
    std::unordered_map<std::string, std::uint32_t> texture_spelling_;
};

} // namespace orrery::scene::detail
