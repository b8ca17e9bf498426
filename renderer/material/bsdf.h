// renderer/material/bsdf.h — Lambert diffuse + GGX microfacet specular with Schlick Fresnel.
//
// All directions are in the local shading frame (n = +Z), both pointing away from the surface.
// eval() returns f(wo, wi) (without the cosine); sample() returns wi, pdf and the sample weight
// f·|cos θi|/pdf. Energy: the diffuse lobe is scaled by (1 - F(cos θo)) so that the specular
// lobe's reflectance is taken out of it (white furnace ≤ 1). Schlick uses F90 = min(1, 50·F0)
// (specular = 0 turns the specular lobe off entirely, giving a pure Lambertian).
#pragma once

#include "loaders/base/math.h"

namespace md3r {

struct BsdfSample {
    vec3 wi{0.0f};
    vec3 weight{0.0f};   // f · cos / pdf
    float pdf = 0.0f;    // solid angle
    bool ok = false;
};

class Bsdf {
public:
    Bsdf() = default;
    Bsdf(const vec3& diffuse_albedo, float f0, float roughness);

    vec3 eval(const vec3& wo, const vec3& wi) const;
    float pdf(const vec3& wo, const vec3& wi) const;
    // u: three uniforms (lobe choice, 2D direction).
    BsdfSample sample(const vec3& wo, const vec3& u) const;

    float alpha() const { return alpha_; }
    vec3 albedo() const { return diffuse_; }

private:
    vec3 diffuse_{0.8f};
    float f0_ = 0.04f, f90_ = 1.0f;
    float alpha_ = 0.36f;
    float fresnel(float c) const;
    float spec_probability(const vec3& wo) const;
};

}  // namespace md3r
