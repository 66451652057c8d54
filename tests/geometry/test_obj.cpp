// OBJ as people have them: files shaped as Blender, 3ds Max, Maya and web tools write them
// (tests/data/obj/, hand-written after those exporters), materials and their groups, polygons of
// any shape, smoothing groups and angle-weighted normals, and malformed OBJ and MTL input.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include <orrery/geometry/model.hpp>
#include <orrery/geometry/model_file.hpp>

#include "scratch_files.hpp"

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(ORRERY_SOURCE_DIR) / "tests" / "data" / "obj";

fs::path scratch(const std::string& name) {
    return orrery::test::scratch("obj", name);
}
const auto write = orrery::test::write_file;

geo::ModelData must_read(const fs::path& p) {
    auto m = geo::read_obj(p);
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().describe()));
    CHECK(geo::validate(*m).ok());
    return std::move(m.value());
}

geo::ModelData must_parse(const std::string& text) {
    auto m = geo::parse_obj_model(text, "t.obj");
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().describe()));
    CHECK(geo::validate(*m).ok());
    return std::move(m.value());
}

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    return glm::length(a - b) <= eps;
}

// Every triangle faces `normal` (positive area along it); returns the summed area.
double area_along(const geo::MeshData& m, const glm::vec3& normal) {
    double total = 0.0;
    for (std::size_t k = 0; k < m.indices.size(); k += 3) {
        const glm::dvec3 a(m.positions[m.indices[k]]);
        const glm::dvec3 b(m.positions[m.indices[k + 1]]);
        const glm::dvec3 c(m.positions[m.indices[k + 2]]);
        const double along = glm::dot(glm::cross(b - a, c - a), glm::dvec3(normal)) / 2.0;
        CHECK(along > 0.0);
        total += along;
    }
    return total;
}

} // namespace

TEST_CASE("OBJ from Blender 4: quads, one object, two materials, a texture beside the .mtl") {
    const geo::ModelData m = must_read(data / "blender" / "cube.obj");
    CHECK(m.mesh.vertex_count() == 24); // a distinct (v, vt, vn) per face corner
    CHECK(m.mesh.triangle_count() == 12);
    REQUIRE(m.materials.size() == 2);
    CHECK(m.parts ==
          std::vector<geo::MeshPart>{{.first_index = 0, .index_count = 18, .material = 0},
                                     {.first_index = 18, .index_count = 18, .material = 1}});
    const geo::Material& red = m.materials[0];
    CHECK(red.name == "Red");
    CHECK(red.defined);
    CHECK(red.diffuse == glm::vec3(0.8f, 0.046f, 0.021f));
    CHECK(red.ambient == glm::vec3(1.0f));
    CHECK(red.specular == glm::vec3(0.5f));
    CHECK(red.emissive == glm::vec3(0.0f));
    CHECK(red.shininess == 250.0f);
    CHECK(red.opacity == 1.0f);
    CHECK(red.alpha_mode == geo::AlphaMode::Opaque);
    CHECK(red.diffuse_texture.empty());
    CHECK(m.materials[1].name == "Wood");
    CHECK(m.materials[1].diffuse_texture.path ==
          (data / "blender" / "textures" / "checker.png").lexically_normal());
    CHECK(m.materials[1].diffuse_texture.scale == glm::vec2(1.0f));
    CHECK(m.warnings.empty());
    // Blender's "-0.0000 1.0000 -0.0000": the file's normals, per face; the quads keep their
    // diagonal (fan from the first corner): the top face 1 5 7 3 is (1 5 7) (1 7 3).
    CHECK(m.mesh.normals[0] == glm::vec3(-0.0f, 1.0f, -0.0f));
    CHECK(m.mesh.positions[0] == glm::vec3(1, 1, -1));
    CHECK(m.mesh.positions[2] == glm::vec3(-1, 1, 1));
    CHECK(std::vector<std::uint32_t>(m.mesh.indices.begin(), m.mesh.indices.begin() + 6) ==
          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    CHECK(m.mesh.uvs[1] == glm::vec2(0.875f, 0.5f));
    // Closed and outward: the signed volume is the cube's 8.
    double volume = 0.0;
    for (std::size_t k = 0; k < m.mesh.indices.size(); k += 3) {
        const glm::dvec3 a(m.mesh.positions[m.mesh.indices[k]]);
        const glm::dvec3 b(m.mesh.positions[m.mesh.indices[k + 1]]);
        const glm::dvec3 c(m.mesh.positions[m.mesh.indices[k + 2]]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    CHECK(volume == doctest::Approx(8.0));
    // The mesh-only readers give the same mesh without opening the .mtl.
    CHECK(*geo::read_model(data / "blender" / "cube.obj") == m.mesh);
}

TEST_CASE("OBJ from 3ds Max: CRLF, tabs, trailing spaces, 3-component vt, usemtl switching "
          "mid-group, Windows texture paths") {
    const geo::ModelData m = must_read(data / "max" / "pyramid.obj");
    CHECK(m.mesh.vertex_count() == 16);
    CHECK(m.mesh.triangle_count() == 6);
    REQUIRE(m.materials.size() == 2);
    CHECK(m.materials[0].name == "bricks");
    CHECK(m.materials[1].name == "wire_028089177");
    // bricks, wire, bricks, wire, bricks in the file: one run per material, file order inside.
    CHECK(m.parts ==
          std::vector<geo::MeshPart>{{.first_index = 0, .index_count = 12, .material = 0},
                                     {.first_index = 12, .index_count = 6, .material = 1}});
    const geo::Material& wire = m.materials[1];
    CHECK(wire.ambient == glm::vec3(0.1098f, 0.349f, 0.6941f));
    CHECK(wire.diffuse == glm::vec3(0.1098f, 0.349f, 0.6941f));
    CHECK(wire.specular == glm::vec3(0.35f));
    CHECK(wire.shininess == 32.0f);
    CHECK(wire.opacity == 1.0f); // d 1 and Tr 0 agree
    CHECK(wire.diffuse_texture.empty());
    // map_Kd names C:\Users\...\bricks.png: not on this machine, so the bricks.png beside the
    // .mtl is used, with a warning at that line.
    CHECK(m.materials[0].diffuse_texture.path == (data / "max" / "bricks.png").lexically_normal());
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].file == (data / "max" / "pyramid.mtl").lexically_normal().string());
    CHECK(m.warnings[0].line == 16);
    CHECK(m.warnings[0].message == "texture 'C:/Users/artist/Documents/3dsMax/maps/bricks.png' "
                                   "not found; using 'bricks.png' from the library's folder");
    // "vn 0.0000 0.5547 0.8321" (rounded, length 1.00004) is made unit; "vt u v 0" drops w.
    for (const glm::vec3& n : m.mesh.normals) {
        CHECK(glm::length(n) == doctest::Approx(1.0f).epsilon(1e-6));
    }
    CHECK(m.mesh.uvs[0] == glm::vec2(0.0f, 0.0f));
    CHECK(m.mesh.uvs[2] == glm::vec2(1.0f, 1.0f));
    // The base quad (4 3 2 1, facing -Y) and every side face outward.
    CHECK(m.mesh.positions[0] == glm::vec3(-10, 0, -10));
    CHECK(m.mesh.normals[0] == glm::vec3(0, -1, -0.0f));
}

TEST_CASE("OBJ from Maya: g default, s off, shading groups, Kd 0 beside a map_Kd") {
    const geo::ModelData m = must_read(data / "maya" / "scene.obj");
    CHECK(m.mesh.vertex_count() == 8);
    CHECK(m.mesh.triangle_count() == 4);
    REQUIRE(m.materials.size() == 2);
    CHECK(m.materials[0].name == "blinn1SG");
    CHECK(m.materials[0].diffuse == glm::vec3(0.0f));
    CHECK(m.materials[0].specular == glm::vec3(0.5f));
    CHECK(m.materials[0].diffuse_texture.path ==
          (data / "maya" / "sourceimages" / "grid.png").lexically_normal());
    CHECK(m.materials[1].name == "initialShadingGroup");
    CHECK(m.materials[1].diffuse == glm::vec3(0.5f));
    CHECK(m.materials[1].ambient == glm::vec3(0.0f));
    CHECK(m.materials[1].specular == glm::vec3(0.0f)); // not given: the default
    CHECK(m.parts.size() == 2);
    CHECK(m.warnings.empty());
}

TEST_CASE("OBJ from a scanner (MeshLab): vertex colours ignored, normals derived, default "
          "material") {
    const geo::ModelData m = must_read(data / "web" / "tetra_scan.obj");
    CHECK(m.mesh.vertex_count() == 4);
    CHECK(m.mesh.triangle_count() == 4);
    REQUIRE(m.materials.size() == 1);
    CHECK(m.materials[0] == geo::Material{}); // name "", the course's defaults, not defined
    CHECK(m.parts == std::vector<geo::MeshPart>{{.first_index = 0, .index_count = 12}});
    CHECK(m.warnings.empty());
    // A regular tetrahedron: each vertex's angle-weighted normal points away from the centre.
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(near(m.mesh.normals[i], glm::normalize(m.mesh.positions[i])));
        CHECK(m.mesh.uvs[i] == glm::vec2(0.0f));
    }
}

TEST_CASE("OBJ in the old style: two libraries, relative indices, a continued line, a concave "
          "polygon, vp/l/p and free-form lines, an undefined material") {
    const geo::ModelData m = must_read(data / "web" / "oldschool.obj");
    REQUIRE(m.materials.size() == 3);
    CHECK(m.materials[0].name == "stone");
    CHECK(m.materials[0].diffuse == glm::vec3(0.5f, 0.5f, 0.45f));
    CHECK(m.materials[1].name == "metal");            // "usemtl\tmetal   ": trimmed
    CHECK(m.materials[1].diffuse == glm::vec3(0.7f)); // "Kd 0.7": one number is grey
    CHECK(m.materials[1].shininess == 96.0f);
    CHECK(m.materials[2].name == "ghost");
    CHECK_FALSE(m.materials[2].defined);
    CHECK(m.materials[2].diffuse == glm::vec3(200.0f / 255.0f));
    // stone: the hexagon's 4 triangles and the last face; then metal, then ghost.
    CHECK(m.parts ==
          std::vector<geo::MeshPart>{{.first_index = 0, .index_count = 15, .material = 0},
                                     {.first_index = 15, .index_count = 3, .material = 1},
                                     {.first_index = 18, .index_count = 3, .material = 2}});
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].describe() ==
          (data / "web" / "oldschool.obj").string() +
              ":33: material 'ghost' is not defined in the material libraries; drawn with the "
              "default material");
    // The L-shaped hexagon, ear-clipped: 4 triangles, all facing +Y, covering exactly its area
    // (12 = 4 x 4 minus the 2 x 2 notch). A fan from its first corner would cover the notch.
    geo::MeshData floor = m.mesh;
    floor.indices.resize(12);
    CHECK(area_along(floor, glm::vec3(0, 1, 0)) == doctest::Approx(12.0));
    for (const std::uint32_t i : floor.indices) {
        CHECK(near(floor.normals[i], glm::vec3(0, 1, 0)) == (floor.positions[i] != glm::vec3(0)));
    }
    // The metal triangle's corners use vt -3 -1 -2: (0,0), (1,1), (1,0).
    const std::uint32_t* metal = &m.mesh.indices[15];
    CHECK(m.mesh.uvs[metal[0]] == glm::vec2(0, 0));
    CHECK(m.mesh.uvs[metal[1]] == glm::vec2(1, 1));
    CHECK(m.mesh.uvs[metal[2]] == glm::vec2(1, 0));
}

TEST_CASE("OBJ from a web tool: spaces in file and material names, texture options, d and Tr") {
    const geo::ModelData m = must_read(data / "web" / "my model.obj");
    REQUIRE(m.materials.size() == 1);
    const geo::Material& sign = m.materials[0];
    CHECK(sign.name == "Sign Face");
    CHECK(sign.defined);
    CHECK(sign.diffuse == glm::vec3(1.0f));
    CHECK(sign.emissive == glm::vec3(0.2f));
    CHECK(sign.opacity == 0.5f); // d wins over Tr
    CHECK(sign.alpha_mode == geo::AlphaMode::Blend);
    CHECK(sign.shininess == 10.0f);
    CHECK(sign.diffuse_texture.path == (data / "web" / "my texture.png").lexically_normal());
    CHECK(sign.diffuse_texture.scale == glm::vec2(2.0f, 2.0f));
    CHECK(sign.diffuse_texture.offset == glm::vec2(0.5f, 0.0f));
    CHECK(sign.emissive_texture.path == (data / "web" / "glow.png").lexically_normal());
    // map_Ke has no -s / -o of its own, but is drawn with map_Kd's: said at its line, in order.
    REQUIRE(m.warnings.size() == 2);
    CHECK(m.warnings[0].line == 7);
    CHECK(m.warnings[0].message.find("map_Ke's -s / -o differ from map_Kd's") == 0);
    CHECK(m.warnings[1].line == 10);
    CHECK(m.warnings[1].message == "unknown MTL statement 'foo' ignored");
    CHECK(m.mesh.triangle_count() == 2);
}

TEST_CASE("MTL: a map_Ke whose -s / -o are not map_Kd's is a warning at the later of the two") {
    const auto warnings = [](std::string_view text) {
        const auto r = geo::parse_mtl(text, "m.mtl", "folder");
        REQUIRE(r);
        return r->warnings;
    };
    // The same transform, in either order, or none at all: nothing to say.
    CHECK(warnings("newmtl a\nmap_Ke -s 2 2 glow.png\nmap_Kd -s 2 2 tex.png\n").empty());
    CHECK(warnings("newmtl a\nmap_Kd -o 0.5 0 tex.png\nmap_Ke -o 0.5 0 glow.png\n").empty());
    CHECK(warnings("newmtl a\nmap_Kd tex.png\nmap_Ke glow.png\n").empty());
    CHECK(warnings("newmtl a\nmap_Kd -s 3 3 tex.png\n").empty()); // no map_Ke
    // map_Ke's own scale without a map_Kd: at map_Ke's line.
    auto w = warnings("newmtl a\nKd 1 1 1\nmap_Ke -s 2 2 glow.png\nKe 1 1 1\n");
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 3);
    // map_Ke first, map_Kd later with another offset: at map_Kd's line, before the next
    // material's warning (file order).
    w = warnings("newmtl a\nmap_Ke glow.png\nmap_Kd -o 0.5 0 tex.png\nnewmtl b\nbogus 1\n");
    REQUIRE(w.size() == 2);
    CHECK(w[0].line == 3);
    CHECK(w[0].message.find("map_Ke's -s / -o") == 0);
    CHECK(w[1].line == 5);
    // The warning of a material that ends at the end of the file comes after an earlier one.
    w = warnings("newmtl a\nbogus 1\nmap_Kd -s 2 2 tex.png\nmap_Ke glow.png\n");
    REQUIRE(w.size() == 2);
    CHECK(w[0].line == 2);
    CHECK(w[1].line == 4);
}

TEST_CASE("OBJ materials: groups follow first use, unused usemtl names are dropped") {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
    const geo::ModelData m = must_parse(v + "usemtl unused\nusemtl B\nf 1 2 3\nusemtl A\nf 2 4 3\n"
                                            "usemtl B\nf 1 2 4\nusemtl\nf 1 4 3\n");
    REQUIRE(m.materials.size() == 3);
    CHECK(m.materials[0].name == "B");
    CHECK(m.materials[1].name == "A");
    CHECK(m.materials[2].name == ""); // a bare usemtl: the default material
    CHECK(m.parts ==
          std::vector<geo::MeshPart>{{.first_index = 0, .index_count = 6, .material = 0},
                                     {.first_index = 6, .index_count = 3, .material = 1},
                                     {.first_index = 9, .index_count = 3, .material = 2}});
    CHECK(m.mesh.indices == std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3, 1, 3, 2, 0, 3, 2});
    CHECK(m.warnings.empty()); // parse_obj_model opens no library and resolves no name
}

TEST_CASE("OBJ normals: angle-weighted, smoothing groups, s off, given normals win") {
    // Corner P = (0,0,0) of two faces at a right angle: a small triangle in z = 0 (angle 90 deg,
    // area 0.5) and a big quad in x = 0 (angle 90 deg, area 16). Equal angles: the normal is
    // halfway. (Area weighting would lean 32 times more to the quad's.)
    const std::string corner = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 4\nv 0 4 4\nv 0 4 0\n";
    const geo::ModelData smooth = must_parse(corner + "f 1 3 2\nf 1 4 5 6\n");
    CHECK(smooth.mesh.vertex_count() == 6);
    CHECK(near(smooth.mesh.normals[0], glm::normalize(glm::vec3(-1, 0, -1))));
    // The quad's other corners see only the quad (x = 0 faces -X); the triangle's only z = 0.
    CHECK(near(smooth.mesh.normals[1], glm::vec3(0, 0, -1)));
    CHECK(near(smooth.mesh.normals[4], glm::vec3(-1, 0, 0)));
    // s off: each face flat, P split into one vertex per face.
    const geo::ModelData flat = must_parse(corner + "s off\nf 1 3 2\nf 1 4 5 6\n");
    CHECK(flat.mesh.vertex_count() == 7);
    CHECK(flat.mesh.normals[0] == glm::vec3(0, 0, -1));
    CHECK(flat.mesh.normals[3] == glm::vec3(-1, 0, 0));
    // Different smoothing groups do not blend; the same group does.
    CHECK(must_parse(corner + "s 1\nf 1 3 2\ns 2\nf 1 4 5 6\n").mesh.vertex_count() == 7);
    CHECK(must_parse(corner + "s 3\nf 1 3 2\ns 3\nf 1 4 5 6\n").mesh.normals[0] ==
          smooth.mesh.normals[0]);
    // A given normal is used as it is; a zero one counts as absent.
    const geo::ModelData given = must_parse(corner + "vn 0 0 1\nvn 0 0 0\nf 1//1 3//1 2//2\n");
    CHECK(given.mesh.normals[0] == glm::vec3(0, 0, 1));
    CHECK(given.mesh.normals[2] == glm::vec3(0, 0, -1));
}

TEST_CASE("OBJ polygons: convex fans, concave ears, self-crossing faces warned") {
    // A 12-gon: convex, the fan (0, k, k+1).
    std::string text;
    for (int k = 0; k < 12; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 12.0;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    text += "f 1 2 3 4 5 6 7 8 9 10 11 12\n";
    const geo::ModelData disc = must_parse(text);
    CHECK(disc.mesh.triangle_count() == 10);
    for (std::uint32_t k = 0; k < 10; ++k) {
        CHECK(disc.mesh.indices[3 * k] == 0);
        CHECK(disc.mesh.indices[3 * k + 1] == k + 1);
        CHECK(disc.mesh.indices[3 * k + 2] == k + 2);
    }
    // A comb: 5 teeth of width 1 and height 3 on a 9 x 1 bar, 21 corners (8 of them reflex or
    // flat); every triangle inside it, facing +Z, area 9 + 5 x 3 = 24.
    std::string comb = "v 0 0 0\nv 9 0 0\n";
    int corners = 2;
    for (int t = 4; t >= 0; --t) {
        const int x = 2 * t;
        comb += "v " + std::to_string(x + 1) + " 1 0\nv " + std::to_string(x + 1) + " 4 0\nv " +
                std::to_string(x) + " 4 0\n";
        corners += 3;
        if (t > 0) {
            comb += "v " + std::to_string(x) + " 1 0\n";
            ++corners;
        }
    }
    comb += "f";
    for (int k = 1; k <= corners; ++k) {
        comb += " " + std::to_string(k);
    }
    comb += "\n";
    const geo::ModelData teeth = must_parse(comb);
    CHECK(teeth.mesh.triangle_count() == static_cast<std::size_t>(corners - 2));
    CHECK(area_along(teeth.mesh, glm::vec3(0, 0, 1)) == doctest::Approx(24.0));
    CHECK(teeth.warnings.empty());
    // A non-planar quad (a real file's bent face) still becomes 2 triangles facing its way.
    const geo::ModelData bent = must_parse("v 0 0 0\nv 1 0 0.1\nv 1 1 0\nv 0 1 0.1\nf 1 2 3 4\n");
    CHECK(bent.mesh.triangle_count() == 2);
    CHECK(area_along(bent.mesh, glm::vec3(0, 0, 1)) > 0.9);
    // A bow tie crosses itself (its signed area is 0): triangulated anyway, with a warning.
    const geo::ModelData bow = must_parse("v 0 0 0\nv 1 1 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                          "f 1//1 2//1 3//1 4//1\n");
    CHECK(bow.mesh.triangle_count() == 2);
    REQUIRE(bow.warnings.size() == 1);
    CHECK(bow.warnings[0].line == 6);
    CHECK(bow.warnings[0].message ==
          "face of 4 corners has no area or crosses itself; triangulated as well as it goes "
          "(partly a fan)");
}

TEST_CASE("OBJ polygons: a hostile 30 000-corner concave face stops clipping ears at its budget") {
    // A zigzag: every other corner reflex. Ear clipping is budgeted; past the budget the rest is
    // a fan, with a warning. (Unbudgeted, clipping this face would take hours: the test's
    // timeout would end it.)
    std::string text;
    const int n = 15000;
    for (int k = 0; k < n; ++k) {
        text += "v " + std::to_string(k) + " 0 0\n";
    }
    for (int k = n - 1; k >= 0; --k) {
        text += "v " + std::to_string(k) + " " + (k % 2 == 0 ? "2" : "1") + " 0\n";
    }
    text += "f";
    for (int k = 1; k <= 2 * n; ++k) {
        text += " " + std::to_string(k);
    }
    text += "\n";
    const geo::ModelData m = must_parse(text);
    CHECK(m.mesh.triangle_count() == static_cast<std::size_t>(2 * n - 2));
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].message.find("face of 30000 corners") == 0);
}

TEST_CASE("OBJ text variants: CRLF, tabs, trailing blanks, continuation lines, comments") {
    const std::string plain = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";
    const geo::ModelData reference = must_parse(plain);
    for (const std::string& variant : {
             std::string("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvt 0 0\r\nf 1/1 2/1 3/1\r\n"),
             std::string("v\t0 0 0 \nv  1\t0 0\t\nv 0 1 0\nvt 0 0   \nf 1/1\t2/1 3/1 \n"),
             std::string("v 0 0 0 # origin\nv 1 0 \\\n 0\nv 0 1 0\nvt 0 0\nf 1/1 \\\r\n2/1 \\\n"
                         "3/1"),
             std::string("# comment\n\n\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0 0\nf 1/1 2/1 3/1"),
         }) {
        INFO(variant);
        CHECK(must_parse(variant) == reference);
    }
}

TEST_CASE("OBJ and MTL errors: file:line: message, and nothing loads") {
    struct Bad {
        std::string text;
        int line;
        std::string message;
    };
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const std::vector<Bad> cases = {
        {"", 1, "empty OBJ file: no vertices and no faces"},
        {"# only a comment\n\n", 1, "empty OBJ file: no vertices and no faces"},
        {tri, 3, "no faces: 3 vertices but no 'f' statement"},
        {tri + "l 1 2 3\n", 4,
         "no faces: 3 vertices but no 'f' statement (lines and points are "
         "not drawn)"},
        {tri + "f 1 2\n", 4, "face needs at least 3 corners, got 2"},
        {tri + "f 1 2 4\n", 4, "face: position index 4 is out of range (3 so far)"},
        {tri + "f 1 2 -4\n", 4, "face: position index -4 is out of range (3 so far)"},
        {tri + "f 1//1 2 3\n", 4, "face: normal index 1 is out of range (0 so far)"},
        {tri + "f 1/ 2 3\n", 4, "face: malformed corner '1/'"},
        {tri + "f 1 2 3.0\n", 4, "face: expected a position index, got '3.0'"},
        {tri + "s on\nf 1 2 3\n", 4, "'s' takes a smoothing group number or 'off', got 'on'"},
        {tri + "mtllib\n", 4, "'mtllib' needs a file name"},
        {"v 0 0 0 1 1\n", 1, "'v' takes 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), got 5"},
        {"vn 0 0\n", 1, "'vn' takes 3 numbers, got 2"},
        {"vt\n", 1, "'vt' needs at least 1 number, got 0"},
        {"v 0 0 \\\n x\n", 1, "'v': expected a number, got 'x'"}, // the continued line's start
        {tri + "fx 1 2 3\n", 4, "unsupported OBJ statement 'fx'"},
        {"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", 4,
         "position 1 has no normal and its faces have no area to derive one"},
    };
    for (const Bad& c : cases) {
        INFO(c.text);
        const auto r = geo::parse_obj_model(c.text, "bad.obj");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().describe() == "bad.obj:" + std::to_string(c.line) + ": " + c.message);
    }

    const std::vector<Bad> mtl = {
        {"newmtl\n", 1, "'newmtl' needs a material name"},
        {"newmtl a\nKd 1 x 0\n", 2, "'Kd': expected a number, got 'x'"},
        {"newmtl a\nKd 1 0\n", 2, "'Kd' takes 1 or 3 numbers, got 2"},
        {"newmtl a\nKa 1 0 0 1\n", 2, "'Ka' takes 1 or 3 numbers, got more"},
        {"newmtl a\nKs -1 0 0\n", 2, "'Ks': value '-1' is outside [0, inf)"},
        {"newmtl a\nKe nan 0 0\n", 2, "'Ke': number 'nan' is not finite"},
        {"newmtl a\nd 1.5\n", 2, "'d': value '1.5' is outside [0, 1]"},
        {"newmtl a\nTr -0.1\n", 2, "'Tr': value '-0.1' is outside [0, 1]"},
        {"newmtl a\nNs\n", 2, "'Ns': expected a number, got end of line"},
        {"newmtl a\nNs 10 20\n", 2, "'Ns' takes 1 number, got more"},
        {"newmtl a\nmap_Kd\n", 2, "'map_Kd': texture statement needs a file name"},
        {"newmtl a\nmap_Kd -s 1 1\n", 2, "'map_Kd': texture statement needs a file name"},
        {"newmtl a\nmap_Kd -s x.png\n", 2, "'map_Kd': texture option '-s' needs 1 to 3 numbers"},
        {"newmtl a\nmap_Kd -clamp yes x.png\n", 2,
         "'map_Kd': texture option '-clamp' takes 'on' or 'off', got 'yes'"},
        {"newmtl a\nmap_Kd -zz 1 x.png\n", 2, "'map_Kd': unknown texture option '-zz'"},
        {"newmtl a\nmap_Ke -bm\n", 2, "'map_Ke': texture option '-bm' needs 1 value"},
    };
    for (const Bad& c : mtl) {
        INFO(c.text);
        const auto r = geo::parse_mtl(c.text, "bad.mtl", "folder");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().describe() == "bad.mtl:" + std::to_string(c.line) + ": " + c.message);
    }
}

TEST_CASE("read_obj: a missing or broken .mtl is an error naming the file and line") {
    const fs::path dir = scratch("libraries");
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    write(dir / "missing.obj", "# x\nmtllib nowhere.mtl\n" + tri + "usemtl a\nf 1 2 3\n");
    const auto missing = geo::read_obj(dir / "missing.obj");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().file == (dir / "missing.obj").string());
    CHECK(missing.error().line == 2);
    CHECK(missing.error().message.find("cannot open material library 'nowhere.mtl': cannot "
                                       "open: ") == 0);
    // The mesh-only reader does not open material libraries, so it loads.
    CHECK(geo::read_model(dir / "missing.obj").ok());
    // Two libraries on one line, the second missing.
    write(dir / "a.mtl", "newmtl a\nKd 1 0 0\n");
    write(dir / "two.obj", "mtllib a.mtl b.mtl\n" + tri + "usemtl a\nf 1 2 3\n");
    const auto two = geo::read_obj(dir / "two.obj");
    REQUIRE_FALSE(two.ok());
    CHECK(two.error().message.find("cannot open material library 'b.mtl'") == 0);
    // A malformed library: its own file and line.
    write(dir / "bad.mtl", "# header\nnewmtl a\nKd 1 2 x\n");
    write(dir / "bad.obj", "mtllib bad.mtl\n" + tri + "usemtl a\nf 1 2 3\n");
    const auto bad = geo::read_obj(dir / "bad.obj");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().describe() ==
          (dir / "bad.mtl").string() + ":3: 'Kd': expected a number, got 'x'");
    // Properties before any newmtl, spectral colours, unknown statements: warnings only.
    write(dir / "odd.mtl", "Kd 1 1 1\nnewmtl a\nKd spectral red.rfl\nKs xyz 1 1 1\nzork\n"
                           "newmtl a\nKd 0 0 1\n");
    write(dir / "odd.obj", "mtllib odd.mtl\nmtllib odd.mtl\n" + tri + "usemtl a\nf 1 2 3\n");
    const geo::ModelData odd = must_read(dir / "odd.obj");
    REQUIRE(odd.warnings.size() == 4); // the library is read once although named twice
    CHECK(odd.warnings[0].line == 1);
    CHECK(odd.warnings[0].message == "'Kd' before any 'newmtl' ignored");
    CHECK(odd.warnings[1].message == "'Kd' spectral colours are not supported; ignored");
    CHECK(odd.warnings[2].message == "'Ks' xyz colours are not supported; ignored");
    CHECK(odd.warnings[3].message == "unknown MTL statement 'zork' ignored");
    CHECK(odd.materials[0].diffuse == glm::vec3(200.0f / 255.0f)); // the first "a" wins
    // usemtl without any mtllib: a warning, the default values.
    write(dir / "bare.obj", tri + "usemtl paint\nf 1 2 3\n");
    const geo::ModelData bare = must_read(dir / "bare.obj");
    REQUIRE(bare.warnings.size() == 1);
    CHECK(bare.warnings[0].line == 4);
    CHECK(bare.warnings[0].message ==
          "material 'paint' is not defined (no mtllib); drawn with the default material");
}

TEST_CASE("validate(ModelData) names the broken invariant") {
    geo::ModelData m = must_parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nusemtl a\n"
                                  "f 1//1 2//1 3//1\nusemtl b\nf 1//1 3//1 2//1\n");
    REQUIRE(geo::validate(m).ok());
    geo::ModelData gap = m;
    gap.parts[1].first_index = 4;
    CHECK(geo::validate(gap).error().message == "part 1 starts at index 4, expected 3");
    geo::ModelData twice = m;
    twice.parts[1].material = 0;
    CHECK(geo::validate(twice).error().message ==
          "part 1 uses material 0 which an earlier part uses too");
    geo::ModelData short_parts = m;
    short_parts.parts.pop_back();
    CHECK(geo::validate(short_parts).error().message == "parts cover 3 of 6 indices");
    geo::ModelData bad_material = m;
    bad_material.parts[0].material = 5;
    CHECK(geo::validate(bad_material).error().message == "part 0 uses material 5 of 2");
}
