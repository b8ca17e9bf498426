// tests/bench/bench_character.cpp — geometry of the synthetic benchmark character.
#include "tests/bench/bench_character.h"

#include <cmath>
#include <random>

namespace md3r::bench {

namespace {
vec3 rotate(const vec3& v, const vec3& axis, float a) {  // Rodrigues
    const float c = std::cos(a), s = std::sin(a);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1 - c);
}
}  // namespace

Character::Character(int l, int r, int s, uint32_t seed) : limbs(l), rings(r), sides(s) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), ph(0.0f, 6.2831853f);
    for (int i = 0; i < limbs; ++i) {
        // Fibonacci-sphere directions, a random hinge ⊥ to each.
        const float z = 1.0f - 2.0f * (i + 0.5f) / limbs, rad = std::sqrt(1 - z * z), a = 2.39996323f * i;
        const vec3 d{rad * std::cos(a), z, rad * std::sin(a)};
        vec3 h = glm::cross(d, glm::normalize(vec3(u(rng), u(rng), u(rng)) + vec3(0.01f)));
        dir.push_back(d);
        hinge.push_back(glm::normalize(h));
        phase.push_back(ph(rng));
    }
}

void Character::init_mesh(TriangleMesh& m, int steps) const {
    m.allocate(vertex_count(), steps, false);
    m.indices.clear();
    m.indices.reserve(3 * static_cast<size_t>(triangle_count()));
    for (int l = 0; l < limbs; ++l) {
        const uint32_t base = static_cast<uint32_t>(l * (rings + 1) * sides);
        for (int r = 0; r < rings; ++r)
            for (int s = 0; s < sides; ++s) {
                const uint32_t a = base + r * sides + s, b = base + r * sides + (s + 1) % sides;
                const uint32_t c = a + sides, d = b + sides;
                m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
            }
    }
}

void Character::pose(TriangleMesh& m, int step, double seconds) const {
    for (int l = 0; l < limbs; ++l) {
        const float angle = 1.2217305f * static_cast<float>(std::sin(6.283185307 * seconds + phase[l]));  // ±70°
        const vec3 d = rotate(dir[l], hinge[l], angle);
        const vec3 e1 = glm::normalize(rotate(hinge[l], hinge[l], 0.0f));
        const vec3 e2 = glm::cross(d, e1);
        const uint32_t base = static_cast<uint32_t>(l * (rings + 1) * sides);
        for (int r = 0; r <= rings; ++r) {
            const float t = static_cast<float>(r) / rings, radius = 0.16f - 0.08f * t;
            for (int s = 0; s < sides; ++s) {
                const float a = 6.2831853f * s / sides;
                const vec3 p = d * t + radius * (std::cos(a) * e1 + std::sin(a) * e2);
                m.set_position(step, base + r * sides + s, p);
            }
        }
    }
}

}  // namespace md3r::bench
