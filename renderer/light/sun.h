// renderer/light/sun.h — a distant disk light (the sun).
//
// `irradiance` is in W/m² (per RGB channel) on a surface facing the sun (normal incidence). For
// angular diameter d > 0 the sun is a disk of half-angle a = d/2 and constant radiance
// L = E / (pi sin²a) (the exact irradiance of a uniform disk at normal incidence), cone-sampled;
// d = 0 makes it a delta light (NEE only). `direction` points from the scene towards the sun.
#pragma once

#include "renderer/light/light.h"

namespace md3r {

class SunLight final : public Light {
public:
    SunLight(const vec3& direction, float angular_diameter_deg, const vec3& irradiance);
    LightSample sample(const vec3& p, vec2 u) const override;
    float pdf(const vec3& p, const vec3& wi) const override;
    vec3 radiance(const vec3& dir) const override;
    bool infinite() const override { return true; }
    bool delta() const override { return cos_max_ >= 1.0f; }
    float importance(const vec3& p, const vec3& n) const override;
    float hemisphere_share(const vec3&) const override { return one_minus_cos_; }  // 2 pi (1 - cos a) / 2 pi

private:
    vec3 dir_;
    float cos_max_ = 1.0f, one_minus_cos_ = 0.0f, sin_half_ = 0.0f;
    vec3 irradiance_, radiance_;
};

}  // namespace md3r
