// loaders/gltf/gltf_finite.cpp — NaN/Inf positions, normals and texture coordinates of a baked
// glTF primitive (see gltf_finite.h for the rule).
#include "loaders/gltf/gltf_finite.h"

#include <cmath>
#include <cstdio>

namespace md3r {
namespace {

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string show(const glm::vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
    return b;
}

}  // namespace

Expected<void> refuse_nonfinite_positions(const GltfPrimitive& prim, const std::string& who, const SourceLoc& loc,
                                          const char* when) {
    for (size_t i = 0; i < prim.positions.size(); ++i)
        if (!finite3(prim.positions[i]))
            return fail(loc, "'" + who + "': POSITION of vertex " + std::to_string(i) + " is " + show(prim.positions[i]) +
                                 when + " (positions must be finite numbers)");
    return {};
}

void sanitize_normals_and_uvs(GltfPrimitive& prim, const std::string& who, const SourceLoc& loc, Diagnostics& diag) {
    size_t bad_normals = 0, first_bad = 0;
    for (size_t i = 0; i < prim.normals.size(); ++i) {
        const glm::vec3& n = prim.normals[i];
        if (!finite3(n) || !(n.x * n.x + n.y * n.y + n.z * n.z > 1e-20f)) {
            if (bad_normals++ == 0) first_bad = i;
        }
    }
    if (bad_normals > 0) {
        diag.warn(loc, "'" + who + "': " + std::to_string(bad_normals) + " NORMAL values are not finite or zero (first: vertex " +
                           std::to_string(first_bad) + " " + show(prim.normals[first_bad]) +
                           "); normals dropped, face normals used");
        prim.normals.clear();
    }
    size_t bad_uvs = 0;
    for (glm::vec2& uv : prim.uvs)
        for (int c = 0; c < 2; ++c)
            if (!std::isfinite(uv[c])) {
                uv[c] = 0.0f;
                ++bad_uvs;
            }
    if (bad_uvs > 0)
        diag.warn(loc, "'" + who + "': " + std::to_string(bad_uvs) + " TEXCOORD_0 values are not finite; set to 0");
}

}  // namespace md3r
