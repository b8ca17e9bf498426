// renderer/core/surface_hit.h — the shading record of one ray/surface intersection, in world space.
#pragma once

#include <cstdint>

#include "loaders/base/math.h"

namespace md3r {

struct SurfaceHit {
    vec3 p{0.0f};          // hit point (interpolated at the ray's time)
    vec3 ng{0.0f, 0.0f, 1.0f};  // unit geometric normal, flipped to face the incoming ray
    vec3 n{0.0f, 0.0f, 1.0f};   // unit shading normal, on the same side as ng
    vec2 uv{0.0f};         // texture coordinates (MD3 st; t down)
    vec2 dst_dx{0.0f}, dst_dy{0.0f};  // screen-space st derivatives (zero = point lookup)
    vec3 dpdu{0.0f}, dpdv{0.0f};      // surface parameterisation by st (zero when degenerate)
    float t = 0.0f;        // ray distance
    bool back_face = false;  // true when the ray hit the back (cw) side of the triangle
    uint32_t mesh = 0, prim = 0, material = 0;
    float b1 = 0.0f, b2 = 0.0f;  // barycentrics (u, v of the hit)
};

}  // namespace md3r
