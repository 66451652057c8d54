// engine --headless --gl egl|osmesa|auto: on Mesa's llvmpipe both backends render the same
// pixels (the same rasteriser behind two context libraries), so the PNG files are byte for byte
// equal; and the backend's name is checked before anything is rendered. Skips, saying why, when a
// backend cannot be opened here or is not llvmpipe (a GPU need not match the CPU bit for bit).

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/testing/files.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;
using orrery::render::GlBackend;
using orrery::testing::read_text;
using orrery::testing::run_program;

namespace {

const std::string engine = ORRERY_PROGRAM_ENGINE;

// Whether `backend` opens here on llvmpipe; else why not (the context is closed again, so the
// engine's own context is the only one).
std::string llvmpipe_or_why(GlBackend backend) {
    auto context = orrery::render::HeadlessContext::create(8, 8, backend);
    if (!context) {
        return context.error().describe();
    }
    if (context->renderer_string().find("llvmpipe") == std::string::npos) {
        return "renderer is " + context->renderer_string() + ", not llvmpipe";
    }
    return {};
}

// Lit, textured-free scene through the whole default pipeline (HDR, bloom, tone mapping): a box
// and a sphere under a point light, at 96x96.
fs::path write_scene(const fs::path& dir) {
    REQUIRE(
        orrery::geometry::write_model(orrery::geometry::sphere(1.0f, 24, 12), dir / "s.3d").ok());
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.5f, 2), dir / "b.3d").ok());
    orrery::testing::write_text(
        dir / "scene.xml",
        orrery::testing::scene_text(
            "    <models><model file=\"b.3d\"><color><emissive R=\"40\" G=\"10\" B=\"0\"/>"
            "</color></model></models>\n"
            "    <group><transform><translate x=\"0\" y=\"1.6\" z=\"0\"/></transform>\n"
            "      <models><model file=\"s.3d\"><color><diffuse R=\"200\" G=\"220\" B=\"255\"/>"
            "<specular R=\"255\" G=\"255\" B=\"255\"/><shininess value=\"60\"/></color>"
            "</model></models>\n"
            "    </group>\n",
            "  <lights><light type=\"point\" posx=\"3\" posy=\"6\" posz=\"2\"/></lights>\n"));
    return dir / "scene.xml";
}

} // namespace

TEST_CASE("engine --gl egl and --gl osmesa write identical PNGs on llvmpipe") {
    for (GlBackend b : {GlBackend::Egl, GlBackend::OSMesa}) {
        if (const std::string why = llvmpipe_or_why(b); !why.empty()) {
            MESSAGE("skipped: " << orrery::render::gl_backend_name(b) << ": " << why);
            return;
        }
    }
    const fs::path dir = orrery::testing::scratch_dir("gl_backends");
    const fs::path scene = write_scene(dir);
    for (const char* flags : {"", "--no-postfx --wireframe --axes --normals"}) {
        CAPTURE(std::string(flags));
        std::string png[2];
        int i = 0;
        for (const char* gl : {"egl", "osmesa"}) {
            const fs::path out = dir / (std::string(gl) + ".png");
            fs::remove(out);
            const auto r = run_program({"/bin/sh", "-c",
                                        "exec '" + engine + "' '" + scene.string() +
                                            "' --headless --size 96x96 --gl " + gl + " " + flags +
                                            " -o '" + out.string() + "'"});
            REQUIRE_MESSAGE(r.status == 0, r.err);
            png[i++] = read_text(out);
        }
        REQUIRE(png[0].size() > 100);
        CHECK(png[0] == png[1]);
    }
}

TEST_CASE("engine --gl: a name that is no backend, in the option or ORRERY_GL, exits with 2") {
    const fs::path dir = orrery::testing::scratch_dir("gl_backend_errors");
    const fs::path scene = write_scene(dir);
    const fs::path out = dir / "out.png";
    auto r =
        run_program({engine, scene.string(), "--headless", "--gl", "vulkan", "-o", out.string()});
    CHECK(r.status == 2);
    CHECK(r.err.find("--gl") != std::string::npos);
    orrery::testing::RunOptions bad_env;
    bad_env.set_env = {{"ORRERY_GL", "vulkan"}};
    r = run_program({engine, scene.string(), "--headless", "-o", out.string()}, bad_env);
    CHECK(r.status == 2);
    CHECK(r.err.find("ORRERY_GL") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    // --gl wins over ORRERY_GL.
    r = run_program({engine, scene.string(), "--headless", "--gl", "auto", "-o", out.string()},
                    bad_env);
    CHECK_MESSAGE(r.status == 0, r.err);
    CHECK(fs::exists(out));
}

#ifdef ORRERY_PROGRAM_GLINFO
TEST_CASE("orrery-glinfo lists every backend with its vendor, renderer and version") {
    const auto r = run_program({ORRERY_PROGRAM_GLINFO});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    for (GlBackend b : orrery::render::compiled_gl_backends()) {
        const std::string name(orrery::render::gl_backend_name(b));
        CAPTURE(name);
        const std::size_t at = r.out.find(name + ":\n");
        REQUIRE(at != std::string::npos);
        auto context = orrery::render::HeadlessContext::create(8, 8, b);
        if (!context) {
            CHECK(r.out.find("not available", at) != std::string::npos);
            continue;
        }
        // What this process sees is what the program printed.
        CHECK(r.out.find("GL_VENDOR:   " + context->vendor_string(), at) != std::string::npos);
        CHECK(r.out.find("GL_RENDERER: " + context->renderer_string(), at) != std::string::npos);
        CHECK(r.out.find("GL_VERSION:  " + context->version_string(), at) != std::string::npos);
    }
    CHECK(r.out.find("\nauto: ") != std::string::npos);
    const fs::path out = orrery::testing::scratch_dir("glinfo") / "pattern.png";
    const auto drawn = run_program({ORRERY_PROGRAM_GLINFO, "--gl",
                                    std::string(orrery::render::gl_backend_name(
                                        orrery::render::compiled_gl_backends().back())),
                                    out.string()});
    CHECK_MESSAGE(drawn.status == 0, drawn.err);
    CHECK(fs::exists(out));
    CHECK(run_program({ORRERY_PROGRAM_GLINFO, "--gl", "vulkan"}).status == 2);
}
#endif
