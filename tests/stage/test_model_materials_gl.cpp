// An OBJ's MTL materials drawn under OSMesa: each part with its own emissive colour and its own
// map_Kd texture, and the XML's <color> / <texture> replacing them. The pixel values follow from
// the lighting formula: under an empty <lights/> (global ambient 1, no light) a fragment is
// ambient * Ka + Ke, times the texture; with Ka = 0 that is Ke * texture exactly (0 and 1 survive
// the sRGB decode and encode unchanged). The XML's default ambient 50/255 comes back as 50 after
// decode, light and encode; +-1 allows for the 8-bit rounding of the two conversions.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <orrery/render/color.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>

#include <orrery/testing/gltf_fixtures.hpp>

#include "model_files.hpp"

using namespace orrery;
using namespace orrery::stage;
using namespace orrery::stage::testing;
using Pixel = render::Image::Pixel;

namespace {

// Column of x = -2.25 (the left quad's middle) and x = 2.25 (the right's) on a 64 px picture
// that spans x = -5..5: 32 -+ 2.25 / 5 * 32.
constexpr int left_x = 18;
constexpr int right_x = 46;
constexpr int row = 32;

bool near(Pixel a, Pixel b) {
    const auto close = [](int u, int v) { return std::abs(u - v) <= 1; };
    return close(a.r, b.r) && close(a.g, b.g) && close(a.b, b.b);
}

render::Image draw_model(const std::string& name, const std::string& model_xml) {
    const auto dir = scratch_dir(name);
    write_two_part_obj(dir);
    write_text(dir / "scene.xml", lit_scene_text(model_xml));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    auto image = render_offscreen(*loaded, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    return std::move(image).value();
}

} // namespace

TEST_CASE("an OBJ's parts are drawn with their MTL materials and map_Kd - the XML overrides") {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());

    const render::Image own = draw_model("obj_gl_own", "      <model file=\"two.obj\"/>\n");
    CHECK(own.at(left_x, row) == Pixel{255, 0, 0, 255});  // Ke 1 0 0
    CHECK(own.at(right_x, row) == Pixel{0, 255, 0, 255}); // Ke 1 1 1 times green.png
    CHECK(own.at(32, row) == Pixel{0, 0, 0, 255});        // the gap between the parts
    CHECK(own.at(left_x, 2) == Pixel{0, 0, 0, 255});      // beyond z = -3

    // <color>: every part gets the XML's material (ambient 50/255 under ambient light 1, plus
    // emissive blue); the textured part keeps green.png, which keeps only green.
    const render::Image colored =
        draw_model("obj_gl_color", "      <model file=\"two.obj\"><color><emissive R=\"0\" "
                                   "G=\"0\" B=\"255\"/></color></model>\n");
    CHECK(near(colored.at(left_x, row), Pixel{50, 50, 255, 255}));
    CHECK(near(colored.at(right_x, row), Pixel{0, 50, 0, 255}));

    // <texture>: the file's materials with the XML's white texture on every part.
    const render::Image textured =
        draw_model("obj_gl_texture", "      <model file=\"two.obj\"><texture "
                                     "file=\"white.png\"/></model>\n");
    CHECK(textured.at(left_x, row) == Pixel{255, 0, 0, 255});
    CHECK(textured.at(right_x, row) == Pixel{255, 255, 255, 255});
}

TEST_CASE("a .glb's embedded base colour texture is decoded and drawn like a scene texture") {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const auto dir = scratch_dir("glb_gl_texture");
    REQUIRE(write_png(flat_image({0, 255, 0, 255}), dir / "green.png").ok());
    const std::string png = orrery::testing::read_text(dir / "green.png");
    // The square of gltf_fixtures.hpp (x, z in [-1, 1]) scaled by its node to x in [-3, 3],
    // black base colour (so no ambient: b / 4 = 0) and white emission, times the texture: the
    // green of the PNG, exactly (a linear 1 stays 255). The blue part's base colour is linear
    // 0.5 with metallic 1: diffuse 0, ambient 0.125, so under ambient light 1 it shows
    // linear 0.125 = sRGB 99 (+-1), the XML's colour rule not applied to glTF's linear factors.
    orrery::testing::GltfSquare g;
    g.nodes = R"([{"mesh":0,"scale":[3,1,3]}])";
    g.materials = R"([{"name":"Lit","emissiveFactor":[1,1,1],"pbrMetallicRoughness":{)"
                  R"("baseColorFactor":[0,0,0,1],"baseColorTexture":{"index":0}}}])";
    g.extra = R"(,"textures":[{"source":0}],"images":[{"mimeType":"image/png","bufferView":4}])";
    write_text(dir / "tile.glb", orrery::testing::glb_square(g, png));
    orrery::testing::GltfSquare blue;
    blue.nodes = R"([{"mesh":0,"translation":[0,0,-4]}])";
    blue.materials = R"([{"name":"Blue","pbrMetallicRoughness":{"baseColorFactor":)"
                     R"([0,0,0.5,1],"metallicFactor":1,"roughnessFactor":1}}])";
    write_text(dir / "blue.gltf", orrery::testing::gltf_square(blue));
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"tile.glb\"/>\n"
                                                 "      <model file=\"blue.gltf\"/>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    REQUIRE(loaded->scene.textures.size() == 1);
    CHECK(loaded->scene.textures[0].file == "tile.glb: images[0]");
    auto image = render_offscreen(*loaded, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    CHECK(image->at(32, 32) == Pixel{0, 255, 0, 255});
    CHECK(image->at(8, 32) == Pixel{0, 0, 0, 255}); // x = -3.75: beyond the scaled tile
    // z = -4 is 4 / 5 * 32 = 25.6 rows above the centre.
    CHECK(near(image->at(32, 6), Pixel{0, 0, 99, 255}));
}

TEST_CASE("glTF alpha modes: a blended part over an opaque one, a masked part dropped or drawn") {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const auto dir = scratch_dir("gltf_gl_alpha");
    // Emissive squares (black base colour: no ambient), so each shows its emissive colour:
    //  - red.gltf, opaque, at y = 0, x, z in [-3, 3];
    //  - blue.gltf, BLEND with alpha 0.25, at y = 1 (in front of the red one, drawn after it in
    //    any case): linear 0.25 blue + 0.75 red = sRGB (225, 0, 137) where they overlap;
    //  - two MASK squares (cutoff 0.5) at z = -4: alpha 0.4 is dropped (black), 0.6 drawn (green).
    const auto square = [&](const std::string& name, const std::string& node,
                            const std::string& material) {
        orrery::testing::GltfSquare g;
        g.nodes = "[{\"mesh\":0," + node + "}]";
        g.materials = "[" + material + "]";
        write_text(dir / name, orrery::testing::gltf_square(g));
    };
    const std::string black = R"("pbrMetallicRoughness":{"baseColorFactor":[0,0,0,)";
    square("red.gltf", R"("scale":[3,1,3])", R"({"emissiveFactor":[1,0,0],)" + black + "1]}}");
    square("blue.gltf", R"("translation":[1.5,1,0],"scale":[1,1,1])",
           R"({"emissiveFactor":[0,0,1],"alphaMode":"BLEND",)" + black + "0.25]}}");
    square("dropped.gltf", R"("translation":[-2,0,-4],"scale":[0.8,1,0.8])",
           R"({"emissiveFactor":[0,1,0],"alphaMode":"MASK",)" + black + "0.4]}}");
    square("kept.gltf", R"("translation":[2,0,-4],"scale":[0.8,1,0.8])",
           R"({"emissiveFactor":[0,1,0],"alphaMode":"MASK",)" + black + "0.6]}}");
    // The blended square first in the file: the renderer still draws it after the opaque one.
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"blue.gltf\"/>\n"
                                                 "      <model file=\"red.gltf\"/>\n"
                                                 "      <model file=\"dropped.gltf\"/>\n"
                                                 "      <model file=\"kept.gltf\"/>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    auto image = render_offscreen(*loaded, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    // Columns: x = -2 -> 32 - 2 / 5 * 32 = 19.2; x = 1.5 seen from y = 5 at height 1: the square
    // is 4 units from the camera, x / 4 * 32 = 12 px right of centre, so x = 1.5 -> 44.
    CHECK(image->at(20, 32) == Pixel{255, 0, 0, 255}); // red alone
    CHECK(near(image->at(44, 32), Pixel{225, 0, 137, 255}));
    CHECK(image->at(19, 6) == Pixel{0, 0, 0, 255});   // alpha 0.4 < 0.5: not drawn
    CHECK(image->at(45, 6) == Pixel{0, 255, 0, 255}); // alpha 0.6: drawn, opaque
}

namespace {

// The display byte a linear value shows as after the sRGB resolve.
int shown(float linear) {
    return static_cast<int>(std::lround(255.0f * render::linear_to_srgb(linear)));
}

// Whether `got` is within 1 of the bytes that the linear colour `expected` shows as.
bool shows(Pixel got, glm::vec3 expected) {
    const auto close = [](int u, int v) { return std::abs(u - v) <= 1; };
    INFO("got (" << int(got.r) << ", " << int(got.g) << ", " << int(got.b) << "), expected ("
                 << shown(expected.r) << ", " << shown(expected.g) << ", " << shown(expected.b)
                 << ")");
    return close(got.r, shown(expected.r)) && close(got.g, shown(expected.g)) &&
           close(got.b, shown(expected.b));
}

glm::vec3 decoded(Pixel p) {
    return render::srgb_to_linear(glm::vec3(p.r, p.g, p.b) / 255.0f);
}

} // namespace

TEST_CASE("an MTL map_Ke as Blender writes it: Ke times the texture, not dimmed by map_Kd") {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const auto dir = scratch_dir("mtl_gl_map_ke");
    // Blender 4's OBJ exporter: map_Kd and map_Ke in a textures folder beside the .obj, Ke the
    // emission colour (times the strength), Ka 1 (Blender's default, ambient light is 1 here).
    const Pixel base{255, 0, 0, 255};
    const Pixel glow{128, 255, 64, 255};
    write_text(dir / "lamp.obj", "# Blender 4.0.2\n# www.blender.org\nmtllib lamp.mtl\n"
                                 "o Lamp\nv -3 0 3\nv 3 0 3\nv 3 0 -3\nv -3 0 -3\n"
                                 "vn -0.0000 1.0000 -0.0000\n"
                                 "vt 0.000000 0.000000\nvt 1.000000 0.000000\n"
                                 "vt 1.000000 1.000000\nvt 0.000000 1.000000\n"
                                 "s 0\nusemtl Lamp\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
    write_text(dir / "lamp.mtl", "# Blender 4.0.2 MTL File: 'None'\n# www.blender.org\n\n"
                                 "newmtl Lamp\nNs 250.000000\nKa 0.000000 0.000000 0.000000\n"
                                 "Kd 0.000000 0.000000 0.000000\nKs 0.500000 0.500000 0.500000\n"
                                 "Ke 1.000000 0.500000 1.000000\nNi 1.450000\nd 1.000000\n"
                                 "illum 2\nmap_Kd textures/base.png\nmap_Ke textures/glow.png\n");
    std::filesystem::create_directories(dir / "textures");
    REQUIRE(write_png(flat_image(base), dir / "textures/base.png").ok());
    REQUIRE(write_png(flat_image(glow), dir / "textures/glow.png").ok());
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"lamp.obj\"/>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    REQUIRE(loaded->scene.textures.size() == 2);
    REQUIRE(loaded->models[0].parts.size() == 1);
    CHECK(loaded->models[0].parts[0].emissive_texture == 1u);
    auto image = render_offscreen(*loaded, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    // Ka = Kd = 0: the lit colour is 0 (times map_Kd), the emission Ke (a display value, decoded
    // like the XML's colours) times map_Ke's texel, decoded.
    const glm::vec3 ke = render::srgb_to_linear(glm::vec3(1.0f, 0.5f, 1.0f));
    CHECK(shows(image->at(32, 32), ke * decoded(glow)));
    // The fixed-function rule would have given (0 + Ke) * map_Kd: red only.
    CHECK(image->at(32, 32).g > 100);
    // A <color> on the <model> replaces the file's material, its emissive texture with it.
    write_text(dir / "colored.xml",
               lit_scene_text("      <model file=\"lamp.obj\"><color><ambient R=\"0\" G=\"0\" "
                              "B=\"0\"/><emissive R=\"0\" G=\"0\" B=\"255\"/></color></model>\n"));
    auto colored = load_scene(dir / "colored.xml");
    REQUIRE_MESSAGE(colored.ok(), colored.error().describe());
    auto recolored = render_offscreen(*colored, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(recolored.ok(), recolored.error().describe());
    CHECK(recolored->at(32, 32) == Pixel{0, 0, 0, 255}); // (0 + blue) * map_Kd's red
}

TEST_CASE("a glTF emissiveTexture as Blender writes it, with KHR_materials_emissive_strength") {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const auto dir = scratch_dir("gltf_gl_emissive_texture");
    const Pixel base{0, 0, 255, 255};
    const Pixel glow{64, 128, 0, 255};
    REQUIRE(write_png(flat_image(base), dir / "base.png").ok());
    REQUIRE(write_png(flat_image(glow), dir / "glow.png").ok());
    // The shape of Blender 4's glTF exporter: the Principled BSDF's extensions (specular, ior:
    // not read, warned), the emission strength as KHR_materials_emissive_strength, a sampler.
    orrery::testing::GltfSquare g;
    g.nodes = R"([{"mesh":0,"name":"Screen","scale":[3,1,3]}])";
    g.materials = R"([{"emissiveFactor":[1,1,1],"emissiveTexture":{"index":1},"extensions":{)"
                  R"("KHR_materials_emissive_strength":{"emissiveStrength":2},)"
                  R"("KHR_materials_specular":{"specularColorFactor":[2,2,2]},)"
                  R"("KHR_materials_ior":{"ior":1.45}},"name":"Screen","pbrMetallicRoughness":{)"
                  R"("baseColorTexture":{"index":0},"metallicFactor":0,"roughnessFactor":0.5}}])";
    g.extra = R"(,"extensionsUsed":["KHR_materials_specular","KHR_materials_ior",)"
              R"("KHR_materials_emissive_strength"],)"
              R"("samplers":[{"magFilter":9729,"minFilter":9987}],)"
              R"("textures":[{"sampler":0,"source":0},{"sampler":0,"source":1}],)"
              R"("images":[{"mimeType":"image/png","name":"base","uri":"base.png"},)"
              R"({"mimeType":"image/png","name":"glow","uri":"glow.png"}])";
    write_text(dir / "screen.gltf", orrery::testing::gltf_square(g));
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"screen.gltf\"/>\n"));
    const LoadReport report = load_scene_report(dir / "scene.xml");
    REQUIRE(report.ok());
    // Only the two extensions Orrery does not read are warned about; the emissive texture is
    // drawn, so not warned.
    REQUIRE(report.warnings.size() == 2);
    CHECK(report.warnings[0].message.find("'KHR_materials_specular' is not read") !=
          std::string::npos);
    CHECK(report.warnings[1].message.find("'KHR_materials_ior' is not read") != std::string::npos);
    auto image = render_offscreen(*report.scene, {.post = std::nullopt}, 64, 64);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    // Under ambient light 1 and no light: ambient (b / 4 = 0.25, times the base colour texture)
    // plus emissiveFactor x strength x the emissive texel, all linear.
    const glm::vec3 expected = 0.25f * decoded(base) + 2.0f * decoded(glow);
    CHECK(shows(image->at(32, 32), expected));
}
