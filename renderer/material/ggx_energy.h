// renderer/material/ggx_energy.h — directional and average albedo of single-scatter GGX, from the
// tables generated at build time (table_gen/make_ggx_energy_tables.cpp; docs/material.md).
//
// E1(mu, r): albedo with Fresnel = 1; E5(mu, r): albedo weighted by Schlick's (1 - wo.h)^5, so a
// Schlick lobe (F0, F90) has albedo F0 E1 + (F90 - F0) E5. Lookups are bilinear in (sqrt mu, roughness);
// the averages 2 int E mu dmu are exact for that interpolant, so energy sums close at run time.
#pragma once

namespace md3r {

struct GgxEnergy {
    float e1 = 0.0f, e5 = 0.0f;
};

// Directional albedos at view cosine mu (clamped to [0, 1]) and perceptual roughness (clamped).
GgxEnergy ggx_directional_energy(float mu, float roughness);
// Cosine-weighted averages over the hemisphere, 2 int_0^1 E(mu) mu dmu.
GgxEnergy ggx_average_energy(float roughness);

// Sampling density for the multiple-scattering lobe, whose cosine-weighted shape (1 - E1(mu)) mu
// peaks at grazing angles for smooth lobes (cosine sampling gave fireflies of weight ~170): mu is
// drawn from a density piecewise constant in x = sqrt(mu) with the segment masses of
// (1 - E1) mu of the nearest roughness row. pdf values are per unit mu.
float ggx_ms_sample_mu(float roughness, float u, float& pdf_mu);
float ggx_ms_pdf_mu(float roughness, float mu);

}  // namespace md3r
