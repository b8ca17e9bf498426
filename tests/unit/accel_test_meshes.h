// tests/unit/accel_test_meshes.h — small synthetic meshes and ray helpers for the accel tests.
#pragma once

#include <vector>

#include "renderer/accel/accel.h"

namespace md3r::test {

// One triangle per time step: steps[k] = {p0, p1, p2}.
inline TriangleMesh triangle_mesh(const std::vector<std::array<vec3, 3>>& steps) {
    TriangleMesh m;
    m.allocate(3, static_cast<int>(steps.size()), false);
    m.indices = {0, 1, 2};
    for (size_t k = 0; k < steps.size(); ++k)
        for (uint32_t v = 0; v < 3; ++v) m.set_position(static_cast<int>(k), v, steps[k][v]);
    return m;
}

// Axis-aligned quad [x0,x1]×[y0,y1] at depth z, facing +z, 2 triangles (0,1,2), (0,2,3),
// uv = ((x-x0)/(x1-x0), (y1-y)/(y1-y0)) (t down).
inline TriangleMesh quad_mesh(float x0, float y0, float x1, float y1, float z) {
    TriangleMesh m;
    m.allocate(4, 1, false);
    m.set_position(0, 0, {x0, y0, z});
    m.set_position(0, 1, {x1, y0, z});
    m.set_position(0, 2, {x1, y1, z});
    m.set_position(0, 3, {x0, y1, z});
    m.indices = {0, 1, 2, 0, 2, 3};
    m.uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};
    return m;
}

inline Ray down_ray(float x, float y, float z = 0.0f, float time = 0.5f) {
    Ray r;
    r.origin = {x, y, z};
    r.dir = {0.0f, 0.0f, -1.0f};
    r.time = time;
    return r;
}

inline std::unique_ptr<Accel> make_accel(BvhPolicy p = BvhPolicy::Auto) {
    auto a = Accel::create(p);
    return a ? std::move(a.value()) : nullptr;
}

}  // namespace md3r::test
