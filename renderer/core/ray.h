// renderer/core/ray.h — a ray with one shutter time, kept for the whole path.
#pragma once

#include <limits>

#include "loaders/base/math.h"

namespace md3r {

struct Ray {
    vec3 origin{0.0f};
    vec3 dir{0.0f, 0.0f, -1.0f};
    float tmin = 0.0f;
    float tmax = std::numeric_limits<float>::infinity();
    float time = 0.5f;  // normalised shutter time in [0, 1]; never outside (Embree asserts)
};

}  // namespace md3r
