// renderer/core/sampling.cpp — sampling warps (disk, hemisphere, sphere, cone, GGX VNDF).
#include "renderer/core/sampling.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace md3r {

void sincos_quarter(float x, float& s, float& c) {
    const float x2 = x * x;
    s = x * (1.0f + x2 * (-1.0f / 6.0f + x2 * (1.0f / 120.0f + x2 * (-1.0f / 5040.0f))));
    c = 1.0f + x2 * (-0.5f + x2 * (1.0f / 24.0f + x2 * (-1.0f / 720.0f + x2 * (1.0f / 40320.0f))));
}

namespace {
// mask ? a : b for a mask of all ones or all zeros, as bit operations (no branch to mispredict).
float select_bits(uint32_t mask, float a, float b) {
    return std::bit_cast<float>((std::bit_cast<uint32_t>(a) & mask) | (std::bit_cast<uint32_t>(b) & ~mask));
}
}  // namespace

vec2 sample_concentric_disk(vec2 u) {
    const vec2 o = 2.0f * u - vec2(1.0f);
    // Shirley-Chiu: the square's point maps to radius r and angle phi = pi/4 t in the horizontal
    // wedges, pi/2 - pi/4 t in the vertical ones, with |t| <= 1; so only |angle| <= pi/4 is needed.
    // Written with selects, not branches: which wedge a random point falls in is a coin toss, and
    // the mispredictions made this function ~8 % of a bench-still profile. The centre (r = 0) maps
    // to the centre.
    const uint32_t horizontal = 0u - static_cast<uint32_t>(std::abs(o.x) > std::abs(o.y));  // all ones or 0
    const float r = select_bits(horizontal, o.x, o.y);
    const float num = select_bits(horizontal, o.y, o.x);
    const float t = r != 0.0f ? num / r : 0.0f;
    float s, c;
    sincos_quarter((kPi / 4.0f) * t, s, c);
    const float a = r * c, b = r * s;
    return {select_bits(horizontal, a, b), select_bits(horizontal, b, a)};
}

vec3 sample_cosine_hemisphere(vec2 u) {
    const vec2 d = sample_concentric_disk(u);
    const float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
    return {d.x, d.y, z};
}

vec3 sample_uniform_sphere(vec2 u) {
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

vec3 sample_uniform_cone(vec2 u, float cos_max) {
    const float z = 1.0f - u.x * (1.0f - cos_max);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

vec3 sample_uniform_cone_1mc(vec2 u, float one_minus_cos) {
    const float omz = u.x * one_minus_cos;               // 1 - z
    const float r = std::sqrt(std::max(0.0f, omz * (2.0f - omz)));  // sqrt(1 - z^2)
    const float phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), 1.0f - omz};
}

float uniform_cone_pdf(float cos_max) {
    const float sa = 2.0f * kPi * (1.0f - cos_max);
    return sa > 0.0f ? 1.0f / sa : 0.0f;
}

float ggx_d(const vec3& h, float alpha) {
    if (h.z <= 0.0f) return 0.0f;
    const float a2 = alpha * alpha;
    const float c2 = h.z * h.z;
    const float d = c2 * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

float ggx_g1(const vec3& w, float alpha) {
    const float c2 = w.z * w.z;
    if (c2 <= 0.0f) return 0.0f;
    const float t2 = std::max(0.0f, 1.0f - c2) / c2;
    return 2.0f / (1.0f + std::sqrt(1.0f + alpha * alpha * t2));
}

vec3 sample_ggx_vndf(const vec3& wo, float alpha, vec2 u) {
    // Stretch the view direction to the hemisphere configuration.
    const vec3 vh = glm::normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
    const float len2 = vh.x * vh.x + vh.y * vh.y;
    const vec3 t1 = len2 > 0.0f ? vec3(-vh.y, vh.x, 0.0f) / std::sqrt(len2) : vec3(1.0f, 0.0f, 0.0f);
    const vec3 t2 = glm::cross(vh, t1);
    const float r = std::sqrt(u.x);
    const float phi = 2.0f * kPi * u.y;
    const float p1 = r * std::cos(phi);
    float p2 = r * std::sin(phi);
    const float s = 0.5f * (1.0f + vh.z);
    p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
    const vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
    return glm::normalize(vec3(alpha * nh.x, alpha * nh.y, std::max(1e-7f, nh.z)));
}

float ggx_vndf_pdf(const vec3& wo, const vec3& h, float alpha) {
    if (wo.z <= 0.0f) return 0.0f;
    return ggx_g1(wo, alpha) * std::max(0.0f, glm::dot(wo, h)) * ggx_d(h, alpha) / wo.z;
}

}  // namespace md3r
