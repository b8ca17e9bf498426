// renderer/film/filter.cpp — box, Gaussian (sigma = radius / 3, shifted to reach 0 at the radius)
// and Blackman–Harris (4-term, centred, 0 at the radius) filters.
#include "renderer/film/filter.h"

#include <cmath>

namespace md3r {

float PixelFilter::eval(float x) const {
    const float r = radius > 0.0f ? radius : 0.5f;
    const float ax = std::fabs(x);
    if (ax > r) return 0.0f;
    switch (kind) {
        case FilterKind::Box:
            return 1.0f;
        case FilterKind::Gaussian: {
            const float s = r / 3.0f;
            const float inv = 1.0f / (2.0f * s * s);
            return std::fmax(0.0f, std::exp(-ax * ax * inv) - std::exp(-r * r * inv));
        }
        case FilterKind::BlackmanHarris: {
            const float p = 3.14159265358979f * ax / r;
            return std::fmax(0.0f, 0.35875f + 0.48829f * std::cos(p) + 0.14128f * std::cos(2.0f * p) +
                                       0.01168f * std::cos(3.0f * p));
        }
    }
    return 0.0f;
}

}  // namespace md3r
