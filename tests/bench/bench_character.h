// tests/bench/bench_character.h — a synthetic deforming "character" for the BVH benchmark:
// tapered tubes (limbs) radiating from the origin, each swinging ±70° about a hinge axis.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/mesh.h"

namespace md3r::bench {

struct Character {
    int limbs = 8, rings = 15, sides = 10;
    std::vector<vec3> dir, hinge;    // per limb: rest direction, hinge axis (⊥ dir)
    std::vector<float> phase;        // per limb, radians

    Character(int limbs, int rings, int sides, uint32_t seed);
    uint32_t vertex_count() const { return static_cast<uint32_t>(limbs * (rings + 1) * sides); }
    uint32_t triangle_count() const { return static_cast<uint32_t>(limbs * rings * sides * 2); }
    // Topology (indices) into m, positions allocated for `steps` time steps.
    void init_mesh(TriangleMesh& m, int steps) const;
    // Write the pose at time `seconds` (1 s swing period) into time step `step`.
    void pose(TriangleMesh& m, int step, double seconds) const;
};

}  // namespace md3r::bench
