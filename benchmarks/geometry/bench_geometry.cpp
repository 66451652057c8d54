// Tessellation and model-file throughput, each against a memory-bandwidth baseline.
//
// Every case reuses its output buffers across iterations (the *_into functions keep the
// capacity of the MeshData they are given, and the first call happens before timing), so no
// fresh page is faulted in inside the timed loop: on these machines a first touch costs ~10 us
// per 4 KiB page, which would otherwise dominate. Counters: items = vertices, bytes = bytes of
// mesh written (32 B per vertex: position, normal, uv; plus 4 B per index).
//
// BM_store_baseline writes the same number of bytes as a case of the same vertex count with a
// plain fill into a reused buffer: the store bandwidth limit. A tessellator's bytes/s divided by
// the baseline's is its fraction of that limit.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/model.hpp>
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

namespace geo = orrery::geometry;

namespace {

std::size_t mesh_bytes(const geo::MeshData& m) {
    return m.vertex_count() * (sizeof(glm::vec3) * 2 + sizeof(glm::vec2)) +
           m.indices.size() * sizeof(std::uint32_t);
}

template <class Make>
void run(benchmark::State& state, Make make) {
    geo::MeshData mesh;
    make(mesh); // sizes the buffers and touches every page before timing
    for (auto _ : state) {
        make(mesh);
        benchmark::DoNotOptimize(mesh.positions.data());
        benchmark::DoNotOptimize(mesh.indices.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(mesh.vertex_count()));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(mesh_bytes(mesh)));
    state.counters["vertices"] = static_cast<double>(mesh.vertex_count());
}

// The target vertex counts: about 1e5, 1e6 and 4e6. Builds without NDEBUG (Debug, ASan) are not
// for measuring; they use 1/20 of the sizes so the smoke test (one iteration of each) stays quick.
#ifdef NDEBUG
constexpr std::int64_t scale = 1;
#else
constexpr std::int64_t scale = 20;
#endif
const std::vector<std::int64_t> targets = {100'000 / scale, 1'000'000 / scale, 4'000'000 / scale};

std::uint32_t root(std::int64_t n, double divisor) {
    return static_cast<std::uint32_t>(std::lround(std::sqrt(static_cast<double>(n) / divisor)));
}

void BM_store_baseline(benchmark::State& state) {
    // 32 B per vertex plus 6 indices (24 B) per vertex: what a grid-shaped mesh writes.
    const auto n = static_cast<std::size_t>(state.range(0));
    std::vector<float> buffer(n * 14);
    float value = 1.0f;
    for (auto _ : state) {
        std::fill(buffer.begin(), buffer.end(), value);
        value += 1.0f;
        benchmark::DoNotOptimize(buffer.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(n));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(buffer.size() * sizeof(float)));
}

void BM_plane(benchmark::State& state) {
    const std::uint32_t d = root(state.range(0), 1.0) - 1;
    run(state, [d](geo::MeshData& m) { geo::plane_into(m, 2.0f, d); });
}
void BM_box(benchmark::State& state) {
    const std::uint32_t d = root(state.range(0), 6.0) - 1;
    run(state, [d](geo::MeshData& m) { geo::box_into(m, 2.0f, d); });
}
void BM_sphere(benchmark::State& state) {
    const std::uint32_t t = root(state.range(0), 2.0);
    run(state, [t](geo::MeshData& m) { geo::sphere_into(m, 1.0f, 2 * t, t); });
}
void BM_cone(benchmark::State& state) {
    const std::uint32_t s = root(state.range(0), 1.0);
    run(state, [s](geo::MeshData& m) { geo::cone_into(m, 1.0f, 2.0f, s, s); });
}
void BM_cylinder(benchmark::State& state) {
    const std::uint32_t s = root(state.range(0), 1.0);
    run(state, [s](geo::MeshData& m) { geo::cylinder_into(m, 1.0f, 2.0f, s, s); });
}
void BM_torus(benchmark::State& state) {
    const std::uint32_t s = root(state.range(0), 1.0);
    run(state, [s](geo::MeshData& m) { geo::torus_into(m, 1.0f, 2.0f, s, s); });
}
void BM_sphere_tangents(benchmark::State& state) {
    const std::uint32_t t = root(state.range(0), 2.0);
    run(state, [t](geo::MeshData& m) { geo::sphere_into(m, 1.0f, 2 * t, t, geo::Tangents::Yes); });
}

// The Utah teapot's 32 patches at the level that gives the target vertex count. The tessellator
// works in float, with the 0.3% of vertices on the lid's and bottom's collapsed edges in double.
void teapot_case(benchmark::State& state, geo::Tangents tangents) {
    const auto path = std::filesystem::path(ORRERY_SOURCE_DIR) / "data" / "teapot.patch";
    auto set = geo::read_patches(path);
    if (!set) {
        state.SkipWithError(("teapot.patch not found: " + set.error().describe()).c_str());
        return;
    }
    const std::uint32_t level = root(state.range(0), 32.0) - 1;
    run(state, [&](geo::MeshData& m) { geo::tessellate_into(m, *set, level, tangents); });
}
void BM_teapot(benchmark::State& state) {
    teapot_case(state, geo::Tangents::No);
}
// The same with tangents (16 B more per vertex, not counted in bytes).
void BM_teapot_tangents(benchmark::State& state) {
    teapot_case(state, geo::Tangents::Yes);
}

#define ORRERY_SIZES                                                                               \
    ->Arg(targets[0])->Arg(targets[1])->Arg(targets[2])->Unit(benchmark::kMillisecond)
BENCHMARK(BM_store_baseline) ORRERY_SIZES;
BENCHMARK(BM_plane) ORRERY_SIZES;
BENCHMARK(BM_box) ORRERY_SIZES;
BENCHMARK(BM_sphere) ORRERY_SIZES;
BENCHMARK(BM_sphere_tangents) ORRERY_SIZES;
BENCHMARK(BM_cone) ORRERY_SIZES;
BENCHMARK(BM_cylinder) ORRERY_SIZES;
BENCHMARK(BM_torus) ORRERY_SIZES;
BENCHMARK(BM_teapot) ORRERY_SIZES;
BENCHMARK(BM_teapot_tangents) ORRERY_SIZES;

// ---- Model files: a 1e6-vertex sphere (2e6 triangles), about 80 MB of .3d text. ----

const geo::MeshData& file_mesh() {
    static const geo::MeshData mesh =
        geo::sphere(1.0f, root(2'000'000 / scale, 1.0), root(500'000 / scale, 1.0));
    return mesh;
}

std::filesystem::path file_path(const char* name) {
    std::string file = "orrery-bench-";
    file += name;
    return std::filesystem::temp_directory_path() / file;
}

// The mesh's .3d text, formatted once for all the file benchmarks.
const std::string& file_text() {
    static const std::string text = geo::format_3d(file_mesh());
    return text;
}

// A .3d file of file_text(), written once (removed at exit).
const std::filesystem::path& written_file() {
    struct File {
        std::filesystem::path path = file_path("read.3d");
        File() {
            std::FILE* f = std::fopen(path.string().c_str(), "wb");
            if (f != nullptr) {
                std::fwrite(file_text().data(), 1, file_text().size(), f);
                std::fclose(f);
            }
        }
        ~File() {
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
    };
    static const File file;
    return file.path;
}

void set_file_counters(benchmark::State& state, std::size_t bytes) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(bytes));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(file_mesh().vertex_count()));
}

void BM_format_3d(benchmark::State& state) { // text generation alone, in memory
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string text = geo::format_3d(file_mesh());
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    set_file_counters(state, bytes);
}

void BM_parse_3d(benchmark::State& state) { // parsing alone, from memory
    const std::string& text = file_text();
    for (auto _ : state) {
        auto mesh = geo::parse_3d(text, "bench.3d");
        benchmark::DoNotOptimize(mesh.ok());
    }
    set_file_counters(state, text.size());
}

void BM_write_model_3d(benchmark::State& state) { // format + atomic write (temp + rename)
    const auto path = file_path("write.3d");
    for (auto _ : state) {
        if (!geo::write_model(file_mesh(), path)) {
            state.SkipWithError("write_model failed");
            break;
        }
    }
    set_file_counters(state, static_cast<std::size_t>(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
}

void BM_read_model_3d(benchmark::State& state) { // whole file read + parse
    const auto& path = written_file();
    for (auto _ : state) {
        auto mesh = geo::read_model(path);
        if (!mesh) {
            state.SkipWithError(mesh.error().describe().c_str());
            break;
        }
        benchmark::DoNotOptimize(mesh->positions.data());
    }
    set_file_counters(state, file_text().size());
}

// A plain fread of `size` bytes of `path` into one buffer reused across iterations: the
// baseline of a reader of that file.
void plain_read(benchmark::State& state, const std::filesystem::path& path, std::size_t size) {
    std::string buffer(size, '\0'); // reused
    for (auto _ : state) {
        std::FILE* f = std::fopen(path.string().c_str(), "rb");
        const std::size_t n = f != nullptr ? std::fread(buffer.data(), 1, size, f) : 0;
        if (f != nullptr) {
            std::fclose(f);
        }
        benchmark::DoNotOptimize(n);
        benchmark::DoNotOptimize(buffer.data());
    }
    set_file_counters(state, size);
}

void BM_plain_file_read(benchmark::State& state) { // baseline: fread of the same file
    plain_read(state, written_file(), file_text().size());
}

void BM_plain_file_write(benchmark::State& state) { // baseline: fwrite of the same bytes
    const auto path = file_path("plain-write.3d");
    const std::string& text = file_text();
    for (auto _ : state) {
        std::FILE* f = std::fopen(path.string().c_str(), "wb");
        const std::size_t n = f != nullptr ? std::fwrite(text.data(), 1, text.size(), f) : 0;
        if (f != nullptr) {
            std::fclose(f);
        }
        benchmark::DoNotOptimize(n);
    }
    set_file_counters(state, text.size());
    std::filesystem::remove(path);
}

// ---- glTF import: the same 1e6-vertex sphere as a .glb (positions, normals, uvs, u32 indices:
// about 56 MB), read by read_gltf against a plain read of the same bytes. ----

const std::filesystem::path& written_glb() {
    struct File {
        std::filesystem::path path = file_path("read.glb");
        File() { (void)geo::write_model(file_mesh(), path); }
        ~File() {
            std::error_code ec;
            std::filesystem::remove(path, ec);
        }
    };
    static const File file;
    return file.path;
}

// read_gltf_into() with one ModelData reused across iterations (its arrays keep their capacity,
// as the baseline's buffer does): a fresh 56 MB mesh would fault in ~14 000 pages, ~10 us each
// on these machines (~140 ms, 50 times the plain read), which measures the kernel, not the
// reader. The direct .glb reader (docs/formats.md, "Fast .glb loading") reads this file; the
// _tinygltf case forces tinygltf on the same file for comparison.
void read_glb(benchmark::State& state, geo::GltfReader reader) {
    const auto& path = written_glb();
    geo::ModelData model;
    if (orrery::Status s = geo::read_gltf_into(path, model, reader); !s) { // sizes the arrays
        state.SkipWithError(s.error().describe().c_str());
        return;
    }
    for (auto _ : state) {
        if (orrery::Status s = geo::read_gltf_into(path, model, reader); !s) {
            state.SkipWithError(s.error().describe().c_str());
            break;
        }
        benchmark::DoNotOptimize(model.mesh.positions.data());
    }
    set_file_counters(state, static_cast<std::size_t>(std::filesystem::file_size(path)));
}

void BM_read_gltf_glb(benchmark::State& state) { // the direct reader: pread into the arrays
    read_glb(state, geo::GltfReader::Direct);
}

void BM_read_gltf_glb_tinygltf(benchmark::State& state) { // tinygltf + checks + mesh
    read_glb(state, geo::GltfReader::Tinygltf);
}

void BM_plain_file_read_glb(benchmark::State& state) { // baseline: fread of the same .glb
    const auto& path = written_glb();
    plain_read(state, path, static_cast<std::size_t>(std::filesystem::file_size(path)));
}

BENCHMARK(BM_format_3d)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_parse_3d)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_model_3d)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_plain_file_write)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_model_3d)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_plain_file_read)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_gltf_glb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_read_gltf_glb_tinygltf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_plain_file_read_glb)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
