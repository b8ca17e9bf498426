// renderer/light/area_lights.h — sphere and quad area lights (analytic shapes, not in the accel).
//
// `radiance` is the emitted radiance of the surface. The sphere emits from its whole surface and is
// sampled by the cone it subtends (uniform in solid angle; area sampling of the visible cap when
// the point is inside is not supported: pdf 0). The quad is a parallelogram (corner + edges e1, e2,
// any angle between them), emits from its front side, normal = normalize(e1 × e2), area |e1 × e2|,
// and is sampled uniformly by area, converted to solid angle: pdf = dist² / (area · |cos θ_light|).
// Both lights are opaque to every ray but the shadow ray aimed at them (docs/material.md).
#pragma once

#include "renderer/light/light.h"

namespace md3r {

class SphereLight final : public Light {
public:
    SphereLight(const vec3& center, float radius, const vec3& radiance);
    LightSample sample(const vec3& p, vec2 u) const override;
    float pdf(const vec3& p, const vec3& wi) const override;
    vec3 radiance(const vec3& dir) const override;
    bool intersect(const Ray& ray, float& t) const override;
    bool infinite() const override { return false; }
    float importance(const vec3& p, const vec3& n) const override;
    float hemisphere_share(const vec3& p) const override;

private:
    vec3 c_;
    float r_;
    vec3 L_;
};

class QuadLight final : public Light {
public:
    QuadLight(const vec3& corner, const vec3& e1, const vec3& e2, const vec3& radiance);
    LightSample sample(const vec3& p, vec2 u) const override;
    float pdf(const vec3& p, const vec3& wi) const override;
    vec3 radiance(const vec3& dir) const override;
    bool intersect(const Ray& ray, float& t) const override;
    bool infinite() const override { return false; }
    float importance(const vec3& p, const vec3& n) const override;
    float hemisphere_share(const vec3& p) const override;

private:
    vec3 o_, e1_, e2_, n_;
    float area_;
    vec3 L_;
    bool hit(const vec3& o, const vec3& d, float tmin, float tmax, float& t) const;
};

}  // namespace md3r
