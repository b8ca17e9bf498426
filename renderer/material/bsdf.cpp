// renderer/material/bsdf.cpp — diffuse + single- and multiple-scatter GGX: evaluation, sampling, pdf.
#include "renderer/material/bsdf.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/sampling.h"
#include "renderer/material/ggx_energy.h"
#include "renderer/material/ggx_energy_grid.h"

namespace md3r {

Bsdf::Bsdf(const vec3& diffuse_albedo, float f0, float roughness)
    : diffuse_(glm::clamp(diffuse_albedo, vec3(0.0f), vec3(1.0f))),
      f0_(std::clamp(std::isfinite(f0) ? f0 : 0.0f, 0.0f, 1.0f)),
      f90_(std::min(1.0f, 50.0f * f0_)),
      roughness_(std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f)),
      alpha_(ggx_grid::alpha_of_roughness(roughness_)) {
    if (!specular_on()) {
        diffuse_norm_ = kInvPi;
        return;
    }
    const GgxEnergy avg = ggx_average_energy(roughness_);
    const float favg = f0_ + (f90_ - f0_) / 21.0f;  // 2 int F(mu) mu dmu for Schlick
    const float lost = 1.0f - avg.e1;
    const float k = favg * favg * avg.e1 / std::max(1e-6f, 1.0f - favg * lost);
    ms_albedo_ = lost > 1e-6f ? k : 0.0f;
    ms_k_ = lost > 1e-6f ? k / (kPi * lost) : 0.0f;
    const float es_avg = f0_ * avg.e1 + (f90_ - f0_) * avg.e5 + (lost > 1e-6f ? k * lost : 0.0f);
    diffuse_norm_ = es_avg < 1.0f - 1e-6f ? kInvPi / (1.0f - es_avg) : 0.0f;
}

float Bsdf::fresnel(float c) const {
    const float m = std::clamp(1.0f - c, 0.0f, 1.0f);
    const float m2 = m * m;
    return f0_ + (f90_ - f0_) * m2 * m2 * m;
}

Bsdf::Energy Bsdf::energy(float mu) const {
    Energy e;
    if (!specular_on()) return e;
    const GgxEnergy d = ggx_directional_energy(mu, roughness_);
    e.single = f0_ * d.e1 + (f90_ - f0_) * d.e5;
    e.ms = 1.0f - d.e1;
    const float es = e.single + ms_albedo_ * e.ms;
    e.diffuse = std::max(0.0f, 1.0f - es);
    return e;
}

Bsdf::Lobes Bsdf::lobes(const Energy& eo) const {
    Lobes l;
    const float a[3] = {eo.single, ms_albedo_ * eo.ms, luminance(diffuse_) * eo.diffuse};
    const float total = a[0] + a[1] + a[2];
    if (!(total > 0.0f)) return l;
    // Each lobe by its share of the albedo at mu_o (all weights then equal the albedo: least
    // variance), at least 1 % for a lobe that reflects anything.
    float p[3], sum = 0.0f;
    for (int i = 0; i < 3; ++i) sum += p[i] = a[i] > 0.0f ? std::max(a[i] / total, 0.01f) : 0.0f;
    l.single = p[0] / sum;
    l.ms = p[1] / sum;
    l.diffuse = p[2] / sum;
    return l;
}

vec3 Bsdf::albedo_at(float mu) const { return albedo_of(energy(mu)); }

vec3 Bsdf::eval(const vec3& wo, const vec3& wi) const { return eval(outgoing(wo), wi); }

Bsdf::Outgoing Bsdf::outgoing(const vec3& wo) const {
    Outgoing o;
    o.wo = wo;
    o.above = !(wo.z <= 0.0f);  // as the (wo, wi) overloads test it (NaN passes)
    if (!o.above) return o;
    o.eo = energy(wo.z);
    o.lobes = lobes(o.eo);
    return o;
}

vec3 Bsdf::eval(const Outgoing& o, const vec3& wi) const {
    if (!o.above || wi.z <= 0.0f) return vec3(0.0f);
    return eval(o.eo, o.wo, wi);
}

vec3 Bsdf::eval(const Energy& eo, const vec3& wo, const vec3& wi) const {
    const LobeValues v = eval_lobes(eo, wo, wi);
    return v.diffuse + v.specular;
}

Bsdf::LobeValues Bsdf::eval_lobes(const vec3& wo, const vec3& wi) const { return eval_lobes(outgoing(wo), wi); }

Bsdf::LobeValues Bsdf::eval_lobes(const Outgoing& o, const vec3& wi) const {
    if (!o.above || wi.z <= 0.0f) return {};
    return eval_lobes(o.eo, o.wo, wi);
}

Bsdf::LobeValues Bsdf::eval_lobes(const Energy& eo, const vec3& wo, const vec3& wi) const {
    const Energy ei = energy(wi.z);
    LobeValues v;
    v.diffuse = diffuse_ * (diffuse_norm_ * eo.diffuse * ei.diffuse);
    if (specular_on()) {
        const vec3 h = glm::normalize(wo + wi);
        const float d = ggx_d(h, alpha_);
        const float g = ggx_g1(wo, alpha_) * ggx_g1(wi, alpha_);
        v.specular = vec3(d * g * fresnel(glm::dot(wo, h)) / (4.0f * wo.z * wi.z) + ms_k_ * eo.ms * ei.ms);
    }
    return v;
}

float Bsdf::pdf(const vec3& wo, const vec3& wi) const { return pdf(outgoing(wo), wi); }

float Bsdf::pdf(const Outgoing& o, const vec3& wi) const {
    if (!o.above || wi.z <= 0.0f) return 0.0f;
    return pdf(o.lobes, o.wo, wi);
}

float Bsdf::pdf(const Lobes& l, const vec3& wo, const vec3& wi) const {
    float p = l.diffuse * cosine_hemisphere_pdf(wi.z);
    if (l.ms > 0.0f) p += l.ms * ggx_ms_pdf_mu(roughness_, wi.z) * (0.5f * kInvPi);
    if (l.single > 0.0f) {
        const vec3 h = glm::normalize(wo + wi);
        const float woh = glm::dot(wo, h);
        if (woh > 0.0f) p += l.single * ggx_vndf_pdf(wo, h, alpha_) / (4.0f * woh);
    }
    return p;
}

BsdfSample Bsdf::sample(const vec3& wo, const vec3& u) const { return sample(outgoing(wo), u); }

BsdfSample Bsdf::sample(const Outgoing& o, const vec3& u) const {
    BsdfSample s;
    if (!o.above) return s;
    const vec3& wo = o.wo;
    const Energy& eo = o.eo;
    const Lobes& l = o.lobes;
    if (u.x < l.single) {
        const vec3 h = sample_ggx_vndf(wo, alpha_, vec2(u.y, u.z));
        s.wi = glm::reflect(-wo, h);
    } else if (u.x < l.single + l.ms) {
        float pdf_mu = 0.0f;
        const float mu = ggx_ms_sample_mu(roughness_, u.y, pdf_mu);
        const float sin_t = std::sqrt(std::max(0.0f, 1.0f - mu * mu)), phi = 2.0f * kPi * u.z;
        s.wi = vec3(sin_t * std::cos(phi), sin_t * std::sin(phi), mu);
    } else if (l.diffuse > 0.0f) {
        s.wi = sample_cosine_hemisphere(vec2(u.y, u.z));
    } else {
        return s;  // reflects nothing
    }
    if (s.wi.z <= 0.0f) return s;
    s.pdf = pdf(l, wo, s.wi);
    if (!(s.pdf > 0.0f)) return s;
    s.weight = eval(eo, wo, s.wi) * (s.wi.z / s.pdf);
    s.ok = true;
    return s;
}

}  // namespace md3r
