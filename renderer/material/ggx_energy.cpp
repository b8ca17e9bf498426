// renderer/material/ggx_energy.cpp — bilinear lookups (in sqrt(mu) and roughness) into the generated
// GGX energy tables.
#include "renderer/material/ggx_energy.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/grid_lerp.h"
#include "renderer/material/ggx_energy_grid.h"

namespace md3r {

namespace {

#include "ggx_energy_tables.inc"

float lerp(float a, float b, float f) { return a + (b - a) * f; }

}  // namespace

GgxEnergy ggx_directional_energy(float mu, float roughness) {
    using namespace ggx_grid;
    const GridLerp m = grid_lerp(std::sqrt(std::clamp(std::isfinite(mu) ? mu : 0.0f, 0.0f, 1.0f)), kMu);
    const GridLerp r = grid_lerp(roughness, kRough);
    auto at = [&](const float* t) {
        const float lo = lerp(t[r.i0 * kMu + m.i0], t[r.i0 * kMu + m.i1], m.f);
        const float hi = lerp(t[r.i1 * kMu + m.i0], t[r.i1 * kMu + m.i1], m.f);
        return lerp(lo, hi, r.f);
    };
    return {at(kE1), at(kE5)};
}

GgxEnergy ggx_average_energy(float roughness) {
    const GridLerp r = grid_lerp(roughness, ggx_grid::kRough);
    return {lerp(kE1Avg[r.i0], kE1Avg[r.i1], r.f), lerp(kE5Avg[r.i0], kE5Avg[r.i1], r.f)};
}

namespace {

const float* ms_row(float roughness) {
    const float r = std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f);
    const int row = std::clamp(static_cast<int>(std::lround(r * (ggx_grid::kRough - 1))), 0, ggx_grid::kRough - 1);
    return kMsCdf + row * ggx_grid::kMu;
}

// Density per unit mu at x = sqrt(mu) in segment j: mass / width_x / (dmu/dx = 2x).
float density_mu(const float* cdf, int j, float x) {
    const float width = 1.0f / static_cast<float>(ggx_grid::kMu - 1);
    return x > 0.0f ? (cdf[j + 1] - cdf[j]) / width / (2.0f * x) : 0.0f;
}

}  // namespace

float ggx_ms_sample_mu(float roughness, float u, float& pdf_mu) {
    const float* cdf = ms_row(roughness);
    const int n = ggx_grid::kMu;
    const float v = std::clamp(u, 0.0f, 1.0f);
    // Segment j with cdf[j] <= v < cdf[j + 1] (skipping empty segments).
    int j = static_cast<int>(std::upper_bound(cdf, cdf + n, v) - cdf) - 1;
    j = std::clamp(j, 0, n - 2);
    while (j > 0 && !(cdf[j + 1] > cdf[j])) --j;
    const float mass = cdf[j + 1] - cdf[j];
    const float t = mass > 0.0f ? std::clamp((v - cdf[j]) / mass, 0.0f, 1.0f) : 0.5f;
    const float x = (static_cast<float>(j) + t) / static_cast<float>(n - 1);
    pdf_mu = density_mu(cdf, j, x);
    return x * x;
}

float ggx_ms_pdf_mu(float roughness, float mu) {
    if (!(mu > 0.0f) || mu > 1.0f) return 0.0f;
    const float* cdf = ms_row(roughness);
    const float x = std::sqrt(mu);
    const int j = std::clamp(static_cast<int>(x * static_cast<float>(ggx_grid::kMu - 1)), 0, ggx_grid::kMu - 2);
    return density_mu(cdf, j, x);
}

}  // namespace md3r
