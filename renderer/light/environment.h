// renderer/light/environment.h — constant and lat-long (importance-sampled) environment lights.
//
// Lat-long convention (after undoing `rotation_deg` about +Y): theta = acos(dir.y) runs from the
// top row (v = 0, +Y) to the bottom row (v = 1, -Y); phi = atan2(dir.x, -dir.z) in [0, 2pi) runs
// with u: u = 0 looks down -Z, u = 0.25 at +X, u = 0.5 at +Z, u = 0.75 at -X. Texels are looked up
// nearest (so the piecewise-constant sampling density matches the radiance exactly); the sampling
// weight of a texel is its luminance × sin(theta) and pdf_solid_angle = pdf_uv / (2 pi^2 sin theta).
#pragma once

#include "loaders/base/image_data.h"
#include "renderer/light/distribution.h"
#include "renderer/light/light.h"

namespace md3r {

// Without a normal it is sampled uniformly over the sphere; at a surface, cosine-weighted over the
// normal's hemisphere (no sample wasted below the horizon; for a diffuse surface under an unblocked
// sky the estimate is exact).
class ConstantEnvironment final : public Light {
public:
    explicit ConstantEnvironment(const vec3& radiance) : radiance_(radiance) {}
    LightSample sample(const vec3& p, vec2 u) const override;
    float pdf(const vec3& p, const vec3& wi) const override;
    LightSample sample_at(const vec3& p, const vec3& n, vec2 u) const override;
    float pdf_at(const vec3& p, const vec3& n, const vec3& wi) const override;
    // Four samples at a time in SSE lanes, the same operations as sample_at (environment_simd.cpp).
    void sample_at_n(const vec3& p, const Frame& frame, const vec2* u, int count, LightSample* out) const override;
    vec3 radiance(const vec3& dir) const override;
    bool infinite() const override { return true; }
    float importance(const vec3& p, const vec3& n) const override;
    float hemisphere_share(const vec3& p) const override;

private:
    vec3 radiance_;
};

class EnvironmentMap final : public Light {
public:
    // image: linear RGB (alpha ignored). intensity scales the radiance.
    EnvironmentMap(const ImageRGBA& image, float rotation_deg, float intensity);
    LightSample sample(const vec3& p, vec2 u) const override;
    float pdf(const vec3& p, const vec3& wi) const override;
    vec3 radiance(const vec3& dir) const override;
    bool infinite() const override { return true; }
    float importance(const vec3& p, const vec3& n) const override;
    float hemisphere_share(const vec3& p) const override;

    // Direction ↔ lat-long coordinates in [0,1)^2 (world space, rotation applied).
    vec2 dir_to_uv(const vec3& dir) const;
    vec3 uv_to_dir(vec2 uv) const;

private:
    int w_ = 0, h_ = 0;
    std::vector<vec3> texels_;
    float rot_cos_ = 1.0f, rot_sin_ = 0.0f;
    float intensity_ = 1.0f;
    float mean_luminance_ = 0.0f;  // solid-angle mean of the radiance's luminance (intensity applied)
    Distribution2D dist_;
    vec3 texel(vec2 uv) const;
};

}  // namespace md3r
