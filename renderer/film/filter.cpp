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
    const float r = filter_.radius, width = 2.0f * r / kBins;
    double total = 0.0;
    std::array<double, kBins> mass{};
    for (int i = 0; i < kBins; ++i) {
        // Bin mass by a 4-point midpoint rule (the filters are smooth inside a bin).
        double m = 0.0;
        for (int k = 0; k < 4; ++k) m += filter_.eval(-r + (i + (k + 0.5f) / 4.0f) * width);
        mass[i] = m / 4.0 * width;
        total += mass[i];
    }
    double acc = 0.0;
    for (int i = 0; i < kBins; ++i) {
        cdf_[i] = static_cast<float>(acc / total);
        pdf_[i] = static_cast<float>(mass[i] / total / width);
        acc += mass[i];
    }
    cdf_[kBins] = 1.0f;
    inv_norm_ = static_cast<float>(1.0 / (total * total));
}

float FilterSampler::sample_1d(float u, float& pdf) const {
    const float v = std::clamp(u, 0.0f, 1.0f);
    int i = static_cast<int>(std::upper_bound(cdf_.begin(), cdf_.end(), v) - cdf_.begin()) - 1;
    i = std::clamp(i, 0, kBins - 1);
    while (i > 0 && !(pdf_[i] > 0.0f)) --i;
    const float mass = cdf_[i + 1] - cdf_[i];
    const float t = mass > 0.0f ? std::clamp((v - cdf_[i]) / mass, 0.0f, 1.0f) : 0.5f;
    const float width = 2.0f * filter_.radius / kBins;
    pdf = pdf_[i];
    return std::clamp(-filter_.radius + (static_cast<float>(i) + t) * width, -filter_.radius, filter_.radius);
}

FilterSampler::Offset FilterSampler::sample(vec2 u) const {
    Offset o;
    float px = 0.0f, py = 0.0f;
    o.offset = vec2(sample_1d(u.x, px), sample_1d(u.y, py));
    const float p = px * py;
    // f / pdf = (int f)^2 where the fit is exact: normalise that to 1 (a box gives exactly 1).
    o.weight = p > 0.0f ? filter_.eval(o.offset.x) * filter_.eval(o.offset.y) / p * inv_norm_ : 0.0f;
    return o;
}

}  // namespace md3r
