// renderer/accel/ray_filter.h — Embree filter functions that apply a mesh's visibility rule (back-face
// culling of one-sided meshes, the alpha-test mask, "casts no shadow") to every ray type alike.
// This is the only place where these decisions are made (docs/material.md, "One visibility rule").
#pragma once

#include <embree3/rtcore.h>

#include "renderer/core/mesh.h"

namespace md3r {

// Geometry user data of a filtered geometry (the mesh has validated indices and uvs).
struct RayFilterData {
    const TriangleMesh* mesh = nullptr;
};

// True if a mesh needs a filter for closest-hit / shadow queries.
bool needs_intersect_filter(const TriangleMesh& mesh);
bool needs_occluded_filter(const TriangleMesh& mesh);

// True if the cut-out keeps the surface at (prim, u, v) (no mask: true).
bool alpha_keeps(const TriangleMesh& mesh, uint32_t prim, float u, float v);
// True if a ray with direction d meets the drawn side of the mesh at a hit of geometric normal ng.
bool side_is_drawn(const TriangleMesh& mesh, const vec3& d, const vec3& ng);

// Pure and idempotent: reject (valid[i] = 0) lanes that hit a culled back face or a cut-out texel;
// the occluded filter also rejects every lane of a mesh that casts no shadow.
void intersect_filter(const RTCFilterFunctionNArguments* args);
void occluded_filter(const RTCFilterFunctionNArguments* args);

}  // namespace md3r
