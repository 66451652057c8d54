// GL infrastructure: RAII handles, shader compilation with file:line errors and #define
// variants, texture buffers, render targets, texture decoding.

#include <doctest/doctest.h>

#include <glad/gl.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include <orrery/render/buffer.hpp>
#include <orrery/render/debug_output.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/shader.hpp>
#include <orrery/render/texture_array.hpp>

using namespace orrery;
using namespace orrery::render;

namespace {
HeadlessContext context(int size = 16) {
    auto ctx = HeadlessContext::create(size, size);
    REQUIRE_MESSAGE(ctx.ok(), ctx.error().describe());
    return std::move(ctx).value();
}
} // namespace

static_assert(!std::is_copy_constructible_v<GlBuffer> && !std::is_copy_assignable_v<GlBuffer>);
static_assert(std::is_nothrow_move_constructible_v<GlBuffer> &&
              std::is_nothrow_move_assignable_v<GlBuffer>);
static_assert(!std::is_copy_constructible_v<Program> && std::is_move_constructible_v<Program>);
static_assert(!std::is_copy_constructible_v<RenderTarget>);

TEST_CASE("GlObject owns its name: moves transfer it, destruction deletes it, labels stick") {
    auto ctx = context();
    GLuint name = 0;
    {
        GlBuffer a = GlBuffer::create("my buffer");
        name = a.id();
        REQUIRE(name != 0);
        CHECK(glIsBuffer(name) == GL_TRUE);
        char label[32] = {};
        GLsizei length = 0;
        glGetObjectLabel(GL_BUFFER, name, sizeof label, &length, label);
        CHECK(std::string(label, static_cast<std::size_t>(length)) == "my buffer");

        GlBuffer b = std::move(a);
        CHECK(a.id() == 0); // NOLINT(bugprone-use-after-move): the moved-from state is specified
        CHECK(b.id() == name);
        GlBuffer c;
        c = std::move(b);
        CHECK(c.id() == name);
        CHECK(glIsBuffer(name) == GL_TRUE);
    }
    CHECK(glIsBuffer(name) == GL_FALSE);

    GlTexture texture = GlTexture::create("t", GL_TEXTURE_2D);
    const GLuint texture_name = texture.id();
    texture = GlTexture::create("u", GL_TEXTURE_2D); // assignment deletes the old one
    CHECK(glIsTexture(texture_name) == GL_FALSE);
    CHECK(glIsTexture(texture.id()) == GL_TRUE);
}

TEST_CASE("assemble_shader puts defines after #version and restores line numbers") {
    const std::vector<std::string> defines{"A", "B 3"};
    const std::string text = detail::assemble_shader("#version 450 core\nline2\nline3\n", defines);
    CHECK(text == "#version 450 core\n#define A\n#define B 3\n#line 2\nline2\nline3\n");
}

TEST_CASE("driver logs are rewritten to file:line") {
    int line = 0;
    CHECK(detail::rewrite_shader_log("0:12(5): error: `x' undeclared", "render/mesh.frag", line) ==
          "render/mesh.frag:12: error: `x' undeclared");
    CHECK(line == 12);
    CHECK(detail::rewrite_shader_log("ERROR: 0:7: 'y' : undeclared identifier", "a.vert", line) ==
          "a.vert:7: error: 'y' : undeclared identifier");
    CHECK(line == 7);
    CHECK(detail::rewrite_shader_log("no location here", "a.vert", line) == "no location here");
    CHECK(line == 0);
}

TEST_CASE("a shader error names the file and the line of the mistake, defines included") {
    auto ctx = context();
    const ShaderSource sources[] = {
        {"ok.vert", "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n"},
        {"broken.frag",
         "#version 450 core\nout vec4 c;\n\nvoid main() {\n    c = undefined_thing;\n}\n"},
        {"variant.frag",
         "#version 450 core\nout vec4 c;\nvoid main() {\n#ifdef GREEN\n    c = vec4(0, 1, 0, 1);\n"
         "#else\n    c = nope;\n#endif\n}\n"},
    };
    const ShaderLibrary library("test", sources);
    const auto broken = Program::compile(library, {"ok.vert", "broken.frag"});
    REQUIRE_FALSE(broken.ok());
    CHECK(broken.error().file == "test/broken.frag");
    CHECK(broken.error().line == 5); // even though the driver saw extra #define lines
    CHECK(broken.error().describe().find("undefined_thing") != std::string::npos);

    // A define selects a variant: without GREEN the #else branch (line 7) fails.
    const auto without = Program::compile(library, {"ok.vert", "variant.frag"}, {"UNRELATED 1"});
    REQUIRE_FALSE(without.ok());
    CHECK(without.error().line == 7);
    CHECK(without.error().message.find("UNRELATED 1") != std::string::npos);
    const auto with = Program::compile(library, {"ok.vert", "variant.frag"}, {"GREEN"}, "green");
    REQUIRE_MESSAGE(with.ok(), with.error().describe());
    CHECK(glIsProgram(with->id()) == GL_TRUE);

    CHECK_THROWS_AS((void)Program::compile(library, {"missing.vert"}), PreconditionError);
}

TEST_CASE("every embedded render shader compiles and every program links") {
    auto ctx = context();
    const ShaderLibrary& library = render_shaders();
    CHECK(library.name() == "render");
    CHECK(library.find("mesh.frag") != nullptr);
    CHECK(library.find("mesh.frag")->text.starts_with("#version 450 core"));
    for (const auto& files :
         std::vector<std::vector<std::string_view>>{{"mesh.vert", "mesh.frag"},
                                                    {"mesh.vert", "mesh.geom", "mesh.frag"},
                                                    {"normals.vert", "normals.geom", "color.frag"},
                                                    {"lines.vert", "lines.frag"},
                                                    {"fullscreen.vert", "resolve.frag"},
                                                    {"sky.vert", "sky.frag"},
                                                    {"shadow_depth.vert", "shadow_depth.frag"}}) {
        const auto program = Program::compile(library, files);
        CHECK_MESSAGE(program.ok(), (program.ok() ? "" : program.error().describe()));
    }
    // The shadow pass's depth programs, which can draw impostors (impostor.vert linked in).
    const std::vector<std::string_view> depth{"shadow_depth.vert", "impostor.vert",
                                              "shadow_depth.frag"};
    const std::vector<std::string> depth_defines{"IMPOSTOR", "LINEAR_DEPTH"};
    const auto shadow_depth = Program::compile(library, std::span(depth), std::span(depth_defines));
    CHECK_MESSAGE(shadow_depth.ok(), (shadow_depth.ok() ? "" : shadow_depth.error().describe()));
    // The lit mesh program's variants (renderer.cpp): shadows.frag is linked with SHADOWS; the
    // light counts compiled in.
    const std::vector<std::string_view> lit{"mesh.vert", "mesh.frag", "shadows.frag"};
    const std::vector<std::string> counts{"SHADOWS", "EMISSIVE_TEXTURES", "POINT_LIGHTS 2",
                                          "DIRECTIONAL_LIGHTS 0", "SPOT_LIGHTS 16"};
    const auto counted = Program::compile(library, std::span(lit), std::span(counts));
    CHECK_MESSAGE(counted.ok(), (counted.ok() ? "" : counted.error().describe()));
    for (const std::vector<std::string>& defines : std::vector<std::vector<std::string>>{
             {"SHADOWS"}, {"IMPOSTOR"}, {"IMPOSTOR", "SHADOWS"}}) {
        // impostor.vert with IMPOSTOR, as the renderer links it.
        std::vector<std::string_view> linked{"mesh.vert", "mesh.frag", "shadows.frag"};
        std::vector<std::string_view> alone{"mesh.vert", "mesh.frag"};
        if (defines.front() == "IMPOSTOR") {
            linked.emplace_back("impostor.vert");
            alone.emplace_back("impostor.vert");
        }
        const auto program = Program::compile(library, std::span(linked), std::span(defines));
        const auto without = Program::compile(library, std::span(alone), std::span(defines));
        const bool shadows = defines.back() == "SHADOWS";
        CHECK_MESSAGE(program.ok() == shadows, defines.back());
        CHECK_MESSAGE(without.ok() == !shadows, defines.back());
    }
}

TEST_CASE("a texture buffer round-trips vec4 texels through texelFetch, and grows") {
    auto ctx = context(8);
    const ShaderSource sources[] = {
        {"fetch.vert", "#version 450 core\nconst vec2 p[3] = vec2[](vec2(-1,-1), vec2(3,-1), "
                       "vec2(-1,3));\nvoid main() { gl_Position = vec4(p[gl_VertexID], 0, 1); }\n"},
        {"fetch.frag", "#version 450 core\nlayout(binding = 3) uniform samplerBuffer b;\n"
                       "out vec4 c;\nvoid main() { c = texelFetch(b, int(gl_FragCoord.x) + "
                       "8 * int(gl_FragCoord.y)); }\n"},
    };
    const auto program = Program::from_sources(sources);
    REQUIRE_MESSAGE(program.ok(), program.error().describe());
    auto target = RenderTarget::create({.width = 8,
                                        .height = 8,
                                        .colors = {ColorFormat::Rgba32F},
                                        .depth = false,
                                        .linear_filter = false,
                                        .label = "t"});
    REQUIRE(target.ok());
    TextureBuffer buffer = TextureBuffer::create("texels");
    std::vector<glm::vec4> texels(64);
    for (std::size_t i = 0; i < texels.size(); ++i) {
        const auto f = static_cast<float>(i);
        texels[i] = {f, -f, f * 0.5f, 1000.0f + f};
    }
    buffer.update(std::span(texels).first(10)); // small first, then grow past the capacity
    buffer.update(texels);
    CHECK(buffer.capacity_texels() >= 64);
    buffer.bind(3);
    GlVertexArray vao = GlVertexArray::create("empty");
    target->bind();
    program->use();
    glBindVertexArray(vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const auto pixels = target->read_float();
    // read_float is top row first: GL row y is image row 7 - y.
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const glm::vec4 expected = texels[static_cast<std::size_t>(x + 8 * y)];
            const glm::vec4 got = pixels[static_cast<std::size_t>((7 - y) * 8 + x)];
            CHECK(got == expected);
        }
    }
}

TEST_CASE("render targets are complete, clear, and keep HDR values above 1") {
    auto ctx = context();
    auto target = RenderTarget::create({.width = 5,
                                        .height = 3,
                                        .colors = {ColorFormat::Rgba16F, ColorFormat::Rgba8},
                                        .depth = true,
                                        .label = "two attachments"});
    REQUIRE_MESSAGE(target.ok(), target.error().describe());
    CHECK(target->color_count() == 2);
    target->clear({4.0f, 0.5f, -1.0f, 1.0f});
    const auto hdr = target->read_float(0);
    REQUIRE(hdr.size() == 15);
    CHECK(hdr[7] == glm::vec4(4.0f, 0.5f, -1.0f, 1.0f));
    const Image ldr = target->read_rgba8(1);
    CHECK(ldr.at(4, 2) == Image::Pixel{255, 128, 0, 255});
    CHECK_THROWS_AS((void)RenderTarget::create({.width = 0, .height = 4}), PreconditionError);
    CHECK_THROWS_AS((void)target->color_texture(2), PreconditionError);
}

TEST_CASE("GL debug output reports a GL error where it happens, and take_gl_errors() empties") {
    auto ctx = context();
    if (!gl_debug_default()) {
        MESSAGE("skipped: debug output is off in Release builds");
        return;
    }
    REQUIRE(take_gl_errors().empty());
    // Binding a texture name that was never generated is GL_INVALID_OPERATION in a core context.
    glBindTexture(GL_TEXTURE_2D, 987654u);
    const std::vector<std::string> errors = take_gl_errors();
    REQUIRE(errors.size() == 1);
    CHECK(errors[0].find("api") != std::string::npos);
    CHECK(take_gl_errors().empty()); // taken: gl_main.cpp will not fail this test for it
    CHECK(glGetError() == GL_INVALID_OPERATION);
}

TEST_CASE("resize_srgb averages in linear light") {
    // A 2x1 image black | white shrinks to one pixel of half the *linear* light: sRGB 188, not
    // the 128 a naive byte average gives.
    Image image(2, 1);
    image.set(0, 0, {0, 0, 0, 255});
    image.set(1, 0, {255, 255, 255, 255});
    const Image small = resize_srgb(image, 1, 1);
    CHECK(std::abs(int(small.at(0, 0).r) - 188) <= 2);
}

TEST_CASE("mip_chain_srgb halves each level in linear light down to 1x1") {
    // 6x4 (the asteroid-sized case): 3x2, 1x1 (odd widths repeat their last column).
    Image image(6, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 6; ++x) {
            const std::uint8_t v = x % 2 == 0 ? 0 : 255; // black | white columns
            image.set(x, y, {v, v, v, static_cast<std::uint8_t>(y < 2 ? 255 : 0)});
        }
    }
    const std::vector<Image> chain = mip_chain_srgb(image);
    REQUIRE(chain.size() == 3);
    CHECK(mip_level_count(6, 4) == 3);
    CHECK(chain[0] == image);
    CHECK(chain[1].width == 3);
    CHECK(chain[1].height == 2);
    CHECK(chain[2].width == 1);
    CHECK(chain[2].height == 1);
    // Half the linear light of white: sRGB 187.5 -> 188 (the exact curve, tables of 16 bits).
    CHECK(chain[1].at(0, 0).r == 188);
    CHECK(chain[1].at(2, 1).g == 188);
    // Alpha is averaged as it is: rows 0-1 opaque, rows 2-3 clear.
    CHECK(chain[1].at(1, 0).a == 255);
    CHECK(chain[1].at(1, 1).a == 0);
    // Level 2 from 3x2: columns 0-1 (both 188) and rows 0-1: alpha (255 + 0) / 2 rounded up.
    CHECK(chain[2].at(0, 0).r == 188);
    CHECK(chain[2].at(0, 0).a == 128);
    // A flat colour stays exactly itself at every level.
    Image flat(5, 3);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 5; ++x) {
            flat.set(x, y, {10, 120, 250, 77});
        }
    }
    for (const Image& level : mip_chain_srgb(flat)) {
        CHECK(level.at(level.width - 1, level.height - 1) == Image::Pixel{10, 120, 250, 77});
    }
    CHECK_THROWS_AS((void)mip_chain_srgb(Image(0, 0)), PreconditionError);
}

TEST_CASE("upload_mesh rejects a broken mesh with the broken invariant") {
    auto ctx = context();
    geometry::MeshData mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
    mesh.indices = {0, 1, 2};
    const GpuMesh gpu = upload_mesh(mesh, "triangle");
    CHECK(gpu.index_count() == 3);
    CHECK(gpu.vertex_count() == 3);
    CHECK(glIsVertexArray(gpu.vertex_array()) == GL_TRUE);
    mesh.indices = {0, 1, 3};
    CHECK_THROWS_AS((void)upload_mesh(mesh, "broken"), PreconditionError);
}

TEST_CASE("PassTimer times one frame in `every`: the others run untimed and latest() stays") {
    auto ctx = context();
    CHECK_THROWS_AS((void)PassTimer::create(3, PassClock::Gpu, 0), PreconditionError);
    for (const PassClock clock : {PassClock::Gpu, PassClock::Wall}) {
        CAPTURE(static_cast<int>(clock));
        PassTimer timer = PassTimer::create(2, clock, 3);
        CHECK_FALSE(timer.timing()); // no frame begun yet
        for (int frame = 0; frame < 7; ++frame) {
            CAPTURE(frame);
            const PassTimes before = timer.latest();
            timer.begin_frame();
            CHECK(timer.timing() == (frame % 3 == 0));
            timer.begin(Pass::Scene);
            glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            timer.end(Pass::Scene);
            glFinish();
            const PassTimes& after = timer.wait_frame();
            if (frame % 3 == 0) {
                CHECK(after[Pass::Scene] >= 0.0); // measured (a clear may take 0 ms)
                CHECK(after[Pass::Shadow] < 0.0); // not run
            } else {
                CHECK(after.ms == before.ms); // an untimed frame leaves the last figures
            }
        }
    }
    // Without wait_frame(), latest() shows a timed frame once it is `frames` frames back: with
    // every = 3 and 2 sets, frame 0's times at frame 3 (the next timed one), not only after the
    // sets have gone round.
    for (const int every : {1, 3}) {
        CAPTURE(every);
        PassTimer timer = PassTimer::create(2, PassClock::Wall, every);
        for (int frame = 0; frame < 7; ++frame) {
            CAPTURE(frame);
            timer.begin_frame();
            timer.begin(Pass::Scene);
            glClear(GL_COLOR_BUFFER_BIT);
            timer.end(Pass::Scene);
            glFinish();
            // The first frame at least 2 frames after frame 0 that begin_frame() reads at.
            const int first_read = every == 1 ? 2 : every;
            CHECK((timer.latest()[Pass::Scene] >= 0.0) == (frame >= first_read));
        }
    }
    // every = 1 (the default): every frame is timed.
    PassTimer each = PassTimer::create();
    for (int frame = 0; frame < 3; ++frame) {
        each.begin_frame();
        CHECK(each.timing());
    }
}
