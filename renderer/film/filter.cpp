// renderer/film/filter.cpp — box, Gaussian (sigma = radius / 3, shifted to reach 0 at the radius)
// and Blackman–Harris (4-term, centred, 0 at the radius) filters.
#include "renderer/film/filter.h"

#include <algorithm>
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

FilterSampler::FilterSampler(const PixelFilter& filter) : filter_(filter) {
    if (!(filter_.radius > 0.0f)) filter_.radius = 0.5f;
    box_ = filter_.kind == FilterKind::Box;
    const float r = filter_.radius;
    // 256-bin fit: bin masses by a 4-point midpoint rule (the filters are smooth inside a bin).
    constexpr int kBins = 256;
    const double width = 2.0 * r / kBins;
    std::array<double, kBins + 1> cdf{};
    for (int i = 0; i < kBins; ++i) {
        double m = 0.0;
        for (int k = 0; k < 4; ++k) m += filter_.eval(static_cast<float>(-r + (i + (k + 0.5) / 4.0) * width));
        cdf[i + 1] = cdf[i] + m / 4.0 * width;
    }
    const double total = cdf[kBins];
    inv_norm_ = static_cast<float>(1.0 / (total * total));
    // Invert the piecewise-linear CDF at u = k / kInverse.
    int bin = 0;
    for (int k = 0; k <= kInverse; ++k) {
        const double u = total * k / kInverse;
        while (bin < kBins - 1 && cdf[bin + 1] < u) ++bin;
        const double m = cdf[bin + 1] - cdf[bin];
        const double t = m > 0.0 ? std::clamp((u - cdf[bin]) / m, 0.0, 1.0) : 0.0;
        inverse_[k] = static_cast<float>(-r + (bin + t) * width);
    }
    inverse_[0] = -r;
    inverse_[kInverse] = r;
}

float FilterSampler::sample_1d(float u, float& pdf) const {
    const float r = filter_.radius;
    const float v = std::clamp(u, 0.0f, 1.0f) * kInverse;
    const int k = std::min(static_cast<int>(v), kInverse - 1);
    const float x0 = inverse_[k], x1 = inverse_[k + 1];
    const float dx = x1 - x0;
    // Density of x: each u-cell of width 1 / kInverse maps linearly onto [x0, x1].
    pdf = dx > 0.0f ? 1.0f / (kInverse * dx) : 0.0f;
    return std::clamp(x0 + (v - static_cast<float>(k)) * dx, -r, r);
}

FilterSampler::Offset FilterSampler::sample(vec2 u) const {
    Offset o;
    if (box_) {
        o.offset = (u * 2.0f - vec2(1.0f)) * filter_.radius;
        return o;
    }
    float px = 0.0f, py = 0.0f;
    o.offset = vec2(sample_1d(u.x, px), sample_1d(u.y, py));
    const float p = px * py;
    // f / pdf = (int f)^2 where the fit is exact: normalise that to 1 (a box gives exactly 1).
    o.weight = p > 0.0f ? filter_.eval(o.offset.x) * filter_.eval(o.offset.y) / p * inv_norm_ : 0.0f;
    return o;
}

}  // namespace md3r
