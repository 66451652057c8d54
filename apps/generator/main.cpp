// generator: tessellates a primitive or a Bezier patch set into a model file.
// Course-compatible command line: `generator sphere 1 10 10 sphere_1_10_10.3d`.
// Bad input: one line `generator: error: ...` on stderr, exit status 2, no output file.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/course_uv.hpp>
#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

namespace {

namespace geo = orrery::geometry;

constexpr int exit_usage = 2;

struct Command {
    std::string_view name;
    std::vector<std::string_view> params; // the last one is always OUT
    std::string_view summary;
    std::string_view details;
};

const std::vector<Command>& commands() {
    static const std::vector<Command> list = {
        {"plane",
         {"LENGTH", "DIVISIONS", "OUT"},
         "square in the XZ plane, centred, facing +Y, DIVISIONS x DIVISIONS cells",
         "  LENGTH     side (> 0)\n  DIVISIONS  cells per side (>= 1)\n"
         "  vertices (d+1)^2, triangles 2 d^2\n"},
        {"box",
         {"LENGTH", "DIVISIONS", "OUT"},
         "cube centred at the origin, each face a DIVISIONS x DIVISIONS grid",
         "  LENGTH     side (> 0)\n  DIVISIONS  cells per face side (>= 1)\n"
         "  vertices 6 (d+1)^2, triangles 12 d^2\n"},
        {"sphere",
         {"RADIUS", "SLICES", "STACKS", "OUT"},
         "sphere centred at the origin",
         "  RADIUS  (> 0)\n  SLICES  around the Y axis (>= 3)\n  STACKS  pole to pole (>= 2)\n"
         "  vertices 2 s + (t-1)(s+1), triangles 2 s (t-1)\n"},
        {"cone",
         {"RADIUS", "HEIGHT", "SLICES", "STACKS", "OUT"},
         "cone, base on the XZ plane, apex at (0, HEIGHT, 0)",
         "  RADIUS  base radius (> 0)\n  HEIGHT  (> 0)\n  SLICES  (>= 3)\n  STACKS  (>= 1)\n"
         "  vertices t (s+1) + 2 s + 1, triangles 2 s t\n"},
        {"cylinder",
         {"RADIUS", "HEIGHT", "SLICES", "STACKS", "OUT"},
         "cylinder around the Y axis from y = 0 to y = HEIGHT, with caps",
         "  RADIUS  (> 0)\n  HEIGHT  (> 0)\n  SLICES  (>= 3)\n  STACKS  (>= 1)\n"
         "  vertices (t+1)(s+1) + 2 (s+1), triangles 2 s t + 2 s\n"},
        {"torus",
         {"INNER", "OUTER", "SLICES", "STACKS", "OUT"},
         "torus around the Y axis spanning radii INNER..OUTER",
         "  INNER   inner radius (> 0)\n  OUTER   outer radius (> INNER)\n"
         "  SLICES  rings around the Y axis (>= 3)\n  STACKS  vertices around the tube (>= 3)\n"
         "  vertices (s+1)(t+1), triangles 2 s t\n"},
        {"patch",
         {"FILE", "LEVEL", "OUT"},
         "Bezier patch set (.patch file, e.g. teapot.patch) at tessellation LEVEL",
         "  FILE   .patch file: patch count, 16 indices per patch, point count, points\n"
         "  LEVEL  each patch becomes a LEVEL x LEVEL grid (>= 1)\n"
         "  vertices (L+1)^2 per patch, triangles 2 L^2 per patch\n"
         "  (`bezier` is accepted as another name, as in the 2021/22 course files)\n"},
    };
    return list;
}

void print_usage(std::FILE* to) {
    std::fputs("usage: generator PRIMITIVE ARGS... OUT [--tangents] [--uv MAPPING]\n"
               "       generator PRIMITIVE --help\n\n"
               "Tessellates a primitive into a model file, in the format its extension names:\n"
               "  .obj   Wavefront OBJ\n"
               "  .glb   binary glTF 2.0 (opens in Blender, three.js, ...)\n"
               "  .gltf  glTF 2.0 JSON, the buffer embedded as a base64 data URI (one file)\n"
               "  other  the orrery .3d text format, e.g. sphere.3d\n"
               "(docs/formats.md). Sizes are decimal numbers, counts whole numbers.\n"
               "Errors: one line on stderr, exit status 2, no file written.\n\n"
               "primitives:\n",
               to);
    for (const Command& c : commands()) {
        std::string line = "  generator " + std::string(c.name);
        for (std::string_view p : c.params) {
            line += " ";
            line += p;
        }
        std::fprintf(to, "%s\n      %s\n", line.c_str(), std::string(c.summary).c_str());
    }
    std::fputs(
        "\noptions:\n  --tangents  also store per-vertex tangents (xyz + handedness) in .3d and\n"
        "              glTF files (OBJ has no tangents)\n"
        "  --uv MAPPING  texture coordinates: orrery (the default), course (as the course's\n"
        "              2022/23-2024/25 generator wrote them: the plane's rows of cells show the\n"
        "              texture's bands in reverse order, patches (1-u, 1-v)) or course-2021 (the\n"
        "              plane's every cell the whole texture, patches (1-u, 1-v)); the other\n"
        "              primitives map as the course's already (docs/CONFORMANCE.md)\n"
        "  -h, --help  this text; `generator PRIMITIVE --help` for one primitive\n"
        "  --version   print the version (generator (Orrery) X.Y.Z) and exit\n\n"
        "examples: generator sphere 1 10 10 sphere_1_10_10.3d\n"
        "          generator sphere 1 32 16 sphere.glb --tangents\n",
        to);
}

void print_command_help(const Command& c) {
    std::string line = "usage: generator " + std::string(c.name);
    for (std::string_view p : c.params) {
        line += " ";
        line += p;
    }
    std::printf("%s [--tangents] [--uv MAPPING]\n\n%s\n\n%s  OUT  model file to write (.3d, .obj, "
                ".glb or .gltf)\n",
                line.c_str(), std::string(c.summary).c_str(), std::string(c.details).c_str());
}

struct UsageError {
    std::string message;
};

float size_arg(std::string_view name, std::string_view text) {
    // The number rule of every Orrery reader (input_text.hpp), so `+-1` or `1,5` mean the same
    // here as in a model or a scene file.
    float value = 0.0f;
    const std::string shown = geo::quoted(text);
    switch (geo::parse_number(text, value)) {
    case geo::NumberStatus::Ok:
        break;
    case geo::NumberStatus::NonFinite:
        throw UsageError{std::string(name) + " must be finite, got " + shown};
    case geo::NumberStatus::OutOfRange:
        throw UsageError{std::string(name) + " is out of the float range, got " + shown};
    case geo::NumberStatus::Empty:
    case geo::NumberStatus::Invalid:
        throw UsageError{std::string(name) + " must be a number, got " + shown};
    }
    if (!(value > 0.0f)) {
        throw UsageError{std::string(name) + " must be > 0, got " + shown};
    }
    return value;
}

std::uint32_t count_arg(std::string_view name, std::string_view text, std::uint32_t minimum) {
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc() && value > 0xffffffffull && ptr == text.data() + text.size())) {
        throw UsageError{std::string(name) + " is too large: " + geo::printable(text)};
    }
    if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
        throw UsageError{std::string(name) + " must be a whole number, got " + geo::quoted(text)};
    }
    if (value < minimum) {
        throw UsageError{std::string(name) + " must be >= " + std::to_string(minimum) + ", got " +
                         geo::printable(text)};
    }
    return static_cast<std::uint32_t>(value);
}

// Refuses meshes that would not fit 32-bit indices or the memory this process may use (the mesh
// plus its file text, at the sizes format_3d and format_obj reserve), before allocating anything.
void check_size(geo::MeshSizes sizes, bool tangents, bool obj) {
    constexpr std::uint64_t limit = 0xffffffffull;
    if (sizes.vertices > limit || sizes.indices > limit) {
        throw UsageError{"mesh too large: " + std::to_string(sizes.vertices) + " vertices and " +
                         std::to_string(sizes.indices) +
                         " indices, at most 4294967295 of each fit 32-bit indices"};
    }
    const double vertex_bytes = (tangents ? 48.0 : 32.0) + (obj ? 140.0 : tangents ? 192.0 : 128.0);
    const double index_bytes = 4.0 + (obj ? 35.0 : 11.0);
    const double bytes = static_cast<double>(sizes.vertices) * vertex_bytes +
                         static_cast<double>(sizes.indices) * index_bytes;
    const geo::MemoryBudget budget = geo::memory_budget();
    if (bytes > budget.bytes) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "mesh too large: %llu vertices need about %.1f GiB, more than %s",
                      static_cast<unsigned long long>(sizes.vertices), bytes / (1u << 30),
                      budget.why.c_str());
        throw UsageError{text};
    }
}

int run(int argc, char** argv) {
    std::vector<std::string_view> args;
    bool tangents = false;
    bool help = false;
    // --uv: Orrery's mapping unless `course` is set (no std::optional: GCC 12 takes its enum for
    // maybe-uninitialized under -O2 -Werror).
    bool course = false;
    geo::CourseUv course_uv = geo::CourseUv::Course2023;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--uv") {
            if (i + 1 >= argc) {
                throw UsageError{"--uv needs a value: orrery, course or course-2021"};
            }
            const std::string_view value = argv[++i];
            if (value == "course" || value == "course-2021") {
                course = true;
                course_uv =
                    value == "course" ? geo::CourseUv::Course2023 : geo::CourseUv::Course2021;
            } else if (value == "orrery") {
                course = false;
            } else {
                throw UsageError{"--uv: expected orrery, course or course-2021, got " +
                                 geo::quoted(value)};
            }
        } else if (a == "--help" || a == "-h") {
            help = true;
        } else if (a == "--version") {
            std::puts("generator (Orrery) " ORRERY_VERSION);
            return 0;
        } else if (a == "--tangents") {
            tangents = true;
        } else if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.') {
            throw UsageError{"unknown option " + geo::quoted(a) + " (see generator --help)"};
        } else {
            args.push_back(a);
        }
    }
    if (args.empty()) {
        if (help) {
            print_usage(stdout);
            return 0;
        }
        throw UsageError{"missing PRIMITIVE (see generator --help)"};
    }
    std::string_view name = args[0];
    if (name == "bezier") {
        name = "patch";
    }
    const Command* command = nullptr;
    for (const Command& c : commands()) {
        if (c.name == name) {
            command = &c;
        }
    }
    if (command == nullptr) {
        throw UsageError{"unknown primitive " + geo::quoted(args[0]) +
                         " (expected plane, box, sphere, cone, cylinder, torus or patch)"};
    }
    if (help) {
        print_command_help(*command);
        return 0;
    }
    const std::size_t want = command->params.size();
    if (args.size() - 1 != want) {
        std::string usage = "generator " + std::string(command->name);
        for (std::string_view p : command->params) {
            usage += " ";
            usage += p;
        }
        throw UsageError{std::string(command->name) + ": expected " + std::to_string(want) +
                         " arguments, got " + std::to_string(args.size() - 1) +
                         " (usage: " + usage + ")"};
    }
    const auto arg = [&](std::size_t k) { return args[k + 1]; };
    const auto param = [&](std::size_t k) {
        return std::string(command->name) + " " + std::string(command->params[k]);
    };
    const std::string out_path(arg(want - 1));
    if (out_path.empty()) {
        throw UsageError{"OUT must not be empty"};
    }
    if (course && tangents) {
        throw UsageError{"--uv course cannot be combined with --tangents"};
    }
    const geo::Tangents t = tangents ? geo::Tangents::Yes : geo::Tangents::No;
    // glTF is binary and smaller than .3d text: the .3d estimate bounds it.
    const bool obj = geo::model_format(out_path) == geo::ModelFormat::Obj;
    geo::MeshData mesh;
    if (name == "plane" || name == "box") {
        const float length = size_arg(param(0), arg(0));
        const std::uint32_t d = count_arg(param(1), arg(1), 1);
        check_size(name == "plane" ? geo::plane_sizes(d) : geo::box_sizes(d), tangents, obj);
        mesh = name == "plane" ? geo::plane(length, d, t) : geo::box(length, d, t);
        if (course && name == "plane") {
            mesh = geo::course_plane_uvs(mesh, d, course_uv);
        }
    } else if (name == "sphere") {
        const float radius = size_arg(param(0), arg(0));
        const std::uint32_t s = count_arg(param(1), arg(1), 3);
        const std::uint32_t st = count_arg(param(2), arg(2), 2);
        check_size(geo::sphere_sizes(s, st), tangents, obj);
        mesh = geo::sphere(radius, s, st, t);
    } else if (name == "cone" || name == "cylinder") {
        const float radius = size_arg(param(0), arg(0));
        const float height = size_arg(param(1), arg(1));
        const std::uint32_t s = count_arg(param(2), arg(2), 3);
        const std::uint32_t st = count_arg(param(3), arg(3), 1);
        check_size(name == "cone" ? geo::cone_sizes(s, st) : geo::cylinder_sizes(s, st), tangents,
                   obj);
        mesh = name == "cone" ? geo::cone(radius, height, s, st, t)
                              : geo::cylinder(radius, height, s, st, t);
    } else if (name == "torus") {
        const float inner = size_arg(param(0), arg(0));
        const float outer = size_arg(param(1), arg(1));
        if (!(outer > inner)) {
            throw UsageError{"torus OUTER must be > INNER, got " + geo::printable(arg(1)) +
                             " <= " + geo::printable(arg(0))};
        }
        const std::uint32_t s = count_arg(param(2), arg(2), 3);
        const std::uint32_t st = count_arg(param(3), arg(3), 3);
        check_size(geo::torus_sizes(s, st), tangents, obj);
        mesh = geo::torus(inner, outer, s, st, t);
    } else {
        const std::uint32_t level = count_arg(param(1), arg(1), 1);
        auto set = geo::read_patches(std::string(arg(0)));
        if (!set) {
            throw UsageError{set.error().describe()};
        }
        check_size(geo::bezier_sizes(set->patches.size(), level), tangents, obj);
        mesh = geo::tessellate(*set, level, t);
        if (course) {
            mesh = geo::course_patch_uvs(std::move(mesh), course_uv);
        }
    }
    if (orrery::Status s = geo::write_model(mesh, out_path); !s) {
        throw UsageError{s.error().describe()};
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "generator: error: %s\n", e.message.c_str());
    } catch (const std::bad_alloc&) {
        // The size check keeps meshes within the memory budget; this is what is left (a huge
        // .patch file, a budget the machine cannot keep): a message and status 2, never abort.
        std::fputs("generator: error: out of memory (the input or the mesh is too large for the "
                   "memory this process may use)\n",
                   stderr);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "generator: error: %s\n", e.what());
    }
    return exit_usage;
}
