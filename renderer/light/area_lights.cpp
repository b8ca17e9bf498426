// renderer/light/area_lights.cpp — sphere (cone sampling) and quad (area sampling) lights.
#include "renderer/light/area_lights.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/sampling.h"

namespace md3r {

SphereLight::SphereLight(const vec3& center, float radius, const vec3& radiance)
    : c_(center), r_(std::max(radius, 1e-6f)), L_(radiance) {}

LightSample SphereLight::sample(const vec3& p, vec2 u) const {
    LightSample s;
    const vec3 d = c_ - p;
    const float dist2 = glm::dot(d, d);
    if (dist2 <= r_ * r_) return s;
    const float dist = std::sqrt(dist2);
    const float sin2 = r_ * r_ / dist2;
    const float cos_max = std::sqrt(std::max(0.0f, 1.0f - sin2));
    const float omc = sin2 / (1.0f + cos_max);
    const vec3 axis = d / dist;
    s.wi = glm::normalize(Frame(axis).to_world(sample_uniform_cone_1mc(u, omc)));
    // Distance to the sphere along wi (nearest root; clamp for grazing samples).
    const float b = glm::dot(s.wi, d);
    const float disc = std::max(0.0f, b * b - (dist2 - r_ * r_));
    s.dist = std::max(0.0f, b - std::sqrt(disc));
    s.radiance = L_;
    s.pdf = uniform_cone_pdf_1mc(omc);
    return s;
}

float SphereLight::pdf(const vec3& p, const vec3& wi) const {
    const vec3 d = c_ - p;
    const float dist2 = glm::dot(d, d);
    if (dist2 <= r_ * r_) return 0.0f;
    const float sin2 = r_ * r_ / dist2;
    const float cos_max = std::sqrt(std::max(0.0f, 1.0f - sin2));
    return glm::dot(wi, d) >= cos_max * std::sqrt(dist2) ? uniform_cone_pdf_1mc(sin2 / (1.0f + cos_max)) : 0.0f;
}

vec3 SphereLight::radiance(const vec3&) const { return L_; }

bool SphereLight::intersect(const Ray& ray, float& t) const {
    const vec3 oc = ray.origin - c_;
    const float a = glm::dot(ray.dir, ray.dir);
    const float b = glm::dot(oc, ray.dir);
    const float c = glm::dot(oc, oc) - r_ * r_;
    const float disc = b * b - a * c;
    if (disc < 0.0f || a <= 0.0f) return false;
    const float sq = std::sqrt(disc);
    float t0 = (-b - sq) / a;
    if (t0 <= ray.tmin) t0 = (-b + sq) / a;
    if (t0 <= ray.tmin || t0 >= ray.tmax) return false;
    t = t0;
    return true;
}

QuadLight::QuadLight(const vec3& corner, const vec3& e1, const vec3& e2, const vec3& radiance)
    : o_(corner), e1_(e1), e2_(e2), L_(radiance) {
    const vec3 c = glm::cross(e1, e2);
    area_ = glm::length(c);
    n_ = area_ > 0.0f ? c / area_ : vec3(0, 0, 1);
}

bool QuadLight::hit(const vec3& o, const vec3& d, float tmin, float tmax, float& t) const {
    const float dn = glm::dot(d, n_);
    if (std::fabs(dn) < 1e-12f || area_ <= 0.0f) return false;
    const float tt = glm::dot(o_ - o, n_) / dn;
    if (!(tt > tmin && tt < tmax)) return false;
    // Parallelogram coordinates of the hit: q = a e1 + b e2 with e1 x e2 = area n, so
    // a = (q x e2).n / area and b = (e1 x q).n / area (exact for any angle between the edges).
    const vec3 q = o + tt * d - o_;
    const float a = glm::dot(glm::cross(q, e2_), n_) / area_;
    const float b = glm::dot(glm::cross(e1_, q), n_) / area_;
    if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) return false;
    t = tt;
    return true;
}

LightSample QuadLight::sample(const vec3& p, vec2 u) const {
    LightSample s;
    const vec3 q = o_ + u.x * e1_ + u.y * e2_;
    const vec3 d = q - p;
    const float dist2 = glm::dot(d, d);
    if (dist2 <= 0.0f || area_ <= 0.0f) return s;
    const float dist = std::sqrt(dist2);
    s.wi = d / dist;
    const float cl = -glm::dot(s.wi, n_);
    if (cl <= 0.0f) return s;  // back side does not emit
    s.dist = dist;
    s.radiance = L_;
    s.pdf = dist2 / (area_ * cl);
    return s;
}

float QuadLight::pdf(const vec3& p, const vec3& wi) const {
    float t;
    if (!hit(p, wi, 0.0f, std::numeric_limits<float>::infinity(), t)) return 0.0f;
    const float cl = -glm::dot(wi, n_);
    if (cl <= 0.0f) return 0.0f;
    return t * t / (area_ * cl);
}

vec3 QuadLight::radiance(const vec3& dir) const { return glm::dot(dir, n_) < 0.0f ? L_ : vec3(0.0f); }

bool QuadLight::intersect(const Ray& ray, float& t) const { return hit(ray.origin, ray.dir, ray.tmin, ray.tmax, t); }

// pi L sin^2(alpha) for the cone of half-angle alpha the sphere subtends, times the receiver's
// cosine towards its centre widened by sin(alpha) (the cap reaches below the centre's horizon).
float SphereLight::importance(const vec3& p, const vec3& n) const {
    const vec3 d = c_ - p;
    const float dist2 = glm::dot(d, d);
    if (dist2 <= r_ * r_) return kPi * luminance(L_);
    const float dist = std::sqrt(dist2), sin_a = r_ / dist;
    return kPi * luminance(L_) * sin_a * sin_a * std::clamp(glm::dot(n, d) / dist + sin_a, 0.0f, 1.0f);
}

// The cone the sphere subtends: 1 - cos(alpha); all of it from inside.
float SphereLight::hemisphere_share(const vec3& p) const {
    const vec3 d = c_ - p;
    const float dist2 = glm::dot(d, d);
    if (dist2 <= r_ * r_) return 1.0f;
    return 1.0f - std::sqrt(std::max(0.0f, 1.0f - r_ * r_ / dist2));
}

// A cos_light / d^2 from the centre over 2 pi (d^2 at least the area), at most 1; 0 behind it.
float QuadLight::hemisphere_share(const vec3& p) const {
    if (glm::dot(p - o_, n_) <= 0.0f || !(area_ > 0.0f)) return 0.0f;
    const vec3 d = o_ + 0.5f * (e1_ + e2_) - p;
    const float dist2 = std::max(glm::dot(d, d), 1e-12f);
    const float cos_light = std::fabs(glm::dot(n_, d)) / std::sqrt(dist2);
    return std::min(1.0f, area_ * cos_light / (2.0f * kPi * std::max(dist2, area_)));
}

// L A cos_light / d^2 from the centre (d^2 at least the area, as for a point near the quad), times
// the receiver's cosine; both cosines widened by the quad's angular size. 0 behind its plane.
float QuadLight::importance(const vec3& p, const vec3& n) const {
    if (glm::dot(p - o_, n_) <= 0.0f || !(area_ > 0.0f)) return 0.0f;  // it emits from its front only
    const vec3 d = o_ + 0.5f * (e1_ + e2_) - p;
    const float dist2 = std::max(glm::dot(d, d), 1e-12f), dist = std::sqrt(dist2);
    const float extent = std::min(1.0f, std::sqrt(area_) / dist);
    const float cos_light = std::clamp(-glm::dot(n_, d) / dist + extent, 0.0f, 1.0f);
    const float cos_recv = std::clamp(glm::dot(n, d) / dist + extent, 0.0f, 1.0f);
    return luminance(L_) * area_ * cos_light * cos_recv / std::max(dist2, area_);
}

}  // namespace md3r
