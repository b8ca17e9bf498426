// loaders/md3/md3_validate.cpp — the non-fatal MD3 checks (docs/md3-format.md §checks.quality):
// degenerate / duplicate triangles, unreferenced vertices, shader counts, engine and format limits,
// duplicate surface names, and frame bounds that do not contain the vertices.
#include <algorithm>
#include <array>
#include <set>

#include "loaders/md3/md3_internal.h"
#include "loaders/md3/md3_layout.h"

namespace md3r::md3_detail {

using namespace md3_layout;

void warn_surface_quality(const ReadContext& c, const Md3Surface& s) {
    const uint64_t at = s.file_offset;
    const std::string label = "surface '" + s.stored_name + "': ";
    const int tris = static_cast<int>(s.triangles.size());

    // Degenerate triangles (repeated index or zero area at frame 0), duplicates, unreferenced.
    if (s.num_verts > 0 && tris > 0) {
        int repeated = 0, zero_area = 0, duplicates = 0;
        std::vector<std::array<uint32_t, 3>> sorted;
        sorted.reserve(s.triangles.size());
        std::vector<char> used(static_cast<size_t>(s.num_verts), 0);
        for (const auto& t : s.triangles) {
            for (uint32_t i : t) used[i] = 1;
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
                ++repeated;
                continue;
            }
            auto p = [&](uint32_t v) {
                const auto& q = s.xyz[v];
                return glm::dvec3(q[0], q[1], q[2]);
            };
            if (glm::cross(p(t[1]) - p(t[0]), p(t[2]) - p(t[0])) == glm::dvec3(0.0)) ++zero_area;
            auto k = t;
            std::sort(k.begin(), k.end());
            sorted.push_back(k);
        }
        std::sort(sorted.begin(), sorted.end());
        for (size_t i = 1; i < sorted.size(); ++i) duplicates += sorted[i] == sorted[i - 1];
        const auto unused = std::count(used.begin(), used.end(), 0);
        if (repeated) c.warn(at, label + std::to_string(repeated) + " degenerate triangle(s) with a repeated index");
        if (zero_area) c.warn(at, label + std::to_string(zero_area) + " degenerate triangle(s) with zero area at frame 0");
        if (duplicates) c.warn(at, label + std::to_string(duplicates) + " duplicate triangle(s)");
        if (unused) c.warn(at, label + std::to_string(unused) + " unreferenced vertex(es)");
    }
    // Shader counts.
    if (s.shaders.empty()) c.warn(at, label + "surface has no shader; needs a skin");
    else if (s.shaders.size() > 1) c.info(at, label + std::to_string(s.shaders.size()) + " shaders");
    if (static_cast<int>(s.shaders.size()) > kQ3MaxShaders)
        c.warn(at, label + std::to_string(s.shaders.size()) + " shaders exceeds MD3 limit " + std::to_string(kQ3MaxShaders));
    // ioq3 renderergl1 limits (SHADER_MAX_VERTEXES 1000, SHADER_MAX_INDEXES 6000) and MD3 limits.
    if (s.num_verts > kGl1MaxVerts || tris > kGl1MaxTriangles)
        c.warn(at, label + std::to_string(s.num_verts) + " vertices, " + std::to_string(tris) +
                       " triangles: exceeds ioq3 gl1 limit (999 vertices, 1999 triangles; the game would refuse it)");
    if (s.num_verts > kQ3MaxVerts || tris > kQ3MaxTriangles)
        c.warn(at, label + std::to_string(s.num_verts) + " vertices, " + std::to_string(tris) +
                       " triangles: exceeds MD3 limit (4096 vertices, 8192 triangles)");
}

void warn_surface_names(const ReadContext& c, const Md3Model& m) {
    std::set<std::string> seen;
    for (const auto& s : m.surfaces)
        if (!seen.insert(s.name).second)
            c.warn(s.file_offset, "surface '" + s.stored_name + "': duplicate surface name '" + s.name +
                                      "' (skins map by name)");
}

void warn_frame_bounds(const ReadContext& c, const Md3Model& m, uint64_t ofs_frames) {
    int bad = 0, first_bad = -1, zero_radius = 0;
    constexpr float kEps = 1.0f / 64.0f + 1e-4f;
    for (int f = 0; f < m.num_frames; ++f) {
        const Md3Frame& fr = m.frames[static_cast<size_t>(f)];
        zero_radius += fr.radius == 0.0f;
        bool inside = true;
        for (const auto& s : m.surfaces) {
            for (int v = 0; v < s.num_verts && inside; ++v) {
                const vec3 p = s.position(f, v);
                inside = glm::all(glm::greaterThanEqual(p, fr.mins - kEps)) &&
                         glm::all(glm::lessThanEqual(p, fr.maxs + kEps));
            }
        }
        if (!inside) {
            ++bad;
            if (first_bad < 0) first_bad = f;
        }
    }
    if (bad)
        c.warn(ofs_frames + static_cast<uint64_t>(first_bad) * kFrameSize,
               std::to_string(bad) + " frame(s) have bounds that do not contain their vertices (first: frame " +
                   std::to_string(first_bad) + "); bounds are only used for culling");
    if (zero_radius) c.info(ofs_frames, std::to_string(zero_radius) + " frame(s) with radius 0");
}

}  // namespace md3r::md3_detail
