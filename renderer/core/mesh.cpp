// renderer/core/mesh.cpp — TriangleMesh array allocation and the AlphaMask texel test.
#include "renderer/core/mesh.h"

#include <cmath>

namespace md3r {

namespace {

// Texel index of coordinate c in [0, n) with wrap addressing, nearest texel. Non-finite → 0.
int wrap_texel(float c, int n) {
    if (!std::isfinite(c)) return 0;
    const float f = c - std::floor(c);  // [0, 1], may round to 1.0f for tiny negative c
    int i = static_cast<int>(f * static_cast<float>(n));
    if (i >= n) i = n - 1;
    if (i < 0) i = 0;
    return i;
}

}  // namespace

bool AlphaMask::passes(float s, float t) const {
    if (width <= 0 || height <= 0 ||
        alpha.size() < static_cast<size_t>(width) * static_cast<size_t>(height))
        return true;  // no usable mask: treat as opaque
    const int x = wrap_texel(s, width);
    const int y = wrap_texel(t, height);
    const uint8_t a = alpha[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
    switch (func) {
        case Func::GT0: return a > 0;
        case Func::LT128: return a < 128;
        case Func::GE128: return a >= 128;
    }
    return true;
}

void TriangleMesh::allocate(uint32_t verts, int steps, bool with_normals) {
    num_vertices = verts;
    const int k = steps < 0 ? 0 : steps;
    positions.assign(static_cast<size_t>(k), std::vector<float>(3 * static_cast<size_t>(verts) + 1, 0.0f));
    if (with_normals)
        normals.assign(static_cast<size_t>(k), std::vector<vec3>(verts, vec3(0.0f, 0.0f, 1.0f)));
    else
        normals.clear();
}

}  // namespace md3r
