// renderer/material/bsdf.cpp — diffuse + GGX evaluation, sampling and pdf.
#include "renderer/material/bsdf.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/sampling.h"

namespace md3r {

Bsdf::Bsdf(const vec3& diffuse_albedo, float f0, float roughness)
    : diffuse_(glm::clamp(diffuse_albedo, vec3(0.0f), vec3(1.0f))),
      f0_(std::clamp(f0, 0.0f, 1.0f)),
      f90_(std::min(1.0f, 50.0f * std::clamp(f0, 0.0f, 1.0f))),
      alpha_(std::max(1e-3f, std::clamp(roughness, 0.0f, 1.0f) * std::clamp(roughness, 0.0f, 1.0f))) {}

float Bsdf::fresnel(float c) const {
    const float m = std::clamp(1.0f - c, 0.0f, 1.0f);
    const float m2 = m * m;
    return f0_ + (f90_ - f0_) * m2 * m2 * m;
}

float Bsdf::spec_probability(const vec3& wo) const {
    if (f90_ <= 0.0f) return 0.0f;
    const float fs = fresnel(wo.z);
    const float fd = (1.0f - fs) * luminance(diffuse_);
    if (fd <= 0.0f) return 1.0f;
    return std::clamp(fs / (fs + fd), 0.1f, 0.9f);
}

vec3 Bsdf::eval(const vec3& wo, const vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return vec3(0.0f);
    vec3 f = diffuse_ * (kInvPi * (1.0f - fresnel(wo.z)));
    if (f90_ > 0.0f) {
        const vec3 h = glm::normalize(wo + wi);
        const float d = ggx_d(h, alpha_);
        const float g = ggx_g1(wo, alpha_) * ggx_g1(wi, alpha_);
        f += vec3(d * g * fresnel(glm::dot(wo, h)) / (4.0f * wo.z * wi.z));
    }
    return f;
}

float Bsdf::pdf(const vec3& wo, const vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    const float ps = spec_probability(wo);
    float p = (1.0f - ps) * cosine_hemisphere_pdf(wi.z);
    if (ps > 0.0f) {
        const vec3 h = glm::normalize(wo + wi);
        const float woh = glm::dot(wo, h);
        if (woh > 0.0f) p += ps * ggx_vndf_pdf(wo, h, alpha_) / (4.0f * woh);
    }
    return p;
}

BsdfSample Bsdf::sample(const vec3& wo, const vec3& u) const {
    BsdfSample s;
    if (wo.z <= 0.0f) return s;
    const float ps = spec_probability(wo);
    if (u.x < ps) {
        const vec3 h = sample_ggx_vndf(wo, alpha_, vec2(u.y, u.z));
        s.wi = glm::reflect(-wo, h);
    } else {
        s.wi = sample_cosine_hemisphere(vec2(u.y, u.z));
    }
    if (s.wi.z <= 0.0f) return s;
    s.pdf = pdf(wo, s.wi);
    if (!(s.pdf > 0.0f)) return s;
    s.weight = eval(wo, s.wi) * (s.wi.z / s.pdf);
    s.ok = true;
    return s;
}

}  // namespace md3r
