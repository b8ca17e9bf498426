// loaders/md3/tag_lerp.cpp — tag interpolation with per-row normalisation and Gram-Schmidt.
#include "loaders/md3/tag_lerp.h"

#include <cmath>

namespace md3r {
namespace {

bool safe_normalize(vec3& v) {
    const float len = glm::length(v);
    if (!(len > 1e-12f) || !std::isfinite(len)) return false;
    v /= len;
    return true;
}

}  // namespace

Orientation orthonormalize(const vec3& origin, const vec3 rows[3]) {
    static const vec3 kIdentity[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    vec3 r[3];
    for (int i = 0; i < 3; ++i) {
        r[i] = rows[i];
        if (!safe_normalize(r[i])) r[i] = kIdentity[i];  // engine-like per-row normalisation
    }
    // Handedness of the (row-normalised) input: +1 right-handed, -1 mirrored.
    const float det = glm::dot(glm::cross(r[0], r[1]), r[2]);
    const float hand = det < 0.0f ? -1.0f : 1.0f;

    Orientation o;
    o.origin = origin;
    vec3 x = r[0];
    vec3 y = r[1] - glm::dot(r[1], x) * x;
    if (!safe_normalize(y)) {
        // y parallel to x: rebuild y from z (z x x is y for a right-handed frame).
        y = glm::cross(r[2], x) * hand;
        if (!safe_normalize(y)) {
            const vec3 helper = std::fabs(x.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
            y = glm::normalize(glm::cross(x, helper));
        }
    }
    o.axis[0] = x;
    o.axis[1] = y;
    o.axis[2] = glm::cross(x, y) * hand;
    return o;
}

Orientation normalized_tag_lerp(const Md3Tag& a, const Md3Tag& b, float frac) {
    const float wa = 1.0f - frac;
    const vec3 origin = a.origin * wa + b.origin * frac;
    vec3 rows[3];
    for (int i = 0; i < 3; ++i) rows[i] = a.axis[i] * wa + b.axis[i] * frac;
    return orthonormalize(origin, rows);
}

}  // namespace md3r
