// The direct .glb reader (its own JSON parser and the BIN chunk read in place) on arbitrary bytes:
// a model whose mesh holds its invariants, or a clean Error (a file outside the reader's subset is
// an Error too: tinygltf, which would read it, is not fuzzed here). The reader reads a path, so
// each input goes through one temporary file of this process.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <orrery/geometry/model.hpp>

#include "fuzz_checks.hpp"

namespace {

const std::filesystem::path& input_path() {
    static const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("orrery-fuzz-" + std::to_string(::getpid()) + ".glb");
    return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path& path = input_path();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    orrery::fuzz::require(f != nullptr, "cannot write the input file", path.string());
    const bool written = std::fwrite(data, 1, size, f) == size;
    orrery::fuzz::require(std::fclose(f) == 0 && written, "cannot write the input file");
    orrery::geometry::ModelData model;
    const orrery::Status read =
        orrery::geometry::read_gltf_into(path, model, orrery::geometry::GltfReader::Direct);
    if (!read) {
        orrery::fuzz::check_error(read.error(), path.string());
        return 0;
    }
    orrery::fuzz::check_mesh(model.mesh);
    orrery::fuzz::require(!model.parts.empty() && !model.materials.empty(),
                          "a model without parts or materials");
    for (const orrery::geometry::MeshPart& part : model.parts) {
        orrery::fuzz::require(std::size_t{part.first_index} + part.index_count <=
                                  model.mesh.indices.size(),
                              "a part beyond the indices");
        orrery::fuzz::require(part.material < model.materials.size(),
                              "a part's material is missing");
    }
    return 0;
}
