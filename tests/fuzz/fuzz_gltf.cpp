// tests/fuzz/fuzz_gltf.cpp — libFuzzer entry point for parse_gltf (loaders/gltf): the input is a
// .gltf or .glb file whose relative URIs resolve in a private folder holding one 48-byte "a.bin"
// (three float positions, then three uint32 indices), so external buffers can be read too.
// A parsed scene stays inside the limits, every index names a vertex, every attribute array
// matches its positions, and every material and image reference is in range.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>

#include "loaders/gltf/gltf_reader.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

std::filesystem::path g_folder;

void remove_folder() {
    std::error_code ec;
    std::filesystem::remove_all(g_folder, ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "md3r-fuzz-gltf-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
        std::perror("fuzz_gltf: mkdtemp");
        std::abort();
    }
    g_folder = std::filesystem::canonical(tmpl);
    std::atexit(remove_folder);
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t idx[3] = {0, 1, 2};
    if (std::FILE* f = std::fopen((g_folder / "a.bin").c_str(), "wb")) {
        std::fwrite(pos, sizeof pos, 1, f);
        std::fwrite(idx, sizeof idx, 1, f);
        std::fclose(f);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    GltfLimits limits;
    limits.max_file_bytes = 1u << 20;   // the file plus what it loads
    limits.max_image_bytes = 1u << 20;  // what its images keep
    limits.max_vertices = 1u << 16;
    limits.max_triangles = 1u << 16;
    Diagnostics diags;
    auto r = parse_gltf(std::span(data, size), g_folder, "fuzz.gltf", limits, diags);
    if (!r.ok()) {
        FUZZ_CHECK(!r.error().message.empty());
        return 0;
    }
    const GltfScene& s = r.value();
    uint64_t verts = 0, tris = 0;
    for (const GltfPrimitive& p : s.primitives) {
        verts += p.positions.size();
        tris += p.indices.size() / 3;
        FUZZ_CHECK(p.indices.size() % 3 == 0);
        for (uint32_t i : p.indices) FUZZ_CHECK(i < p.positions.size());
        FUZZ_CHECK(p.normals.empty() || p.normals.size() == p.positions.size());
        FUZZ_CHECK(p.uvs.empty() || p.uvs.size() == p.positions.size());
        FUZZ_CHECK(p.material >= -1 && p.material < static_cast<int>(s.materials.size()));
    }
    FUZZ_CHECK(verts <= limits.max_vertices && tris <= limits.max_triangles);
    uint64_t image_bytes = 0;
    for (const GltfImage& im : s.images) image_bytes += im.encoded.size();
    FUZZ_CHECK(image_bytes <= limits.max_image_bytes);
    for (const GltfMaterial& m : s.materials)
        FUZZ_CHECK(m.base_color_image >= -1 && m.base_color_image < static_cast<int>(s.images.size()));
    return 0;
}
