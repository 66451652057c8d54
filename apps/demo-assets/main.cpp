// orrery-demo-assets: builds the parts of the demo scene that are generated rather than committed:
// the planet textures (real maps from an installed Stellarium where present, procedural otherwise)
// and the scene XML with its asteroid belt. Run by the build (scenes/CMakeLists.txt).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include <orrery/render/image.hpp>
#include <orrery/stage/image_file.hpp>

#include <orrery/demo/belt.hpp>
#include <orrery/demo/procedural.hpp>

namespace fs = std::filesystem;

namespace {

// Our texture name -> the file Stellarium's data package ships for it.
const std::map<std::string, std::string> stellarium_files = {
    {"sun", "sun.png"},           {"mercury", "mercury.png"},
    {"venus", "venus.png"},       {"earth", "earth_cmap.png"},
    {"moon", "moon.png"},         {"mars", "mars.png"},
    {"phobos", "phobos.png"},     {"deimos", "deimos.png"},
    {"jupiter", "jupiter.png"},   {"io", "io.png"},
    {"europa", "europa.png"},     {"ganymede", "ganymede.png"},
    {"callisto", "callisto.png"}, {"saturn", "saturn.png"},
    {"titan", "titan.png"},       {"uranus", "uranus.png"},
    {"neptune", "neptune.png"},   {"triton", "triton.png"},
    {"comet", "comet.png"},
};

int fail(const std::string& message) {
    std::fprintf(stderr, "orrery-demo-assets: %s\n", message.c_str());
    return 2;
}

int make_textures(const fs::path& out, int width, int height, const fs::path& stellarium) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) {
        return fail(out.string() + ": cannot create the folder: " + ec.message());
    }
    int real = 0;
    for (const std::string& name : orrery::demo::procedural_texture_names()) {
        const auto procedural = orrery::demo::procedural_texture(name, width, height);
        if (auto s = orrery::stage::write_png(procedural, out / (name + "-procedural.png")); !s) {
            return fail(s.error().describe());
        }
        // NAME.png is the best map we have: Stellarium's, resampled to the common size (the
        // renderer's texture array wants equal layers), or else the procedural one.
        const orrery::render::Image* best = &procedural;
        orrery::render::Image loaded;
        if (const auto file = stellarium_files.find(name); !stellarium.empty() &&
                                                           file != stellarium_files.end() &&
                                                           fs::exists(stellarium / file->second)) {
            auto image = orrery::stage::read_image(stellarium / file->second);
            if (!image) {
                return fail(image.error().describe());
            }
            loaded = orrery::demo::resample(*image, width, height);
            best = &loaded;
            ++real;
        }
        if (auto s = orrery::stage::write_png(*best, out / (name + ".png")); !s) {
            return fail(s.error().describe());
        }
    }
    // The sky: stars-procedural.png always; stars.png is Stellarium's Milky Way where installed.
    const auto stars = orrery::demo::star_field(2048, 1024);
    if (auto s = orrery::stage::write_png(stars, out / "stars-procedural.png"); !s) {
        return fail(s.error().describe());
    }
    const orrery::render::Image* best_sky = &stars;
    orrery::render::Image milky_way;
    if (!stellarium.empty() && fs::exists(stellarium / "milkyway.png")) {
        auto image = orrery::stage::read_image(stellarium / "milkyway.png");
        if (!image) {
            return fail(image.error().describe());
        }
        milky_way = std::move(image).value();
        best_sky = &milky_way;
    }
    if (auto s = orrery::stage::write_png(*best_sky, out / "stars.png"); !s) {
        return fail(s.error().describe());
    }
    std::printf("orrery-demo-assets: %zu textures in %s (%d from %s, the rest procedural)\n",
                orrery::demo::procedural_texture_names().size(), out.string().c_str(), real,
                stellarium.empty() ? "no Stellarium folder" : stellarium.string().c_str());
    return 0;
}

int make_scene(const fs::path& template_path, const fs::path& out,
               const orrery::demo::BeltOptions& belt, const std::string& suffix) {
    std::ifstream in(template_path, std::ios::binary);
    if (!in) {
        return fail(template_path.string() + ": cannot open the scene template");
    }
    std::stringstream text;
    text << in.rdbuf();
    auto expanded = orrery::demo::expand_template(text.str(), template_path.string(), belt, suffix);
    if (!expanded) {
        return fail(expanded.error().describe());
    }
    // Whole or nothing: write next to the target, then rename over it.
    const fs::path temporary = out.string() + ".tmp";
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        file << *expanded;
        if (!file.flush()) {
            fs::remove(temporary);
            return fail(out.string() + ": cannot write the scene");
        }
    }
    std::error_code ec;
    fs::rename(temporary, out, ec);
    if (ec) {
        fs::remove(temporary);
        return fail(out.string() + ": cannot write the scene: " + ec.message());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) try {
    CLI::App app{"Builds the demo scene's generated textures and XML"};
    app.require_subcommand(1);

    auto* textures = app.add_subcommand("textures", "write NAME.png and NAME-procedural.png maps");
    fs::path texture_dir;
    fs::path stellarium;
    int width = 512;
    int height = 256;
    textures->add_option("out", texture_dir, "output folder")->required();
    textures->add_option("--stellarium", stellarium,
                         "Stellarium's texture folder (e.g. /usr/share/stellarium/textures); "
                         "maps found there replace the procedural NAME.png");
    textures->add_option("--width", width, "texture width in pixels")->check(CLI::Range(8, 8192));
    textures->add_option("--height", height, "texture height in pixels")
        ->check(CLI::Range(4, 8192));

    auto* scene = app.add_subcommand("scene", "expand the scene template's asteroid belt");
    fs::path template_path;
    fs::path scene_out;
    orrery::demo::BeltOptions belt;
    std::string suffix;
    scene->add_option("template", template_path, "the hand-written scene (scenes/*.xml)")
        ->required();
    scene->add_option("out", scene_out, "the scene to write")->required();
    scene->add_option("--rocks", belt.rocks, "number of asteroids")->check(CLI::Range(1, 1000000));
    scene->add_option("--seed", belt.seed, "asteroid placement seed");
    scene->add_option(
        "--texture-suffix", suffix,
        "rename every texture and skybox NAME.png to NAME<suffix>.png (e.g. -procedural)");

    CLI11_PARSE(app, argc, argv);
    if (textures->parsed()) {
        return make_textures(texture_dir, width, height, stellarium);
    }
    return make_scene(template_path, scene_out, belt, suffix);
} catch (const std::exception& e) {
    return fail(e.what());
}
