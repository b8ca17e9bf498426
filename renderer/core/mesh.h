// renderer/core/mesh.h — CPU-side triangle geometry as the renderer sees it (no MD3, no files).
//
// One TriangleMesh per Embree geometry: fixed topology, K time steps of world-space positions
// (and shading normals) rewritten every frame in place, per-vertex UVs shared by all steps.
// Position arrays are padded by one float so Embree may read the last vertex with a 16-byte load.
// The frame state owns these; accel binds them as shared buffers and never copies them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "loaders/base/math.h"

namespace md3r {

// Precomputed alpha-test mask of a texture (unassociated alpha, 8 bit), used inside Embree filters.
struct AlphaMask {
    enum class Func : uint8_t { GT0, LT128, GE128 };
    int width = 0, height = 0;
    std::vector<uint8_t> alpha;   // row-major, row 0 = top of the image (t = 0)
    Func func = Func::GE128;

    // Nearest texel with wrap addressing; uv = (s, t) as in MD3 (t down).
    bool passes(float s, float t) const;
};

// How every ray type sees a mesh (docs/material.md, "One visibility rule"); set from its material,
// applied by the accel's filter functions to closest-hit and shadow queries alike.
struct MeshVisibility {
    bool one_sided = false;  // back faces are invisible to every ray (the engine culls them)
    bool occludes = true;    // false: shadow queries pass through (additive glow)
};

struct TriangleMesh {
    std::vector<uint32_t> indices;               // 3 per triangle, CCW front
    uint32_t num_vertices = 0;
    // positions[k]: 3 * num_vertices floats + 1 padding float, world space, time step k.
    std::vector<std::vector<float>> positions;
    // normals[k]: shading normals for time step k (world space, unit). Empty: use geometric normal.
    std::vector<std::vector<vec3>> normals;
    // Positions (laid out as positions[k]) at the shutter centres of the previous and the next frame,
    // for the motion vectors (docs/aovs.md); not traced. Empty (or short): taken as not moving.
    std::array<std::vector<float>, 2> frame_positions;
    std::vector<vec2> uvs;                       // empty if untextured
    uint32_t material = 0;                       // index into the scene's material table
    const AlphaMask* alpha = nullptr;            // non-null: alpha-tested (filter functions)
    MeshVisibility visibility;                   // back-face culling and shadowing (filter functions)
    uint32_t object_id = 0, part_id = 0, surface_id = 0;  // for id AOVs
    // Cryptomatte ids (renderer/core/cryptomatte.h) of its object, material and asset names.
    float crypto[3] = {0.0f, 0.0f, 0.0f};

    uint32_t num_triangles() const { return static_cast<uint32_t>(indices.size() / 3); }
    int time_steps() const { return static_cast<int>(positions.size()); }
    // Allocate K padded position (and, if with_normals, normal) arrays.
    void allocate(uint32_t verts, int time_steps, bool with_normals);
    vec3 position(int step, uint32_t v) const {
        const float* p = positions[step].data() + 3 * v;
        return {p[0], p[1], p[2]};
    }
    // True when frame_positions[which] holds every vertex (written for that neighbour frame).
    bool has_frame_positions(int which) const {
        return num_vertices > 0 && frame_positions[static_cast<size_t>(which)].size() >= 3 * static_cast<size_t>(num_vertices);
    }
    bool moves_between_frames() const { return has_frame_positions(0) || has_frame_positions(1); }
    void set_position(int step, uint32_t v, const vec3& p) {
        float* q = positions[step].data() + 3 * v;
        q[0] = p.x; q[1] = p.y; q[2] = p.z;
    }
};

}  // namespace md3r
