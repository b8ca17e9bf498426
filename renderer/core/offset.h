// renderer/core/offset.h — self-intersection avoidance: move a ray origin off a surface by an
// amount scaled to the float ULPs of the position (Wächter & Binder, Ray Tracing Gems ch. 6),
// along the geometric normal flipped to the side the new ray leaves on.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "loaders/base/math.h"

namespace md3r {

// p: point on the surface; n: unit geometric normal pointing to the side the ray leaves on.
inline vec3 offset_ray_origin(const vec3& p, const vec3& n) {
    constexpr float kOrigin = 1.0f / 32.0f;
    constexpr float kFloatScale = 1.0f / 65536.0f;
    constexpr float kIntScale = 256.0f;
    vec3 r;
    for (int i = 0; i < 3; ++i) {
        const int32_t of = static_cast<int32_t>(kIntScale * n[i]);
        const int32_t bits = std::bit_cast<int32_t>(p[i]);
        const float pi = std::bit_cast<float>(bits + (p[i] < 0.0f ? -of : of));
        r[i] = std::fabs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : pi;
    }
    return r;
}

// Origin for a ray leaving the surface in direction dir (ng: unit geometric normal, any side).
inline vec3 offset_for_direction(const vec3& p, const vec3& ng, const vec3& dir) {
    return offset_ray_origin(p, glm::dot(dir, ng) >= 0.0f ? ng : -ng);
}

}  // namespace md3r
