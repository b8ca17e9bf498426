// renderer/material/ggx_energy_grid.h — the (mu, roughness) grid of the GGX energy tables, shared by
// the build-time generator (table_gen/) and the run-time lookup (ggx_energy.cpp).
#pragma once

#include <algorithm>

namespace md3r::ggx_grid {

// Columns are uniform in x = sqrt(mu) (mu = cos theta_o), which puts a quarter of them below
// mu = 0.06, where the albedo of smooth lobes changes fastest; rows are uniform in perceptual
// roughness.
inline constexpr int kMu = 128;     // columns: x = sqrt(mu) = m / (kMu - 1)
inline constexpr int kRough = 64;   // rows: perceptual roughness = r / (kRough - 1)
inline constexpr float kMinAlpha = 1e-3f;

// GGX alpha of a perceptual roughness (the material's convention: alpha = roughness^2).
inline float alpha_of_roughness(float roughness) {
    const float r = std::clamp(roughness, 0.0f, 1.0f);
    return std::max(kMinAlpha, r * r);
}
inline float alpha_of_row(int r) { return alpha_of_roughness(static_cast<float>(r) / (kRough - 1)); }
inline float x_of_column(int m) { return static_cast<float>(m) / (kMu - 1); }
// The column's view cosine; mu = 0 (no visible microfacets) is integrated at 1e-4 instead.
inline float mu_of_column(int m) { return std::max(1e-4f, x_of_column(m) * x_of_column(m)); }

}  // namespace md3r::ggx_grid
