// renderer/material/bsdf.h — the surface BSDF: energy-conserving, reciprocal diffuse + dielectric
// GGX specular (docs/material.md).
//
// f = f_ss + f_ms + f_d, all in the local shading frame (n = +Z), both directions pointing away:
// - f_ss: single-scatter GGX, D G1(wo) G1(wi) F(wo.h) / (4 mu_o mu_i), Schlick F with F0 = specular,
//   F90 = min(1, 50 F0) (specular = 0 turns the specular lobes off: a pure Lambertian);
// - f_ms: the energy single scattering loses, given back Kulla–Conty style:
//   k (1 - E1(mu_o)) (1 - E1(mu_i)) / (pi (1 - E1avg)), k = Favg^2 E1avg / (1 - Favg (1 - E1avg));
// - f_d: diffuse of the light the specular lobes do not reflect,
//   albedo (1 - Es(mu_o)) (1 - Es(mu_i)) / (pi (1 - Esavg)), Es = albedo of f_ss + f_ms.
// Each term is symmetric in (wo, wi), and for albedo 1 the directional albedo is 1 at every angle
// (up to the tables' integration error, < 0.1 %). eval() returns f (no cosine); sample() returns
// wi, pdf and the weight f·|cos θi|/pdf; each term is sampled by its own density (f_ss by visible
// normals, f_ms by its tabulated (1 - E1) mu shape, f_d by the cosine), chosen by its albedo share.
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
    Bsdf() : Bsdf(vec3(0.8f), 0.04f, 0.6f) {}
    Bsdf(const vec3& diffuse_albedo, float f0, float roughness);

    vec3 eval(const vec3& wo, const vec3& wi) const;
    // eval() split into the diffuse term and the specular (single + multiple scatter) terms; they
    // sum to eval() exactly. For lights that reach only one kind of lobe (light.diffuse/specular).
    struct LobeValues {
        vec3 diffuse{0.0f}, specular{0.0f};
    };
    LobeValues eval_lobes(const vec3& wo, const vec3& wi) const;
    float pdf(const vec3& wo, const vec3& wi) const;
    // u: three uniforms (lobe choice, 2D direction).
    BsdfSample sample(const vec3& wo, const vec3& u) const;
    // Directional albedo int f cos dwi for view cosine mu (from the energy tables).
    vec3 albedo_at(float mu) const;

    // Per-direction energy terms: 1 - E1(mu) and 1 - Es(mu).
    struct Energy {
        float ms = 0.0f, diffuse = 1.0f, single = 0.0f;  // single = albedo of f_ss
    };
    // Probabilities of sampling f_ss (visible normals), f_ms (ggx_ms_sample_mu) and f_d (cosine).
    struct Lobes {
        float single = 0.0f, ms = 0.0f, diffuse = 0.0f;
    };
    // The terms that depend on wo alone, looked up once for every eval / pdf / sample at one path
    // vertex (the integrator's light samples and BSDF sample share one wo). The overloads below
    // give exactly the results of the (wo, wi) ones.
    struct Outgoing {
        vec3 wo{0.0f, 0.0f, 1.0f};
        bool above = false;  // !(wo.z <= 0): otherwise every value is 0
        Energy eo;
        Lobes lobes;
    };
    Outgoing outgoing(const vec3& wo) const;
    vec3 eval(const Outgoing& o, const vec3& wi) const;
    LobeValues eval_lobes(const Outgoing& o, const vec3& wi) const;
    float pdf(const Outgoing& o, const vec3& wi) const;
    BsdfSample sample(const Outgoing& o, const vec3& u) const;
    // albedo_at(wo.z) from wo's terms already looked up (below the surface: the diffuse albedo).
    vec3 albedo_at(const Outgoing& o) const { return albedo_of(o.eo); }

    float alpha() const { return alpha_; }
    vec3 albedo() const { return diffuse_; }

private:
    vec3 diffuse_{0.8f};
    float f0_ = 0.04f, f90_ = 1.0f;
    float roughness_ = 0.6f, alpha_ = 0.36f;
    float ms_albedo_ = 0.0f;   // Kulla–Conty k: f_ms's albedo is k (1 - E1(mu))
    float ms_k_ = 0.0f;        // k / (pi (1 - E1avg)), f_ms's constant; 0 without specular
    float diffuse_norm_ = 0.0f;  // 1 / (pi (1 - Esavg))
    bool specular_on() const { return f90_ > 0.0f; }
    float fresnel(float c) const;
    Energy energy(float mu) const;
    vec3 albedo_of(const Energy& e) const { return vec3(e.single + ms_albedo_ * e.ms) + diffuse_ * e.diffuse; }
    Lobes lobes(const Energy& eo) const;
    // eval / pdf with the wo-dependent terms already looked up (both directions above the surface).
    vec3 eval(const Energy& eo, const vec3& wo, const vec3& wi) const;
    LobeValues eval_lobes(const Energy& eo, const vec3& wo, const vec3& wi) const;
    float pdf(const Lobes& l, const vec3& wo, const vec3& wi) const;
};

}  // namespace md3r
