// renderer/core/grid_lerp.h — where x in [0, 1] falls on n equidistant nodes: the two bracketing
// node indices and the fraction between them (shared by time steps and tabulated functions).
#pragma once

#include <algorithm>
#include <cmath>

namespace md3r {

struct GridLerp {
    int i0 = 0, i1 = 0;
    float f = 0.0f;
};

// x is clamped to [0, 1] (NaN → 0); n <= 1 gives node 0 with fraction 0.
inline GridLerp grid_lerp(float x, int n) {
    GridLerp g;
    if (n <= 1) return g;
    const float v = std::clamp(std::isfinite(x) ? x : 0.0f, 0.0f, 1.0f) * static_cast<float>(n - 1);
    g.i0 = std::min(static_cast<int>(v), n - 2);
    g.i1 = g.i0 + 1;
    g.f = v - static_cast<float>(g.i0);
    return g;
}

}  // namespace md3r
