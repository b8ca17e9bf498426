// tests/fuzz/fuzz_md3.cpp — libFuzzer entry point for read_md3 (loaders/md3): any input must parse
// or fail cleanly; a parsed model must respect its counts, caps and index bounds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "loaders/md3/md3_reader.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    Md3Options opt;
    opt.max_file_bytes = 4u << 20;
    Diagnostics diags;
    auto r = read_md3(std::span(reinterpret_cast<const std::byte*>(data), size), "fuzz.md3", opt, diags);
    if (!r.ok()) {
        FUZZ_CHECK(!r.error().message.empty());
        return 0;
    }
    const Md3Model& m = r.value();
    FUZZ_CHECK(m.num_frames >= 0 && m.num_frames <= opt.max_frames);
    FUZZ_CHECK(m.num_tags >= 0 && m.num_tags <= opt.max_tags);
    FUZZ_CHECK(m.frames.size() == static_cast<size_t>(m.num_frames));
    FUZZ_CHECK(m.tags.size() == static_cast<size_t>(m.num_frames) * static_cast<size_t>(m.num_tags));
    FUZZ_CHECK(m.surfaces.size() <= static_cast<size_t>(opt.max_surfaces));
    for (const Md3Surface& s : m.surfaces) {
        FUZZ_CHECK(s.num_verts >= 0 && s.num_verts <= opt.max_verts);
        FUZZ_CHECK(s.triangles.size() <= static_cast<size_t>(opt.max_triangles));
        FUZZ_CHECK(s.shaders.size() <= static_cast<size_t>(opt.max_shaders));
        FUZZ_CHECK(s.st.size() == static_cast<size_t>(s.num_verts));
        const size_t fv = static_cast<size_t>(s.num_frames) * static_cast<size_t>(s.num_verts);
        FUZZ_CHECK(s.xyz.size() == fv);
        FUZZ_CHECK(s.normal_codes.size() == fv);
        FUZZ_CHECK(s.normals.size() == fv);
        for (const auto& t : s.triangles)
            for (uint32_t i : t) FUZZ_CHECK(i < static_cast<uint32_t>(s.num_verts));
        for (const vec3& n : s.normals) {
            FUZZ_CHECK(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
            const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
            FUZZ_CHECK(std::fabs(len - 1.0f) < 1e-3f);
        }
        FUZZ_CHECK(s.file_offset < size);
    }
    if (m.num_frames > 0)
        for (int t = 0; t < m.num_tags; ++t) (void)m.find_tag(m.num_frames - 1, m.tags[static_cast<size_t>(t)].name);
    return 0;
}
