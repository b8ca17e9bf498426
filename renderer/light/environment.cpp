// renderer/light/environment.cpp — constant and lat-long environment lights.
#include "renderer/light/environment.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/sampling.h"

namespace md3r {

LightSample ConstantEnvironment::sample(const vec3&, vec2 u) const {
    LightSample s;
    s.wi = sample_uniform_sphere(u);
    s.radiance = radiance_;
    s.pdf = uniform_sphere_pdf();
    return s;
}

float ConstantEnvironment::pdf(const vec3&, const vec3&) const { return uniform_sphere_pdf(); }

LightSample ConstantEnvironment::sample_at(const vec3&, const vec3& n, vec2 u) const {
    LightSample s;
    const vec3 local = sample_cosine_hemisphere(u);
    s.wi = glm::normalize(Frame(n).to_world(local));
    s.radiance = radiance_;
    s.pdf = cosine_hemisphere_pdf(local.z);
    return s;
}

float ConstantEnvironment::pdf_at(const vec3&, const vec3& n, const vec3& wi) const {
    return cosine_hemisphere_pdf(glm::dot(n, wi));
}
vec3 ConstantEnvironment::radiance(const vec3&) const { return radiance_; }
float ConstantEnvironment::importance(const vec3&, const vec3&) const { return kPi * luminance(radiance_); }
float ConstantEnvironment::hemisphere_share(const vec3&) const { return 1.0f; }

EnvironmentMap::EnvironmentMap(const ImageRGBA& image, float rotation_deg, float intensity)
    : intensity_(intensity) {
    const float r = glm::radians(rotation_deg);
    rot_cos_ = std::cos(r);
    rot_sin_ = std::sin(r);
    if (image.empty() || image.pixels.size() < 4ull * image.width * image.height) {
        w_ = h_ = 1;
        texels_.assign(1, vec3(0.0f));
    } else {
        w_ = image.width;
        h_ = image.height;
        texels_.resize(static_cast<size_t>(w_) * h_);
        for (int y = 0; y < h_; ++y)
            for (int x = 0; x < w_; ++x) {
                const float* p = image.at(x, y);
                vec3 c(p[0], p[1], p[2]);
                for (int i = 0; i < 3; ++i)
                    if (!std::isfinite(c[i]) || c[i] < 0.0f) c[i] = 0.0f;
                texels_[static_cast<size_t>(y) * w_ + x] = c;
            }
    }
    std::vector<float> f(texels_.size());
    double lum_sum = 0.0, solid_angle = 0.0;
    for (int y = 0; y < h_; ++y) {
        const float st = std::sin(kPi * (static_cast<float>(y) + 0.5f) / static_cast<float>(h_));
        for (int x = 0; x < w_; ++x) {
            f[static_cast<size_t>(y) * w_ + x] = luminance(texels_[static_cast<size_t>(y) * w_ + x]) * st;
            lum_sum += f[static_cast<size_t>(y) * w_ + x];
            solid_angle += st;
        }
    }
    dist_ = Distribution2D(f, w_, h_);
    const double mean = solid_angle > 0.0 ? lum_sum / solid_angle * intensity_ : 0.0;
    mean_luminance_ = std::isfinite(mean) && mean > 0.0 ? static_cast<float>(mean) : 0.0f;
}

vec2 EnvironmentMap::dir_to_uv(const vec3& dir) const {
    // Undo the rotation about +Y.
    const vec3 d(rot_cos_ * dir.x - rot_sin_ * dir.z, dir.y, rot_sin_ * dir.x + rot_cos_ * dir.z);
    const float theta = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y);  // accurate near the poles
    float phi = std::atan2(d.x, -d.z);
    if (phi < 0.0f) phi += 2.0f * kPi;
    return {std::min(phi / (2.0f * kPi), 0.99999994f), std::min(theta / kPi, 0.99999994f)};
}

vec3 EnvironmentMap::uv_to_dir(vec2 uv) const {
    const float phi = uv.x * 2.0f * kPi, theta = uv.y * kPi;
    const float st = std::sin(theta);
    const vec3 d(st * std::sin(phi), std::cos(theta), -st * std::cos(phi));
    // Apply the rotation about +Y.
    return {rot_cos_ * d.x + rot_sin_ * d.z, d.y, -rot_sin_ * d.x + rot_cos_ * d.z};
}

vec3 EnvironmentMap::texel(vec2 uv) const {
    const int x = std::clamp(static_cast<int>(uv.x * static_cast<float>(w_)), 0, w_ - 1);
    const int y = std::clamp(static_cast<int>(uv.y * static_cast<float>(h_)), 0, h_ - 1);
    return texels_[static_cast<size_t>(y) * w_ + x] * intensity_;
}

LightSample EnvironmentMap::sample(const vec3&, vec2 u) const {
    LightSample s;
    float pdf_uv = 0.0f;
    const vec2 uv = dist_.sample(u, pdf_uv);
    const float st = std::sin(uv.y * kPi);
    if (pdf_uv <= 0.0f || st <= 0.0f) return s;
    s.wi = uv_to_dir(uv);
    s.pdf = pdf_uv / (2.0f * kPi * kPi * st);
    s.radiance = texel(uv);
    return s;
}

float EnvironmentMap::pdf(const vec3&, const vec3& wi) const {
    const vec2 uv = dir_to_uv(wi);
    const float st = std::sin(uv.y * kPi);
    if (st <= 0.0f) return 0.0f;
    return dist_.pdf(uv) / (2.0f * kPi * kPi * st);
}

vec3 EnvironmentMap::radiance(const vec3& dir) const { return texel(dir_to_uv(dir)); }

// A surface under a uniform sky of radiance L receives pi L.
float EnvironmentMap::importance(const vec3&, const vec3&) const { return kPi * mean_luminance_; }
float EnvironmentMap::hemisphere_share(const vec3&) const { return 1.0f; }

}  // namespace md3r
