#pragma once
// A model with materials for the stage tests, as a modelling tool writes one: an OBJ with an
// `mtllib` and two `usemtl` groups, and its .mtl with a map_Kd texture beside it.
//
// Both parts are quads in the XZ plane facing +Y, seen by scene_text()'s camera (from y = 5, 90
// degree field of view: x = -5..5 across the picture, -Z up): "glow" on the left (x -4..-0.5,
// Ke 1 0 0) and "painted" on the right (x 0.5..4, Ke 1 1 1 times a map_Kd texture), Ka and Kd
// black, so under an empty <lights/> (global ambient 1, no light) each shows exactly its emissive
// colour times its texture.

#include <filesystem>
#include <string>
#include <string_view>

#include <orrery/render/image.hpp>
#include <orrery/stage/image_file.hpp>

#include "scene_files.hpp"

namespace orrery::stage::testing {

/// scene_text(models) with an empty `<lights/>`: lit (global ambient 1) without any light. The
/// first model is on line 12.
inline std::string lit_scene_text(std::string_view models) {
    std::string s = scene_text(models);
    s.insert(s.find("  <group>"), "  <lights/>\n");
    return s;
}

/// A 2 x 2 image of one colour.
inline render::Image flat_image(render::Image::Pixel p) {
    render::Image image(2, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            image.set(x, y, p);
        }
    }
    return image;
}

/// `folder`/two.obj, `folder`/mat/two.mtl and `folder`/mat/tex/green.png (map_Kd relative to the
/// .mtl, as Blender writes it), and `folder`/white.png.
inline void write_two_part_obj(const std::filesystem::path& folder) {
    write_text(folder / "two.obj", "# Blender 3.4.1\n"
                                   "mtllib mat/two.mtl\n"
                                   "o Glow\n"
                                   "v -4 0 3\nv -0.5 0 3\nv -0.5 0 -3\nv -4 0 -3\n"
                                   "vn 0 1 0\n"
                                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                   "usemtl glow\n"
                                   "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                                   "o Painted\n"
                                   "v 0.5 0 3\nv 4 0 3\nv 4 0 -3\nv 0.5 0 -3\n"
                                   "usemtl painted\n"
                                   "f -4/1 -3/2 -2/3 -1/4\n");
    write_text(folder / "mat/two.mtl", "# Blender MTL File\n"
                                       "newmtl glow\n"
                                       "Ns 250.0\nKa 0 0 0\nKd 0 0 0\nKs 0 0 0\nKe 1 0 0\n"
                                       "d 1.0\nillum 2\n\n"
                                       "newmtl painted\n"
                                       "Ka 0 0 0\nKd 0 0 0\nKe 1 1 1\n"
                                       "map_Kd tex/green.png\n");
    std::filesystem::create_directories(folder / "mat/tex");
    REQUIRE(write_png(flat_image({0, 255, 0, 255}), folder / "mat/tex/green.png").ok());
    REQUIRE(write_png(flat_image({255, 255, 255, 255}), folder / "white.png").ok());
}

} // namespace orrery::stage::testing
