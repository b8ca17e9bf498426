// renderer/core/frame.h — orthonormal basis around a unit normal (Duff et al. 2017) and colour helpers.
#pragma once

#include <cmath>

#include "loaders/base/math.h"

namespace md3r {

struct Frame {
    vec3 t{1, 0, 0}, b{0, 1, 0}, n{0, 0, 1};

    Frame() = default;
    explicit Frame(const vec3& normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float bb = n.x * n.y * a;
        t = vec3(1.0f + sign * n.x * n.x * a, sign * bb, -sign * n.x);
        b = vec3(bb, sign + n.y * n.y * a, -n.y);
    }
    vec3 to_local(const vec3& w) const { return {glm::dot(w, t), glm::dot(w, b), glm::dot(w, n)}; }
    vec3 to_world(const vec3& w) const { return w.x * t + w.y * b + w.z * n; }
};

// Rec.709 / sRGB-primaries luminance of linear RGB.
inline float luminance(const vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
inline float max_component(const vec3& c) { return std::fmax(c.r, std::fmax(c.g, c.b)); }

}  // namespace md3r
