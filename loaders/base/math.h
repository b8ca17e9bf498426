// loaders/base/math.h — GLM aliases and the one Quake → world transform.
//
// World space of md3render: right-handed, +Y up, metres. Quake/MD3 space: +X forward, +Y left,
// +Z up, in Quake units. quake_to_world maps (x, y, z)_q → (y, z, x)_q · kQuakeUnit, a proper
// rotation (det +1) with a uniform scale: a character whose yaw is 0 faces world +Z, its left is
// world +X, and 1 Quake unit = 1 inch (a player is ~1.4 m tall).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace md3r {

using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat3 = glm::mat3;
using mat4 = glm::mat4;
using dvec3 = glm::dvec3;

inline constexpr float kQuakeUnit = 0.0254f;  // metres per Quake unit

// Direction (no scale) from Quake axes to world axes.
inline vec3 quake_dir_to_world(const vec3& q) { return {q.y, q.z, q.x}; }
// Point from Quake units to world metres.
inline vec3 quake_to_world(const vec3& q) { return quake_dir_to_world(q) * kQuakeUnit; }
// 4x4 (column-vector convention) of quake_to_world.
mat4 quake_to_world_matrix();

// An orientation in the Quake sense: origin + three axis rows (forward, left, up).
// A local point p maps to origin + p.x*axis[0] + p.y*axis[1] + p.z*axis[2].
struct Orientation {
    vec3 origin{0.0f};
    vec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

    vec3 apply(const vec3& p) const { return origin + p.x * axis[0] + p.y * axis[1] + p.z * axis[2]; }
    vec3 apply_dir(const vec3& d) const { return d.x * axis[0] + d.y * axis[1] + d.z * axis[2]; }
    // Child placed on this parent's tag: child-local → tag → parent.
    Orientation compose_child(const Orientation& tag) const;
};

}  // namespace md3r
