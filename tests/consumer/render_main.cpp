// The render consumer: one lit sphere written as a model file (geometry), read back as a scene
// (scene, stage), drawn headless (render; the backend ORRERY_GL names, else auto) through the
// post-processing (postfx) to OUT.png. Checks that the sphere is in the middle of the picture and
// the corners are the black background.
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/stage/image_file.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

int fail(const orrery::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.describe().c_str());
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer OUT.png\n");
        return 2;
    }
    const fs::path out = argv[1];
    const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    if (auto written = orrery::geometry::write_model(orrery::geometry::sphere(1.0f, 32, 16),
                                                     dir / "sphere.3d");
        !written) {
        return fail(written.error());
    }
    std::ofstream(dir / "sphere.xml") << R"(<world>
  <window width="64" height="64"/>
  <camera>
    <position x="0" y="0" z="4"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights><light type="point" posx="2" posy="2" posz="4"/></lights>
  <group><models><model file="sphere.3d"/></models></group>
</world>
)";
    auto scene = orrery::stage::load_scene(dir / "sphere.xml");
    if (!scene) {
        return fail(scene.error());
    }
    auto context = orrery::render::HeadlessContext::create(64, 64);
    if (!context) {
        return fail(context.error());
    }
    auto image = orrery::stage::render_offscreen(*scene, {}, 64, 64);
    if (!image) {
        return fail(image.error());
    }
    if (auto written = orrery::stage::write_png(*image, out); !written) {
        return fail(written.error());
    }
    auto read = orrery::stage::read_image(out);
    if (!read) {
        return fail(read.error());
    }
    const auto centre = read->at(32, 32);
    const auto corner = read->at(1, 1);
    if (centre.r < 40 || corner.r != 0 || corner.g != 0 || corner.b != 0) {
        std::fprintf(
            stderr, "consumer: no sphere in %s: centre (%d, %d, %d), corner (%d, %d, %d)\n",
            out.string().c_str(), centre.r, centre.g, centre.b, corner.r, corner.g, corner.b);
        return 1;
    }
    std::printf("render: %s (%s, %s): one sphere, centre (%d, %d, %d)\n", out.string().c_str(),
                std::string(orrery::render::gl_backend_name(context->backend())).c_str(),
                context->renderer_string().c_str(), centre.r, centre.g, centre.b);
    return 0;
}
