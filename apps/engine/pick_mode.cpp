// engine SCENE --inspect --pick X,Y [--size WxH] [--time T]: what the picture shows at one pixel,
// as JSON on stdout (docs/inspect.md, "--pick"). The picture is the one --headless renders (the
// same Stage, the same view); the pixel's object id and depth come back from the renderer's id
// attachment.
#include "options.hpp"

#include <charconv>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>

#include "json_writer.hpp"

namespace orrery::engine {

namespace {

// "X,Y": two decimal integers >= 0.
Result<std::pair<int, int>> parse_pixel(const std::string& text) {
    const Error bad{
        "", 0,
        fmt::format("--pick must be X,Y: two pixel numbers from the top left, got '{}'", text)};
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) {
        return bad;
    }
    int values[2] = {0, 0};
    const std::string_view parts[2] = {std::string_view(text).substr(0, comma),
                                       std::string_view(text).substr(comma + 1)};
    for (int i = 0; i < 2; ++i) {
        const std::string_view part = parts[i];
        if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos) {
            return bad;
        }
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), values[i]);
        if (ec != std::errc{} || end != part.data() + part.size()) {
            return bad;
        }
    }
    return std::pair{values[0], values[1]};
}

void write_hit(std::ostream& out, const scene::Scene& s, const stage::PickHit& hit) {
    JsonWriter json(out);
    json.begin_object();
    json.key("node").value(hit.node);
    json.key("model").value(s.models[hit.model].file);
    json.key("modelIndex").value(hit.model);
    json.key("line").value(hit.line);
    json.key("draw").value(static_cast<unsigned>(hit.draw));
    json.key("depth").value(hit.depth);
    json.key("viewDepth").value(hit.view_depth);
    json.key("world").value(hit.world);
    json.end_object();
    json.finish();
}

} // namespace

int run_pick(const Options& options) {
    const auto pixel = parse_pixel(options.pick);
    if (!pixel) {
        print_error(pixel.error());
        return exit_bad_input;
    }
    Result<stage::LoadedScene> loaded = load_scene_warned(options);
    if (!loaded) {
        print_error(loaded.error());
        return exit_bad_input;
    }
    const scene::Scene& s = loaded->scene;
    const Result<std::pair<int, int>> size = picture_size(options, s);
    if (!size) {
        print_error(size.error());
        return exit_bad_input;
    }
    const int width = size->first;
    const int height = size->second;
    const auto [x, y] = *pixel;
    if (x >= width || y >= height) {
        return fail(
            fmt::format("--pick {},{} lies outside the {}x{} picture", x, y, width, height));
    }
    auto context = open_context(options, width, height);
    if (!context) {
        print_error(context.error());
        return exit_bad_input;
    }
    auto renderer = stage::OffscreenRenderer::create(*loaded, width, height);
    if (!renderer) {
        print_error(renderer.error());
        return exit_bad_input;
    }
    if (Status drawn = renderer->draw({.time = options.time.value_or(0.0), .post = std::nullopt});
        !drawn) {
        print_error(drawn.error());
        return exit_bad_input;
    }
    const std::optional<stage::PickHit> hit = renderer->stage().pick(x, y);
    std::ostringstream text;
    if (hit) {
        write_hit(text, s, *hit);
    } else {
        text << "null\n";
    }
    std::cout << text.str();
    std::cout.flush();
    if (!std::cout) {
        return fail("cannot write to stdout");
    }
    return 0;
}

} // namespace orrery::engine
