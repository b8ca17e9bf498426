// renderer/light/sun.cpp — sun disk sampling.
#include "renderer/light/sun.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/sampling.h"

namespace md3r {

SunLight::SunLight(const vec3& direction, float angular_diameter_deg, const vec3& irradiance)
    : dir_(glm::dot(direction, direction) > 0.0f ? glm::normalize(direction) : vec3(0, 1, 0)),
      irradiance_(irradiance) {
    const float half = glm::radians(std::clamp(angular_diameter_deg, 0.0f, 90.0f)) * 0.5f;
    cos_max_ = half > 0.0f ? std::cos(half) : 1.0f;
    const float sh = std::sin(0.5f * half);
    one_minus_cos_ = 2.0f * sh * sh;
    if (one_minus_cos_ <= 0.0f) cos_max_ = 1.0f;
    const float s = std::sin(half);
    sin_half_ = s;
    radiance_ = half > 0.0f && cos_max_ < 1.0f ? irradiance / (kPi * s * s) : vec3(0.0f);
}

LightSample SunLight::sample(const vec3&, vec2 u) const {
    LightSample s;
    if (delta()) {
        s.wi = dir_;
        s.radiance = irradiance_;
        s.pdf = 1.0f;
        s.delta = true;
        return s;
    }
    s.wi = glm::normalize(Frame(dir_).to_world(sample_uniform_cone_1mc(u, one_minus_cos_)));
    s.radiance = radiance_;
    s.pdf = uniform_cone_pdf_1mc(one_minus_cos_);
    return s;
}

float SunLight::pdf(const vec3&, const vec3& wi) const {
    if (delta()) return 0.0f;
    return glm::dot(wi, dir_) >= cos_max_ ? uniform_cone_pdf_1mc(one_minus_cos_) : 0.0f;
}

vec3 SunLight::radiance(const vec3& dir) const {
    if (delta()) return vec3(0.0f);
    return glm::dot(dir, dir_) >= cos_max_ ? radiance_ : vec3(0.0f);
}

// Irradiance times the cosine at the receiver; the disk's edge still reaches sin(half) below its
// centre's horizon.
float SunLight::importance(const vec3&, const vec3& n) const {
    return luminance(irradiance_) * std::clamp(glm::dot(n, dir_) + sin_half_, 0.0f, 1.0f);
}

}  // namespace md3r
